#include "engine/rally/skill_chooser.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/core/error.hpp"

namespace es {
namespace {

std::vector<int> table_skills(const ChooserSkills& s) {
  std::vector<int> out;
  for (std::size_t i = 0; i < s.on_table.size(); ++i) {
    if (s.on_table[i]) out.push_back(static_cast<int>(i));
  }
  if (out.empty())
    throw InputError("no skill of the library lands on the opponent's half; random and adaptive need one");
  return out;
}

class FixedChooser final : public SkillChooser {
 public:
  explicit FixedChooser(int mean) : mean_(mean) {}
  int choose(Rng&) override { return mean_; }
  void observe(int, bool, bool) override {}

 private:
  int mean_;
};

class RandomChooser final : public SkillChooser {
 public:
  explicit RandomChooser(std::vector<int> skills) : skills_(std::move(skills)) {}
  int choose(Rng& rng) override { return skills_[rng.index(skills_.size())]; }
  void observe(int, bool, bool) override {}

 private:
  std::vector<int> skills_;
};

class Exp3Chooser final : public SkillChooser {
 public:
  Exp3Chooser(const ChooserSkills& s, const AdaptiveSettings& a) : settings_(a) {
    std::map<int, std::vector<int>> by_cell;
    for (int i : table_skills(s)) by_cell[s.cell[static_cast<std::size_t>(i)]].push_back(i);
    for (auto& [cell, skills] : by_cell) {
      cells_.push_back(cell);
      members_.push_back(std::move(skills));
    }
    log_w_.assign(cells_.size(), 0.0);
    uses_.assign(s.on_table.size(), 0);
    misses_.assign(s.on_table.size(), 0);
  }

  int choose(Rng& rng) override {
    const std::vector<double> p = probabilities();
    double u = rng.uniform(), acc = 0;
    arm_ = static_cast<int>(p.size()) - 1;
    for (std::size_t a = 0; a < p.size(); ++a) {
      acc += p[a];
      if (u < acc) {
        arm_ = static_cast<int>(a);
        break;
      }
    }
    p_arm_ = p[static_cast<std::size_t>(arm_)];
    std::vector<int> allowed;
    for (int i : members_[static_cast<std::size_t>(arm_)]) {
      if (allowed_skill(i)) allowed.push_back(i);
    }
    // Every skill of the cell missed too often: the cell's first one keeps the game going (its
    // weight falls with each point lost).
    if (allowed.empty()) allowed.push_back(members_[static_cast<std::size_t>(arm_)].front());
    return allowed[rng.index(allowed.size())];
  }

  void observe(int skill, bool on_table, bool won) override {
    auto& u = uses_[static_cast<std::size_t>(skill)];
    ++u;
    if (!on_table) ++misses_[static_cast<std::size_t>(skill)];
    // EXP3: the importance-weighted reward of the arm played.
    const double x = won ? 1.0 : 0.0;
    log_w_[static_cast<std::size_t>(arm_)] += settings_.gamma * (x / p_arm_) / static_cast<double>(cells_.size());
  }

  int last_cell() const override { return arm_ >= 0 ? cells_[static_cast<std::size_t>(arm_)] : -1; }

 private:
  bool allowed_skill(int i) const {
    const int n = uses_[static_cast<std::size_t>(i)];
    if (n < settings_.min_uses_for_miss_rate) return true;
    return static_cast<double>(misses_[static_cast<std::size_t>(i)]) <= settings_.max_miss_rate * n;
  }
  std::vector<double> probabilities() const {
    const double top = *std::max_element(log_w_.begin(), log_w_.end());
    std::vector<double> p(log_w_.size());
    double sum = 0;
    for (std::size_t a = 0; a < p.size(); ++a) sum += p[a] = std::exp(log_w_[a] - top);
    const double K = static_cast<double>(p.size());
    for (double& x : p) x = (1 - settings_.gamma) * x / sum + settings_.gamma / K;
    return p;
  }

  AdaptiveSettings settings_;
  std::vector<int> cells_;
  std::vector<std::vector<int>> members_;
  std::vector<double> log_w_;  // log weights, kept relative to their maximum when used
  std::vector<int> uses_, misses_;
  int arm_ = -1;
  double p_arm_ = 1;
};

}  // namespace

ChooserKind chooser_from_name(const std::string& name) {
  if (name == "fixed") return ChooserKind::kFixed;
  if (name == "random") return ChooserKind::kRandom;
  if (name == "adaptive") return ChooserKind::kAdaptive;
  throw InputError("unknown chooser '" + name + "' (known: fixed, random, adaptive)");
}

std::string chooser_name(ChooserKind k) {
  switch (k) {
    case ChooserKind::kFixed:
      return "fixed";
    case ChooserKind::kRandom:
      return "random";
    case ChooserKind::kAdaptive:
      return "adaptive";
  }
  return "?";
}

std::unique_ptr<SkillChooser> make_chooser(ChooserKind kind, const ChooserSkills& skills,
                                           const AdaptiveSettings& adaptive) {
  switch (kind) {
    case ChooserKind::kFixed:
      return std::make_unique<FixedChooser>(skills.mean_index);
    case ChooserKind::kRandom:
      return std::make_unique<RandomChooser>(table_skills(skills));
    case ChooserKind::kAdaptive:
      return std::make_unique<Exp3Chooser>(skills, adaptive);
  }
  throw InputError("unknown chooser");
}

}  // namespace es
