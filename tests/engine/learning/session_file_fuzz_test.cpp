// A session file is untrusted input. Seeded mutations of real session files (every field set to
// huge, negative, fractional, wrong-typed or missing values, arrays grown and emptied, the text
// truncated and corrupted) must each load and run an iteration, or be refused with an InputError:
// never a crash, a hang or another exception. Runs in the ASan + UBSan suite (tests/run_all.sh).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <random>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"
#include "engine/learning/session.hpp"

namespace es {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

ExperimentConfig tiny(const std::string& algorithm) {
  ExperimentConfig c;
  c.algorithm = algorithm;
  c.samples = 8;
  c.threads = 2;
  c.update.beta = 1000;
  return c;
}

// A real session file of `algorithm`: two iterations, a ranking, a MORE pool or a warm eta.
json saved_session(const std::string& algorithm, const fs::path& path) {
  LearningSession s(tiny(algorithm), true);
  s.step();
  s.step();
  EXPECT_TRUE(s.wait_for_iteration(2, std::chrono::seconds(60)));
  RankingEvent e;
  e.outcome_space = s.snapshot()->outcome;
  e.outcomes = s.snapshot()->last->outcomes.topRows(3);
  e.order = {2, 0, 1};
  s.add_ranking(e);
  s.set_alpha(2);
  EXPECT_EQ(s.save(path.string()).get(), "");
  return json::parse(read_file(path));
}

void pointers(const json& j, const json::json_pointer& at, std::vector<json::json_pointer>& out) {
  out.push_back(at);
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) pointers(value, at / key, out);
  } else if (j.is_array()) {
    // Every element of short arrays; the first and last of long ones (the state words, the pool).
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (j.size() <= 8 || i == 0 || i + 1 == j.size()) pointers(j[i], at / i, out);
    }
  }
}

json hostile_value(std::mt19937& rng) {
  static const std::vector<json> values = {1e308,
                                           -1e308,
                                           0,
                                           -1,
                                           0.5,
                                           4294967296LL,
                                           4294967298LL,
                                           9223372036854775807LL,
                                           json(~std::uint64_t{0}),
                                           65536,
                                           100000,
                                           1e-320,
                                           "",
                                           "x",
                                           true,
                                           nullptr,
                                           json::array(),
                                           json::object(),
                                           json::array({1e308}),
                                           json::array({json::array({1e308, -1e308})}),
                                           "-inf",
                                           "nan"};
  return values[std::uniform_int_distribution<std::size_t>(0, values.size() - 1)(rng)];
}

// One mutation of the value at `at` (or of its parent, for a removal).
void mutate(json& doc, const json::json_pointer& at, std::mt19937& rng) {
  json& v = doc[at];
  switch (std::uniform_int_distribution<int>(0, 5)(rng)) {
    case 0:
    case 1:
      v = hostile_value(rng);
      break;
    case 2:
      if (at.empty()) break;
      if (doc[at.parent_pointer()].is_object()) {
        doc[at.parent_pointer()].erase(at.back());
      } else {
        v = nullptr;
      }
      break;
    case 3:  // grow an array (duplicates: the size no longer fits), or replace by a long one
      if (v.is_array() && !v.empty()) {
        const json copy = v;
        for (const auto& x : copy) v.push_back(x);
      } else {
        v = json::array();
        for (int i = 0; i < 2000; ++i) v.push_back(i);
      }
      break;
    case 4:  // shrink
      if (v.is_array() && !v.empty()) {
        v.erase(v.size() - 1);
      } else if (v.is_number()) {
        v = -v.get<double>();
      }
      break;
    default:  // scale a number
      if (v.is_number()) v = v.get<double>() * 1e200;
      break;
  }
}

// Loads and runs one iteration, under a deadline: a hang fails the binary instead of the suite
// waiting for ever. Returns "" if it loaded and ran, the InputError's message if refused.
std::string load_and_step(const fs::path& path) {
  auto job = std::async(std::launch::async, [&]() -> std::string {
    try {
      auto s = LearningSession::load(path.string());
      const int before = s->snapshot()->iteration;
      s->step();
      if (!s->wait_for_iteration(before + 1, std::chrono::seconds(60))) return "HANG";
      return "";
    } catch (const InputError& e) {
      return std::string("refused: ") + e.what();
    }
  });
  if (job.wait_for(std::chrono::seconds(60)) == std::future_status::timeout) {
    std::fprintf(stderr, "FAILED: loading %s did not end within 60 s\n", path.c_str());
    std::_Exit(1);
  }
  return job.get();  // any other exception fails the test here
}

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("es_session_fuzz_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

TEST(SessionFileFuzz, TargetedHostileFieldsAreRefusedWithTheirName) {
  const fs::path dir = scratch();
  const json good = saved_session("empowered", dir / "good.json");
  ASSERT_EQ(load_and_step(dir / "good.json"), "");
  struct Case {
    const char* pointer;
    json value;
    const char* needle;
  };
  const std::vector<Case> cases = {
      {"/policy/cov/0/0", 1e308, "policy.cov"},
      {"/policy/cov/0/1", 1e30, "policy.cov"},
      {"/policy/mean/3", -1e300, "policy.mean"},
      // The policy's factor: lower triangular with a positive diagonal, and the factor of cov.
      {"/policy/chol/0/1", 0.5, "policy.chol"},
      {"/policy/chol/1/1", -1.0, "policy.chol"},
      {"/policy/chol/2/0", 3.0, "policy.chol"},
      {"/feedback/middle-joint/lattice", 65536, "lattice"},
      {"/config/threads", 100000, "threads"},
      {"/config/samples", 4294967306LL, "samples"},
      {"/iteration", 4294967296LL, "iteration"},
      {"/iteration", 3, "history"},
      {"/alpha", 1e308, "alpha"},
      {"/update_state/eta", "fast", "eta"},
      {"/history/1/iteration", 7, "history[1]"},
      {"/config/task_options", json{{"link_length", 1e308}}, "link_length"},
      {"/feedback/middle-joint/events/0/order", json::array({0, 0, 1}), "permutation"},
      {"/feedback/middle-joint/events/0/kind", "sideways", "kind"},
      {"/feedback/end-effector", json::object(), "feedback"},
      {"/version", 2, "version"},
  };
  for (const auto& c : cases) {
    json doc = good;
    doc[json::json_pointer(c.pointer)] = c.value;
    write_file_atomically(dir / "bad.json", doc.dump());
    const std::string result = load_and_step(dir / "bad.json");
    EXPECT_NE(result.find("refused"), std::string::npos) << c.pointer << " accepted";
    EXPECT_NE(result.find(c.needle), std::string::npos) << c.pointer << ": " << result;
  }
  // A file without the factor (written before it was saved) loads from its covariance.
  json legacy = good;
  ASSERT_TRUE(legacy["policy"].contains("chol"));
  legacy["policy"].erase("chol");
  write_file_atomically(dir / "legacy.json", legacy.dump());
  EXPECT_EQ(load_and_step(dir / "legacy.json"), "");
  // A generator state of zeros would spin the normal distribution's rejection loop for ever.
  json doc = good;
  std::string zeros;
  for (int i = 0; i < 312; ++i) zeros += "0 ";
  doc["rng_state"] = zeros + "312";
  write_file_atomically(dir / "bad.json", doc.dump());
  EXPECT_NE(load_and_step(dir / "bad.json").find("all zeros"), std::string::npos);
}

TEST(SessionFileFuzz, SeededMutationsLoadAndRunOrAreRefused) {
  const fs::path dir = scratch();
  int refused = 0, loaded = 0;
  for (const std::string algorithm : {"empowered", "more"}) {
    const json good = saved_session(algorithm, dir / ("good_" + algorithm + ".json"));
    std::vector<json::json_pointer> all;
    pointers(good, json::json_pointer(), all);
    std::mt19937 rng(algorithm == "more" ? 11u : 7u);
    for (int round = 0; round < 150; ++round) {
      json doc = good;
      const int count = std::uniform_int_distribution<int>(1, 3)(rng);
      for (int k = 0; k < count; ++k) {
        const auto& at = all[std::uniform_int_distribution<std::size_t>(0, all.size() - 1)(rng)];
        if (doc.contains(at)) mutate(doc, at, rng);
      }
      std::string text = doc.dump();
      if (round % 10 == 9) text.resize(std::uniform_int_distribution<std::size_t>(0, text.size())(rng));  // truncated
      if (round % 10 == 4) text[std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng)] = '\x01';
      write_file_atomically(dir / "mutated.json", text);
      const std::string result = load_and_step(dir / "mutated.json");
      ASSERT_NE(result, "HANG") << "round " << round;
      (result.empty() ? loaded : refused)++;
    }
  }
  std::printf("%d mutated session files loaded and ran, %d refused\n", loaded, refused);
  EXPECT_GT(refused, 100);  // nearly every mutation breaks something a loader must notice
  EXPECT_GT(loaded, 0);     // and some leave a valid session (e.g. a changed metric)
  fs::remove_all(dir);
}

}  // namespace
}  // namespace es
