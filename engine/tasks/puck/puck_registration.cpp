#include "engine/tasks/puck/puck_registration.hpp"

#include "engine/tasks/puck/puck_task.hpp"
#include "engine/tasks/task_registry.hpp"

namespace es {

void register_puck(std::vector<TaskEntry>& entries) {
  // No paper experiment: the settings of assets/presets/puck_table.json, the reacher's epsilon and
  // sample count, fewer iterations and trials (the task converges within about 40 iterations).
  entries.push_back({"puck",
                     "planar 3-link arm striking a puck into a goal region in Box2D (top view)",
                     [](const nlohmann::json& o) -> std::unique_ptr<Task> {
                       return std::make_unique<PuckTask>(PuckOptions::from_json(o));
                     },
                     {{"outcome", "final-position"},
                      {"epsilon", 0.5},
                      {"beta", 1000},
                      {"iterations", 60},
                      {"samples", 50},
                      {"trials", 3}}});
}

}  // namespace es
