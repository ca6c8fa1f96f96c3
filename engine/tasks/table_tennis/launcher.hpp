#pragma once
// The ball launcher: the nominal serve of the options, plus optional Gaussian noise on each of
// the six launch numbers (std launch_position_noise / launch_velocity_noise), drawn from the
// rollout's seed so that the same seed always serves the same ball.
#include <cstdint>

#include "engine/tasks/table_tennis/ball_flight.hpp"
#include "engine/tasks/table_tennis/table_tennis_options.hpp"

namespace es {

BallState nominal_serve(const TableTennisOptions& o);
BallState serve(const TableTennisOptions& o, std::uint64_t seed);

}  // namespace es
