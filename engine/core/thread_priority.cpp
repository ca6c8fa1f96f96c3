#include "engine/core/thread_priority.hpp"

#include <sched.h>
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

int calling_thread_policy() {
  return sched_getscheduler(static_cast<pid_t>(calling_thread_id()));
}

int calling_thread_nice() {
  errno = 0;
  return getpriority(PRIO_PROCESS, calling_thread_id());
}

bool run_calling_thread_in_background(int nice) {
  // SCHED_BATCH keeps the nice value's share of the CPU and gives up preempting on wakeup: a
  // woken batch thread waits for the running one's slice to end (kernel/sched/fair.c, "Batch and
  // idle tasks do not preempt non-idle tasks"). An unprivileged thread may choose it.
  const sched_param none{};
  const bool batch = calling_thread_policy() == SCHED_BATCH ||
                     sched_setscheduler(static_cast<pid_t>(calling_thread_id()), SCHED_BATCH, &none) == 0;
  const int now = calling_thread_nice();
  if (now >= nice) return batch;  // already there (a worker started by a background thread)
  return setpriority(PRIO_PROCESS, calling_thread_id(), nice) == 0 && batch;
}

}  // namespace es
