#pragma once
// One episode in a fresh Bullet world: the (possibly noisy) serve flies, the racket follows the
// robot's joint trajectory through forward kinematics, and a LandingTracker extracts the
// outcome. Shared by the task (DMP strokes) and the tests (the demonstration itself).
#include <functional>
#include <string>

#include "engine/tasks/table_tennis/landing.hpp"
#include "engine/tasks/table_tennis/robot_arm.hpp"
#include "engine/tasks/table_tennis/table_tennis_options.hpp"
#include "engine/tasks/table_tennis/table_tennis_trace.hpp"

namespace es {

struct StrokeResult {
  LandingInfo info;
  bool valid = true;
  std::string warning;  // why the simulation went wrong
  int steps = 0;        // last step simulated
  BallState ball;       // the ball's state after it
};

// Joint positions at step n (time n dt since the serve).
using JointSchedule = std::function<void(int step, Vec& q)>;

// `ball` is the ball's state at step first_step (0: the serve). Ends once the outcome is known,
// `miss_time` after the serve without a touch, or at max_duration. Appends to `trace` (samples
// every trace->dt, the one at first_step included only when first_step is 0) when not null.
StrokeResult simulate_stroke(const TableTennisOptions& o, const RobotArm& arm, const BallState& ball, int first_step,
                             const JointSchedule& joints, double miss_time, TableTennisTrace* trace);

}  // namespace es
