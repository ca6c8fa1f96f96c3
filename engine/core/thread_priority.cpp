#include "engine/core/thread_priority.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>

namespace es {

namespace {
id_t calling_thread_id() {
  return static_cast<id_t>(syscall(SYS_gettid));
}
}  // namespace

int calling_thread_nice() {
  errno = 0;
  return getpriority(PRIO_PROCESS, calling_thread_id());
}

bool run_calling_thread_in_background(int nice) {
  const int now = calling_thread_nice();
  if (now >= nice) return true;  // already there (a worker started by a background thread)
  return setpriority(PRIO_PROCESS, calling_thread_id(), nice) == 0;
}

}  // namespace es
