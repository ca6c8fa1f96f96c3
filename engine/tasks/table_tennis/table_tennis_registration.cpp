#include "engine/tasks/table_tennis/table_tennis_registration.hpp"

#include "engine/tasks/table_tennis/table_tennis_task.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {

void register_table_tennis(std::vector<TaskEntry>& entries) {
  entries.push_back({"table-tennis", "9-DoF robot returning a served ball in Bullet (Sec. III-B)", "landing-position",
                     [](const nlohmann::json& o) -> std::unique_ptr<Task> {
                       return std::make_unique<TableTennisTask>(TableTennisOptions::from_json(o));
                     }});
}

}  // namespace es
