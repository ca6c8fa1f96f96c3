#include "engine/sweep/sweep_runner.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <ostream>
#include <thread>

#include "engine/core/error.hpp"
#include "engine/learning/experiment.hpp"

namespace es {
namespace {

std::uint64_t parse_count(const std::string& text, const std::string& what) {
  if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos) {
    throw InputError(what + " must be a non-negative integer (got \"" + text + "\")");
  }
  return std::stoull(text);
}

// What the signal handler needs of a worker's current point: its lock file's path. Written before
// `active` is set and not touched while it is, so the handler only reads settled memory.
constexpr std::size_t kSignalSlots = 256;
struct SignalSlot {
  std::atomic<int> active{0};
  char path[4096] = {};
};
SignalSlot g_slots[kSignalSlots];
std::once_flag g_handlers_installed;

extern "C" void remove_locks_and_die(int sig) {
  for (auto& s : g_slots) {
    if (s.active.load()) ::unlink(s.path);
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void install_handlers() {
  std::call_once(g_handlers_installed, [] {
    struct sigaction sa {};
    sa.sa_handler = remove_locks_and_die;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGTERM, &sa, nullptr);
    ::sigaction(SIGINT, &sa, nullptr);
  });
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw InputError("--shard must be K/N, e.g. 0/4 (got \"" + text + "\")");
  Shard s;
  s.index = parse_count(text.substr(0, slash), "--shard's K");
  s.count = parse_count(text.substr(slash + 1), "--shard's N");
  if (s.count < 1) throw InputError("--shard's N must be at least 1 (got \"" + text + "\")");
  if (s.index >= s.count) throw InputError("--shard's K must be below N: 0/N .. (N-1)/N (got \"" + text + "\")");
  return s;
}

std::optional<Shard> shard_from_slurm(const std::function<const char*(const char*)>& env) {
  const auto get = [&](const char* name) -> const char* { return env ? env(name) : std::getenv(name); };
  const char* id = get("SLURM_ARRAY_TASK_ID");
  if (!id) return std::nullopt;
  const char* min = get("SLURM_ARRAY_TASK_MIN");
  const char* count = get("SLURM_ARRAY_TASK_COUNT");
  if (!min || !count) {
    throw InputError("SLURM_ARRAY_TASK_ID is set without SLURM_ARRAY_TASK_MIN and _COUNT: pass --shard K/N");
  }
  const std::uint64_t k = parse_count(id, "SLURM_ARRAY_TASK_ID"), lo = parse_count(min, "SLURM_ARRAY_TASK_MIN"),
                      n = parse_count(count, "SLURM_ARRAY_TASK_COUNT");
  if (n < 1 || k < lo || k - lo >= n) {
    throw InputError("this Slurm array's indices are not consecutive (task " + std::string(id) + ", min " + min +
                     ", count " + count + "): pass --shard K/N (the sbatch file of `sweep slurm` does)");
  }
  return Shard{k - lo, n};
}

std::string format_duration(double seconds) {
  const long s = std::max(0L, static_cast<long>(seconds + 0.5));
  char buf[64];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, s / 60 % 60);
  } else if (s >= 60) {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lds", s);
  }
  return buf;
}

RunSummary run_shard(const SweepDirectory& dir, const SweepPlan& plan, const RunOptions& options) {
  RunSummary summary;
  std::vector<const SweepPoint*> todo;
  dir.remove_dead_locks();
  {
    const auto finished = dir.finished();
    for (const auto& p : plan.points) {
      if (!options.shard.owns(p)) continue;
      ++summary.assigned;
      if (finished.count(p.hash)) {
        ++summary.skipped;
      } else {
        todo.push_back(&p);
      }
    }
  }
  const std::size_t workers =
      std::clamp<std::size_t>(std::min<std::size_t>(std::max(options.threads, 1), todo.size()), 1, kSignalSlots);
  const int point_threads = std::max(1, options.threads / static_cast<int>(workers));
  std::mutex mutex;  // guards the counters, `active` and the progress stream
  const auto say = [&](const std::string& line) {
    if (options.progress) *options.progress << "sweep [shard " << options.shard.text() << "] " << line << std::endl;
  };
  say(std::to_string(summary.assigned) + " points, " + std::to_string(summary.skipped) + " already finished, " +
      std::to_string(todo.size()) + " to run (" + std::to_string(workers) + " at a time, " +
      std::to_string(point_threads) + " thread" + (point_threads > 1 ? "s" : "") + " each)");
  if (todo.empty()) return summary;
  if (options.remove_locks_on_signal) install_handlers();
  std::filesystem::create_directories(dir.points_dir());

  struct Active {
    const SweepPoint* point = nullptr;
    double started = 0;
  };
  std::vector<Active> active(workers);
  std::atomic<std::size_t> next{0};
  std::size_t finished_now = 0, failed_now = 0;
  const auto t0 = std::chrono::steady_clock::now();

  std::condition_variable stop_heartbeat;
  bool stopping = false;
  std::thread heartbeat([&] {
    std::unique_lock lock(mutex);
    while (!stop_heartbeat.wait_for(lock, std::chrono::duration<double>(options.heartbeat_seconds),
                                    [&] { return stopping; })) {
      for (const auto& a : active) {
        if (!a.point) continue;
        try {
          dir.write_lock(*a.point, a.started);
        } catch (const std::exception&) {
          // A full disk or a lost mount: the next heartbeat tries again; the point runs on.
        }
      }
    }
  });

  const auto work = [&](std::size_t w) {
    for (;;) {
      if (options.stop && options.stop->load()) return;
      const std::size_t i = next++;
      if (i >= todo.size()) return;
      const SweepPoint& point = *todo[i];
      if (dir.is_finished(point.hash)) {  // another run of this shard finished it meanwhile
        std::lock_guard lock(mutex);
        ++summary.skipped;
        continue;
      }
      const double started = unix_now();
      std::string error;
      bool numerical = false;
      try {
        dir.write_lock(point, started);
        if (options.remove_locks_on_signal) {
          const std::string path = dir.lock_file(point.hash).string();
          std::snprintf(g_slots[w].path, sizeof g_slots[w].path, "%s", path.c_str());
          g_slots[w].active.store(1);
        }
        {
          std::lock_guard lock(mutex);
          active[w] = {&point, started};
          say("running id " + std::to_string(point.id) + " (" + point.label() + ")");
        }
        ExperimentHooks hooks;
        hooks.keep_last = options.keep_last;
        const ExperimentResult result = run_experiment(point.experiment(point_threads), hooks);
        dir.publish_point(point, result);
      } catch (const NumericalError& e) {
        error = e.what();
        numerical = true;
      } catch (const std::exception& e) {
        error = e.what();
      }
      std::lock_guard lock(mutex);
      active[w] = {};
      if (options.remove_locks_on_signal) g_slots[w].active.store(0);
      dir.remove_lock(point);
      const double secs = unix_now() - started;
      if (error.empty()) {
        ++finished_now;
        ++summary.ran;
      } else {
        ++failed_now;
        summary.failures.push_back("id " + std::to_string(point.id) + ": " + error);
        if (numerical) ++summary.numerical_failures;
      }
      const std::size_t left = todo.size() - finished_now - failed_now;
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::string eta = left == 0 ? "0s" : format_duration(elapsed / (finished_now + failed_now) * left);
      char time_s[32];
      std::snprintf(time_s, sizeof time_s, "%.1f s", secs);
      say(std::to_string(summary.skipped + summary.ran) + "/" + std::to_string(summary.assigned) + " done; id " +
          std::to_string(point.id) + (error.empty() ? " finished in " + std::string(time_s) : " FAILED: " + error) +
          "; ETA " + eta);
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t w = 0; w < workers; ++w) threads.emplace_back(work, w);
  for (auto& t : threads) t.join();
  {
    std::lock_guard lock(mutex);
    stopping = true;
  }
  stop_heartbeat.notify_all();
  heartbeat.join();
  return summary;
}

}  // namespace es
