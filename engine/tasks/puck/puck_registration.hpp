#pragma once
#include <vector>

namespace es {
struct TaskEntry;
// Adds the puck strike to the registry (defined in puck_registration.cpp).
void register_puck(std::vector<TaskEntry>& entries);
}  // namespace es
