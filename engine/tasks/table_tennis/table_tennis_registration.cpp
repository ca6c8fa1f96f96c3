#include "engine/tasks/table_tennis/table_tennis_registration.hpp"

#include "engine/tasks/task_registry.hpp"

namespace es {
// The table tennis task (issue 3) registers itself here once it exists.
void register_table_tennis(std::vector<TaskEntry>& /*entries*/) {}
}  // namespace es
