#include "engine/tasks/task_registry.hpp"

#include "engine/core/error.hpp"
#include "engine/tasks/puck/puck_registration.hpp"
#include "engine/tasks/reacher/reacher_registration.hpp"
#include "engine/tasks/table_tennis/table_tennis_registration.hpp"

namespace es {

const std::string& TaskEntry::default_outcome() const {
  static const std::string none;
  const auto it = experiment_defaults.find("outcome");
  return it != experiment_defaults.end() && it->is_string() ? it->get_ref<const std::string&>() : none;
}

const std::vector<TaskEntry>& task_registry() {
  static const std::vector<TaskEntry> entries = [] {
    std::vector<TaskEntry> e;
    register_reacher(e);
    register_table_tennis(e);
    register_puck(e);
    return e;
  }();
  return entries;
}

std::string task_names() {
  std::string names;
  for (const auto& e : task_registry()) names += (names.empty() ? "" : ", ") + e.name;
  return names;
}

const TaskEntry& find_task(const std::string& name) {
  for (const auto& e : task_registry()) {
    if (e.name == name) return e;
  }
  throw InputError("unknown task '" + name + "' (valid: " + task_names() + ")");
}

std::unique_ptr<Task> make_task(const std::string& name, const nlohmann::json& options) {
  return find_task(name).make(options);
}

}  // namespace es
