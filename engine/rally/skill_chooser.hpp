#pragma once
// Higher-level policies that pick the next skill of a rally from a library (the paper's Sec. V:
// "a higher level policy to select the most appropriate skill ... in an adversarial setting").
//   fixed     always the library's final policy mean: what plain REPS plays;
//   random    uniform over the skills whose screening rollout landed on the opponent's half;
//   adaptive  EXP3 (Auer et al. 2002) over a partition of those skills by where they land (the
//             cells of the task's 3 x 3 landing-zone grid that hold a skill), rewarded 1 for a
//             return the opponent does not reach; within a cell a skill is drawn uniformly. It
//             keeps mixing (exploration rate gamma), which is what keeps it unpredictable, and
//             never plays a skill whose observed miss rate exceeds max_miss_rate.
#include <memory>
#include <string>
#include <vector>

#include "engine/core/rng.hpp"

namespace es {

enum class ChooserKind { kFixed, kRandom, kAdaptive };
ChooserKind chooser_from_name(const std::string& name);  // "fixed" | "random" | "adaptive"
std::string chooser_name(ChooserKind k);

// What the chooser knows of the library: per skill, whether its screening rollout landed on the
// opponent's half and in which cell; the mean's index (the fixed choice).
struct ChooserSkills {
  std::vector<bool> on_table;
  std::vector<int> cell;  // -1 off the table
  int mean_index = 0;
};

struct AdaptiveSettings {
  double gamma = 0.1;          // EXP3's exploration rate
  double max_miss_rate = 0.2;  // a skill above this observed rate of missing the table is dropped
  int min_uses_for_miss_rate = 3;
};

class SkillChooser {
 public:
  virtual ~SkillChooser() = default;
  virtual int choose(Rng& rng) = 0;
  // The outcome of playing `skill`: whether it landed on the table, and whether the opponent
  // failed to reach it (the point won).
  virtual void observe(int skill, bool on_table, bool won) = 0;
  // The cell the last choice came from (-1 when the chooser has no cells).
  virtual int last_cell() const { return -1; }
};

// Throws InputError if no skill landed on the table (random, adaptive).
std::unique_ptr<SkillChooser> make_chooser(ChooserKind kind, const ChooserSkills& skills,
                                           const AdaptiveSettings& adaptive = {});

}  // namespace es
