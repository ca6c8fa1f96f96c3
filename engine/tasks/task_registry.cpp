#include "engine/tasks/task_registry.hpp"

#include "engine/core/error.hpp"
#include "engine/tasks/reacher/reacher_task.hpp"
#include "engine/tasks/table_tennis/table_tennis_registration.hpp"

namespace es {

const std::vector<TaskEntry>& task_registry() {
  static const std::vector<TaskEntry> entries = [] {
    std::vector<TaskEntry> e;
    e.push_back({"reacher", "planar 5-link reacher in Box2D (Sec. III-A)", "middle-joint",
                 [](const nlohmann::json& o) -> std::unique_ptr<Task> {
                   return std::make_unique<ReacherTask>(ReacherOptions::from_json(o));
                 }});
    register_table_tennis(e);
    return e;
  }();
  return entries;
}

const TaskEntry& find_task(const std::string& name) {
  std::string valid;
  for (const auto& e : task_registry()) {
    if (e.name == name) return e;
    valid += (valid.empty() ? "" : ", ") + e.name;
  }
  throw InputError("unknown task '" + name + "' (valid: " + valid + ")");
}

std::unique_ptr<Task> make_task(const std::string& name, const nlohmann::json& options) {
  return find_task(name).make(options);
}

}  // namespace es
