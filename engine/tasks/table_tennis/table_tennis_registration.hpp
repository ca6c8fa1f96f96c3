#pragma once
#include <vector>

namespace es {
struct TaskEntry;
// Adds the table tennis task to the registry (defined in table_tennis_registration.cpp).
void register_table_tennis(std::vector<TaskEntry>& entries);
}  // namespace es
