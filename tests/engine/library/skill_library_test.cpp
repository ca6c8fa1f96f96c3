// Skill library files (engine/library/skill_library.hpp): written and read back exactly, and
// rejected when foreign, from another version, inconsistent or empty.
#include "engine/library/skill_library.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/error.hpp"

namespace es {
namespace {

SkillLibrary reacher_library(int n) {
  SkillLibrary l;
  l.task = "reacher";
  l.task_options = nlohmann::json::object();
  l.outcome_space = "middle-joint";
  l.algorithm = "empowered";
  l.beta = 1000;
  l.source = "test";
  l.policy = l.make_task()->initial_policy();
  Rng rng(3);
  l.theta = l.policy.sample(rng, n);
  l.outcome = Mat::Random(n, 2);
  l.reward = Vec::Random(n);
  for (int i = 0; i < n; ++i) l.iteration.push_back(70 + i % 5);
  return l;
}

TEST(SkillLibrary, RoundTripsThroughItsFileExactly) {
  const SkillLibrary l = reacher_library(7);
  const auto path = std::filesystem::temp_directory_path() / "es_skill_library_test.json";
  write_library(path, l);
  const SkillLibrary r = read_library(path);
  std::filesystem::remove(path);
  EXPECT_EQ(r.task, l.task);
  EXPECT_EQ(r.outcome_space, l.outcome_space);
  EXPECT_EQ(r.theta, l.theta);
  EXPECT_EQ(r.outcome, l.outcome);
  EXPECT_EQ(r.reward, l.reward);
  EXPECT_EQ(r.iteration, l.iteration);
  EXPECT_EQ(r.policy.mean(), l.policy.mean());
  EXPECT_EQ(library_to_json(r), library_to_json(l));
}

TEST(SkillLibrary, RejectsForeignVersionedInconsistentAndEmptyFiles) {
  const nlohmann::json good = library_to_json(reacher_library(3));
  auto rejects = [&](nlohmann::json j, const std::string& needle) {
    try {
      library_from_json(j, "lib");
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  rejects({{"trials", 1}}, "not a skill library");
  nlohmann::json j = good;
  j["version"] = 2;
  rejects(j, "version 2");
  j = good;
  j["colour"] = "red";
  rejects(j, "colour");
  j = good;
  j["task"] = "juggling";
  rejects(j, "juggling");
  j = good;
  j["outcome_space"] = "middle-joint-zone";
  rejects(j, "finite");
  j = good;
  j["skills"]["reward"].push_back(1.0);
  rejects(j, "reward");
  j = good;
  j["skills"]["theta"][0][0] = nullptr;
  rejects(j, "theta[0]");
  j = good;
  for (const char* k : {"theta", "outcome", "reward", "iteration"}) j["skills"][k] = nlohmann::json::array();
  rejects(j, "no skills");
  EXPECT_NO_THROW(library_from_json(good, "lib"));
}

}  // namespace
}  // namespace es
