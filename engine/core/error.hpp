#pragma once
#include <stdexcept>
#include <string>

namespace es {
// Bad user input (flag, preset, session file). Messages name the offending item; the command
// line turns these into a non-zero exit, the app into a message box.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};
}  // namespace es
