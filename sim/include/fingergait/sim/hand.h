// Kinematics of the planar 3R fingers (model.h): forward kinematics, the Jacobian of the
// fingertip body, and inverse kinematics that puts a fingertip in contact with the object.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fingergait/sim/model.h"

namespace fingergait::sim {

// Forward kinematics of one finger:
//   φ_j = base angle + q_1 + … + q_j,
//   p_WJ1 = base position,  p_WJ(j+1) = p_WJj + l_j (cos φ_j, sin φ_j),
//   c = p_WJ4, the tip centre.
// J maps q̇ to the tip body's twist (ċ_x, ċ_y, φ̇_3):
//   ∂c/∂q_k = Σ_{j ≥ k} l_j (−sin φ_j, cos φ_j),  ∂φ_3/∂q_k = 1.
// det J = l_1 l_2 sin(q_2): singular when links 1 and 2 are aligned.
struct FingerKinematics {
  std::array<Vec2, 4> joints;   // p_W of joints 1, 2, 3 and of the tip centre
  std::array<double, 3> phi{};  // link angles φ_1, φ_2, φ_3 in W
  Eigen::Matrix3d J;            // rows: ċ_x, ċ_y, φ̇_3
  const Vec2& tip_centre() const { return joints[3]; }
};
FingerKinematics forward_kinematics(const FingerModel& finger, const std::array<double, 3>& q);

// All joint solutions that put the tip centre at c_W with link 3 along φ_3: the wrist
// w = c − l_3 (cos φ_3, sin φ_3) solved for the 2R chain of links 1, 2 (elbow +1 / −1);
// none when w is out of reach. Angles are wrapped to (−π, π].
std::vector<std::array<double, 3>> inverse_kinematics(const FingerModel& finger, const Vec2& c_W,
                                                      double phi3);
// The solution above whose elbow sign(q_2) (+1 for q_2 ≥ 0) is `elbow`, if there is one.
std::optional<std::array<double, 3>> inverse_kinematics(const FingerModel& finger, const Vec2& c_W,
                                                        double phi3, int elbow);

// The range joint j (0-based) keeps to: its limits (model.h: FingerModel::limits), and for
// joints 2 and 3 (j = 1, 2) of a finger with a fold limit F also [−F + 2πk, F + 2πk], the
// turn k nearest the limits' midpoint (k = 0 without limits): their intersection. It is one
// interval of positive width when fold_sides(limits, F) is 1, which the scenario reader
// demands. None: the joint turns freely.
std::optional<JointLimits> joint_range(const FingerModel& finger, std::size_t j);
// How many of the intervals [−F + 2πk, F + 2πk] the limits overlap by more than a point: 1
// for limits on one side of the fold (±π + 2πk), 0 for limits wholly in it, more for limits
// that span it (a joint cannot pass from one side to another without folding through).
int fold_sides(const JointLimits& limits, double fold);

// Joint ranges (joint_range above: the limits and the fold limit; "limits" below). q within
// them: every joint with a range has lower ≤ q_j ≤ upper, q compared as it is. into_limits
// moves each joint with a range that is not within it by the whole turns that bring it
// within, if any do (inverse kinematics wraps its angles to (−π, π]; limits may lie
// beyond); false when some joint cannot be brought within its range, q then unspecified.
// joint_outside_limits: the first joint of q (0-based) outside its range, −1 for none.
bool into_limits(const FingerModel& finger, std::array<double, 3>& q);
int joint_outside_limits(const FingerModel& finger, const std::array<double, 3>& q);
// Joint j (0-based) of q against its range, for messages, naming the bound q passes: "joint 2
// at 160°, outside its limits [-90°, 120°]" where the limits' bound is the range's, or "…
// outside its fold limit [-150°, 150°] (hand.self_interference)" where the fold's is.
std::string joint_outside_words(const FingerModel& finger, const std::array<double, 3>& q,
                                std::size_t j);

}  // namespace fingergait::sim
