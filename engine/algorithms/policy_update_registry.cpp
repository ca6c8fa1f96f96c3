#include "engine/algorithms/empowered_update.hpp"
#include "engine/algorithms/more_update.hpp"
#include "engine/algorithms/reps_update.hpp"
#include "engine/core/error.hpp"

namespace es {

const std::vector<std::string>& policy_update_names() {
  static const std::vector<std::string> names{"reps", "empowered", "more"};
  return names;
}

std::unique_ptr<PolicyUpdate> make_policy_update(const std::string& name) {
  if (name == "reps") return std::make_unique<RepsUpdate>();
  if (name == "empowered") return std::make_unique<EmpoweredUpdate>();
  if (name == "more") return std::make_unique<MoreUpdate>();
  throw InputError("unknown algorithm '" + name + "' (valid: reps, empowered, more)");
}

}  // namespace es
