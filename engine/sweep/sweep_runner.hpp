#pragma once
// Runs one shard of a plan: the points with id % N == K that are not finished yet, each written
// to DIR/points/<hash>/ as soon as it is done (sweep_directory.hpp), so that any shard can be run
// again after a crash or a pre-emption and only does what is missing.
#include <atomic>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "engine/sweep/sweep_directory.hpp"
#include "engine/sweep/sweep_plan.hpp"

namespace es {

struct Shard {
  std::uint64_t index = 0, count = 1;  // K and N
  bool owns(const SweepPoint& p) const { return p.id % count == index; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

// "K/N" with 0 <= K < N; throws InputError.
Shard parse_shard(const std::string& text);
// Inside a Slurm array job: K = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN, N =
// SLURM_ARRAY_TASK_COUNT; nullopt outside one. An array whose indices are not 0..N-1 shifted
// (e.g. --array=1,5) gives an InputError that asks for --shard. `env` is getenv by default.
std::optional<Shard> shard_from_slurm(const std::function<const char*(const char*)>& env = nullptr);

struct RunOptions {
  Shard shard;
  // Worker threads in all: min(threads, points to run) points at a time, each on threads / that.
  int threads = 1;
  int keep_last = 10;  // samples.json's recorded iterations, as `run --keep-last`
  double heartbeat_seconds = 10;
  // Remove this process's locks when SIGTERM or SIGINT ends it (scancel, pre-emption, Ctrl-C), so
  // that `sweep status` shows the point missing at once. For the command line, not for tests.
  bool remove_locks_on_signal = false;
  std::ostream* progress = nullptr;  // one line per point started and finished, with an ETA
  // Checked before each point starts: once set, no new point starts and run_shard returns when the
  // points already running are written (the app's Cancel). The points not started stay missing,
  // so a later run of the shard does them.
  const std::atomic<bool>* stop = nullptr;
};

struct RunSummary {
  std::size_t assigned = 0;           // points of this shard
  std::size_t skipped = 0;            // already finished
  std::size_t ran = 0;                // finished by this run
  std::vector<std::string> failures;  // "id N: message"
  // Of those, runs whose numbers went non-finite (NumericalError): a rerun fails them again.
  std::size_t numerical_failures = 0;
};

RunSummary run_shard(const SweepDirectory& dir, const SweepPlan& plan, const RunOptions& options);

// "1h02m", "3m05s", "42s": for ETAs.
std::string format_duration(double seconds);

}  // namespace es
