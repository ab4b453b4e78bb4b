// Scenarios: a Model, the initial state and the list of phases, read from YAML.
//
// The format (every key; defaults in one place, ScenarioDefaults below):
//
//   object: ellipse:4,2.5            # a core SPEC (curve.h)
//   mu: 0.3
//   hand:
//     tip_radius: 0.7                # default for every finger
//     link_width: 0.2                # default for every finger
//     fingers:
//       - base: [x, y, angle_deg]    # base pose in the world; angle in degrees
//         links: [l1, l2, l3]
//         tip_radius: 0.7            # optional, overrides hand.tip_radius
//         link_width: 0.2            # optional
//         joint_limits_deg: [[lo, hi], null, [lo, hi]]   # optional, per joint
//   initial:
//     pose: [x, y, theta_deg]        # the object's pose X_WO
//     fingers:                       # one entry per finger, in order
//       - contact: {u: 1.5708, phi3_deg: -90, elbow: 1}  # in contact at u; IK with link 3
//                                                         # along phi3 and elbow ±1
//       - joints_deg: [q1, q2, q3]   # or: not in contact, at these joint angles
//   integrator: {method: adams, rtol: 1e-10, atol: 1e-12, max_steps: 200000}
//   clearance_threshold: 0.05
//   curve_tolerance: 0.001
//   frames: 40                       # frames rendered at fixed times (issue 4)
//   phases:
//     - roll: {rotation_deg: 24, center: [0, 0], duration: 1.0,
//              translation: [0, 0], rolling_weight: 0}
//     - gait: {finger: 3, u: 2.0, phi3_deg: -80, elbow: 1, duration: 0.5,
//              lift: 0.3, samples: 30}          # u: null lifts the finger and parks it
//                                               # at joints_deg: [..]
//
// Loading validates everything and throws InputError with one line naming the file, the
// line and the field: "scenario.yaml line 12: phases[2].roll.duration: must be > 0".
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/sim/model.h"

namespace fingergait::sim {

// How a finger starts or ends: in contact at u (IK with link 3 along phi3, elbow ±1), or
// free at given joint angles.
struct FingerPlacement {
  std::optional<double> u;               // in contact at p_O(u)
  double phi3 = 0.0;                     // rad, link 3's angle in W at the contact
  int elbow = 1;                         // +1 or −1: sign of q_2
  std::optional<std::array<double, 3>> joints;  // rad; when not in contact
};

// The object turns by `rotation` about `center` (in W) and translates by `translation`,
// both with the quintic profile s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, τ = (t − t_0)/duration, which
// starts and ends at rest; the touching fingers roll on it without slipping.
struct RollPhase {
  double rotation = 0.0;   // rad
  Vec2 center = Vec2::Zero();
  Vec2 translation = Vec2::Zero();
  double duration = 1.0;   // > 0
  // Redundancy resolution: the rolling rate u̇ of each contact minimises
  // |q̇|² + rolling_weight · (ds_o/dt)², the joint speed plus a penalty on rolling.
  double rolling_weight = 0.0;
};

// One finger lifts (only if the other touching fingers are force-closure), moves through
// free space and is put down at `target` (or parked at target.joints).
struct GaitPhase {
  int finger = 0;           // 0-based
  FingerPlacement target;
  double duration = 0.5;    // > 0
  double lift = 0.3;        // the tip backs off along the normal by this much first
  int samples = 30;         // checked samples per path segment
};

using Phase = std::variant<RollPhase, GaitPhase>;

struct Scenario {
  std::string source;  // the file it was read from
  Model model;
  Pose2 initial_pose;
  std::vector<FingerPlacement> initial;  // one per finger
  std::vector<Phase> phases;
  int frames = 40;
};

Scenario load_scenario(const std::string& path);
Scenario parse_scenario(const std::string& yaml_text, const std::string& source);

}  // namespace fingergait::sim
