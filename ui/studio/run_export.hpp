#pragma once
// The current state of a live learner as the ExperimentResult of a one-trial run, so that
// write_run_directory produces what `empowered export` and `figures` read.
#include "engine/learning/experiment.hpp"
#include "engine/learning/session.hpp"

namespace es::studio {
// Throws es::InputError if no iteration has completed yet.
ExperimentResult experiment_result(const Snapshot& s);
}  // namespace es::studio
