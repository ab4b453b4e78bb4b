// A replay of an exported run in MuJoCo by exactly the protocol of mjcf/mujoco_export.h:
// load OUT/model.xml, reset to the keyframe "start", then before every mj_step set ctrl to
// OUT/ctrl.csv linearly interpolated at data.time; nothing else. The object's pose is
// compared with the run's rows (trajectory.csv) at the end of every phase and at every step.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "fingergait/sim/trajectory.h"

namespace fingergait::mujoco_test {

struct PoseError {
  double t = 0.0;
  double dtheta = 0.0;  // MuJoCo's θ − the run's, rad
  double dxy = 0.0;     // |p − p_run|
};

struct Replay {
  std::vector<PoseError> phase_ends;  // one per phase, at its last row's time
  PoseError final;                    // at the last row
  PoseError largest_dtheta;           // the step of largest |Δθ| against the rows interpolated
  PoseError largest_dxy;
  long steps = 0;
  double largest_contact_force = 0.0;  // the largest normal force of any contact, N
};

// Throws std::runtime_error with MuJoCo's message when the model does not load.
// trace_every > 0: every so many steps a line on standard error (time, θ, the contacts).
Replay replay(const std::filesystem::path& out, const std::vector<sim::TrajectoryRow>& rows,
              long trace_every = 0);

// "final Δθ +0.012°, Δxy 0.0003; largest Δθ 0.101° (t 3.2), Δxy 0.004 (t 7.1)".
std::string describe(const Replay& r);

}  // namespace fingergait::mujoco_test
