#include "fingergait/sim/hand.h"

#include <algorithm>
#include <cmath>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"

namespace fingergait::sim {
namespace {

double wrap_angle(double a) { return std::remainder(a, kTwoPi); }

}  // namespace

FingerKinematics forward_kinematics(const FingerModel& finger, const std::array<double, 3>& q) {
  FingerKinematics k;
  k.joints[0] = finger.X_WB.p;
  double phi = finger.X_WB.theta;
  std::array<Vec2, 3> step;
  for (int j = 0; j < 3; ++j) {
    phi += q[j];
    k.phi[j] = phi;
    step[j] = finger.links[j] * Vec2(std::cos(phi), std::sin(phi));
    k.joints[j + 1] = k.joints[j] + step[j];
  }
  // ∂c/∂q_k = Σ_{j ≥ k} J step_j, ∂φ_3/∂q_k = 1.
  Vec2 tail = Vec2::Zero();
  for (int col = 2; col >= 0; --col) {
    tail += perp(step[col]);
    k.J(0, col) = tail.x();
    k.J(1, col) = tail.y();
    k.J(2, col) = 1.0;
  }
  return k;
}

std::vector<std::array<double, 3>> inverse_kinematics(const FingerModel& finger, const Vec2& c_W,
                                                      double phi3) {
  const auto& [l1, l2, l3] = finger.links;
  // The wrist (distal end of link 2) in the base frame.
  const Vec2 w_W = c_W - l3 * Vec2(std::cos(phi3), std::sin(phi3));
  const Vec2 w = rotate(-finger.X_WB.theta, w_W - finger.X_WB.p);
  const double d2 = w.squaredNorm();
  const double cos_q2 = (d2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  std::vector<std::array<double, 3>> solutions;
  if (!(std::fabs(cos_q2) <= 1.0)) return solutions;
  for (const int elbow : {1, -1}) {
    const double q2 = elbow * std::acos(cos_q2);
    const double q1 =
        std::atan2(w.y(), w.x()) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
    const double q3 = phi3 - finger.X_WB.theta - q1 - q2;
    solutions.push_back({wrap_angle(q1), wrap_angle(q2), wrap_angle(q3)});
    if (cos_q2 == 1.0 || cos_q2 == -1.0) break;  // one solution at the workspace boundary
  }
  return solutions;
}

std::optional<std::array<double, 3>> inverse_kinematics(const FingerModel& finger, const Vec2& c_W,
                                                        double phi3, int elbow) {
  for (const auto& q : inverse_kinematics(finger, c_W, phi3))
    if ((q[1] >= 0 ? 1 : -1) == elbow) return q;
  return std::nullopt;
}

std::optional<JointLimits> joint_range(const FingerModel& finger, std::size_t j) {
  FINGERGAIT_DEMAND(j < 3);
  const std::optional<JointLimits>& l = finger.limits[j];
  if (j == 0 || !finger.fold_limit) return l;
  const double fold = *finger.fold_limit;
  if (!l) return JointLimits{-fold, fold};
  const double turn = kTwoPi * std::round(0.5 * (l->lower + l->upper) / kTwoPi);
  return JointLimits{std::max(l->lower, turn - fold), std::min(l->upper, turn + fold)};
}

bool into_limits(const FingerModel& finger, std::array<double, 3>& q) {
  for (std::size_t j = 0; j < 3; ++j) {
    const std::optional<JointLimits> l = joint_range(finger, j);
    if (!l || (q[j] >= l->lower && q[j] <= l->upper)) continue;
    const double turned = q[j] + kTwoPi * std::ceil((l->lower - q[j]) / kTwoPi);
    if (!(turned >= l->lower && turned <= l->upper)) return false;
    q[j] = turned;
  }
  return true;
}

int joint_outside_limits(const FingerModel& finger, const std::array<double, 3>& q) {
  for (std::size_t j = 0; j < 3; ++j) {
    const std::optional<JointLimits> l = joint_range(finger, j);
    if (l && !(q[j] >= l->lower && q[j] <= l->upper)) return static_cast<int>(j);
  }
  return -1;
}

int fold_sides(const JointLimits& limits, double fold) {
  int sides = 0;
  const long first = std::lround(std::floor((limits.lower - fold) / kTwoPi));
  const long last = std::lround(std::ceil((limits.upper + fold) / kTwoPi));
  for (long k = first; k <= last; ++k) {
    const double turn = kTwoPi * static_cast<double>(k);
    sides += std::min(limits.upper, turn + fold) > std::max(limits.lower, turn - fold);
  }
  return sides;
}

std::string joint_outside_words(const FingerModel& finger, const std::array<double, 3>& q,
                                std::size_t j) {
  const std::optional<JointLimits> range = joint_range(finger, j);
  FINGERGAIT_DEMAND(range.has_value());
  const std::optional<JointLimits>& limits = finger.limits[j];
  const bool below = q[j] < range->lower;
  // The bound passed is the limits' own, or the fold's.
  const bool fold =
      !limits || (below ? range->lower != limits->lower : range->upper != limits->upper);
  JointLimits shown = limits.value_or(JointLimits{});
  if (fold) {
    const double turn = kTwoPi * std::round(0.5 * (range->lower + range->upper) / kTwoPi);
    shown = JointLimits{turn - *finger.fold_limit, turn + *finger.fold_limit};
  }
  return "joint " + std::to_string(j + 1) + " at " + format_significant(q[j] / kDeg, 6) +
         "°, outside its " + (fold ? "fold limit [" : "limits [") +
         format_significant(shown.lower / kDeg, 6) + "°, " +
         format_significant(shown.upper / kDeg, 6) + "°]" +
         (fold ? " (hand.self_interference)" : "");
}

}  // namespace fingergait::sim
