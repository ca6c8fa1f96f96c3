#pragma once
// An outcome space O (Sec. II-A): the part of a rollout the intrinsic motivation measures the
// entropy of. Continuous spaces have a bounded domain box over which eq. 7's integral is taken;
// finite spaces (Sec. II-B) have a list of classes and an outcome is a class index.
#include <string>
#include <vector>

#include "engine/core/types.hpp"

namespace es {

struct OutcomeSpace {
  std::string name;         // e.g. "middle-joint"
  std::string description;  // one line for help texts and the UI
  std::string unit;         // of each coordinate, e.g. "m"
  int dim = 2;              // coordinates of a continuous outcome; 1 for finite spaces
  bool finite = false;
  Vec lo, hi;  // domain box of a continuous space
  // The task's region of interest inside the domain: where a user would ask a skill library for
  // an outcome (`empowered select --targets region`). Empty: the whole domain box.
  Vec region_lo, region_hi;
  std::vector<std::string> labels;  // classes of a finite space

  int classes() const { return static_cast<int>(labels.size()); }
};

}  // namespace es
