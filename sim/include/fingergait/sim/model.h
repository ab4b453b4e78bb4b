// The fixed problem (Model) and the changing state (State) of a rolling-manipulation run.
//
// Frames follow fingergait/core/pose.h: W world, O object, B_i the base of finger i,
// L_ij link j of finger i. The object's boundary is the core curve p_O(u) (curve.h).
//
// A finger is a planar 3R chain: its base frame B_i sits at base = (x, y, angle) in W;
// link 1 turns by q_1 from the base's x-axis, link j by q_j from link j − 1 (relative
// joint angles), so link j points along φ_j = angle + q_1 + … + q_j. Joint j sits at the
// proximal end of link j; the circular fingertip of radius tip_radius is centred at the
// distal end of link 3 and rigidly attached to link 3.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/pose.h"

namespace fingergait::sim {

struct JointLimits {
  double lower = 0.0;  // rad
  double upper = 0.0;  // rad, lower < upper
};

// The fold limit: how far joints 2 and 3 may bend either way, 150°, where a hand keeps clear of
// itself (Model::self_interference). Adjacent links share a joint, so their rectangles overlap
// about it at every angle; at a bend of |q| the overlap reaches (w/2) / sin((π − |q|)/2) from
// the joint (links of width w), 1.93 w at 150°, and past 180° the links pass through each
// other. The interference checks leave adjacent links out (interference.h); this bound keeps
// them apart.
inline constexpr double kFoldLimit = 5.0 * kPi / 6.0;  // rad

struct FingerModel {
  Pose2 X_WB;                     // base pose in the world
  std::array<double, 3> links{};  // link lengths l_1, l_2, l_3 > 0
  double link_width = 0.2;        // links are rectangles of this width, centred on the axis
  double tip_radius = 0.7;        // r > 0
  std::array<std::optional<JointLimits>, 3> limits;  // none: the joint turns freely
  // q_2, q_3 within ±fold_limit (in the turn of their limits, if any) as well as within
  // their limits (hand.h: joint_range); none: they may fold through each other. The scenario
  // reader sets it from hand.self_interference.
  std::optional<double> fold_limit = kFoldLimit;
  // The largest normal force its tip may press with and the largest |torque| of any of its
  // joints, against a load and a slide's push (sim/load.h: past_limit); none: not bounded.
  std::optional<double> max_normal_force;
  std::optional<double> max_joint_torque;
};

// An external wrench the grasp must resist (sim/load.h): a force and a torque in W at the
// object's origin, given as such, or a gravity entry, the force m g of a mass m centred at
// the object's origin (torque 0), kept as given so that it is written back so.
struct Load {
  Vec2 force = Vec2::Zero();  // in W
  double torque = 0.0;
  std::optional<Vec2> gravity;  // a gravity entry: force = mass · gravity
  double mass = 0.0;
};

struct IntegratorSettings {
  enum class Method { adams, bdf };
  Method method = Method::adams;
  double rtol = 1e-10;
  double atol = 1e-12;
  long max_steps = 200000;  // per roll phase; more ends the run ("too much work")
  // CVODE's step-size bounds (0: none) and its per-step failure and iteration limits.
  double min_step = 0.0;
  double max_step = 0.0;
  int max_error_test_failures = 7;
  int max_convergence_failures = 10;
  int max_nonlinear_iterations = 3;
};

struct Model {
  std::shared_ptr<const Curve> curve;  // the object's boundary in O
  double mu = 0.3;
  std::vector<FingerModel> fingers;
  IntegratorSettings integrator;
  // Rolling stops when a clearance between bodies that must not touch falls to this.
  double clearance_threshold = 0.05;
  // The largest distance between the true curve and the convex pieces that represent it
  // in the interference checks (the pieces enclose the curve).
  double curve_tolerance = 1e-3;
  // Also keep each finger clear of itself: its tip against its own links 1 and 2, and its
  // link 1 against its link 3 (interference.h), and its adjacent links apart by the fold limit
  // (FingerModel::fold_limit, which the scenario reader sets with this). On by default, since no
  // real finger folds through itself (and MuJoCo ignores collisions within a chain, so no
  // engine would flag it); off lets the links turn 360° past each other, as the paper's
  // drawings allow.
  bool self_interference = true;
  // The loads the touching fingers must carry at every row (none: no load, no forces), and
  // the friction coefficient their contact forces are found with (load.h; none: mu). Not a
  // scenario's key: the planner sets it to mu / planner.mu_margin, so that its plans carry
  // the loads within the limits at that friction too.
  std::vector<Load> loads;
  std::optional<double> load_mu;
};

// Model::self_interference and every finger's fold limit (FingerModel::fold_limit) together, as
// the scenario reader sets them from hand.self_interference.
inline void set_self_interference(Model& model, bool on) {
  model.self_interference = on;
  for (FingerModel& f : model.fingers)
    f.fold_limit = on ? std::optional<double>(kFoldLimit) : std::nullopt;
}

// One fingertip's contact: the object parameter u of the contact point p_O(u), and ψ, the
// angle of the contact point on the tip circle measured in link 3's frame (from link 3's
// axis, counter-clockwise), so the tip's contact point is c + r (cos(φ_3 + ψ), sin(φ_3 + ψ)).
struct Contact {
  bool touching = false;
  double u = 0.0;
  double psi = 0.0;
};

struct State {
  double t = 0.0;
  Pose2 X_WO;                            // the object's pose
  std::vector<std::array<double, 3>> q;  // joint angles, finger-major
  std::vector<Contact> contacts;         // one per finger
};

}  // namespace fingergait::sim
