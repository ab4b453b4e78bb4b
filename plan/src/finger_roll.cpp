// One finger rolling alone (finger_roll.h).
#include "finger_roll.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "fingergait/core/error.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/rolling.h"

namespace fingergait::plan {

FingerRollPath roll_alone(const sim::Model& model, const sim::InterferenceChecker& checker,
                          const sim::State& s, int f, const std::array<double, 3>& q0, double u0,
                          const RollAlone& how) {
  FingerRollPath out;
  const auto fi = static_cast<std::size_t>(f);
  FINGERGAIT_DEMAND(fi < model.fingers.size() && s.q.size() == model.fingers.size());
  const sim::FingerModel& finger = model.fingers[fi];
  const double total = std::min(how.extent, how.reach_max);
  const double step = how.step;
  const int steps = static_cast<int>(std::ceil(total / step - 1e-9));
  const Twist2& V = how.velocity;
  const auto pose_at = [&](double alpha) {
    return Pose2{s.X_WO.p + alpha * V.v, s.X_WO.theta + alpha * V.omega};
  };
  std::vector<std::array<double, 3>> q = s.q;
  std::vector<bool> touching = sim::touching_mask(s);
  touching[fi] = true;
  using Y = std::array<double, 4>;  // q1, q2, q3, u
  const auto rate = [&](double alpha, const Y& y, Y& dy) {
    const sim::RollingRates r = sim::rolling_rates(finger, {y[0], y[1], y[2]}, *model.curve, y[3],
                                                   pose_at(alpha), V, how.rolling_weight);
    dy = {r.qdot[0], r.qdot[1], r.qdot[2], r.udot};
  };
  // One RK4 step in α from (a, y) by h: the state after it, or nullopt where a joint leaves
  // its limits or the clearance falls to the threshold there.
  const auto advance = [&](double a, const Y& y, double h) -> std::optional<Y> {
    Y k1, k2, k3, k4, t, next = y;
    rate(a, y, k1);
    for (int j = 0; j < 4; ++j) t[j] = y[j] + 0.5 * h * k1[j];
    rate(a + 0.5 * h, t, k2);
    for (int j = 0; j < 4; ++j) t[j] = y[j] + 0.5 * h * k2[j];
    rate(a + 0.5 * h, t, k3);
    for (int j = 0; j < 4; ++j) t[j] = y[j] + h * k3[j];
    rate(a + h, t, k4);
    for (int j = 0; j < 4; ++j) next[j] += h / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    for (std::size_t j = 0; j < 3; ++j)
      if (const auto l = sim::joint_range(finger, j);
          l && (next[j] < l->lower || next[j] > l->upper))
        return std::nullopt;
    // The elbow on the side it started: a step across the straight elbow meets it (the
    // planner keeps no roll's row near it, search.h: Search::usable).
    if (std::sin(next[1]) * std::sin(y[1]) <= 0.0) return std::nullopt;
    q[fi] = {next[0], next[1], next[2]};
    if (!(checker.check_finger(f, pose_at(a + h), q, touching).clearance > how.threshold))
      return std::nullopt;
    return next;
  };
  const auto reached = [&](double alpha, const Y& y) {
    out.reach = alpha;
    out.alpha.push_back(alpha);
    out.u.push_back(y[3]);
  };
  Y y{q0[0], q0[1], q0[2], u0};
  try {
    for (int k = 1; k <= steps; ++k) {
      // Steps of `step`, the last one to `total` exactly.
      const double a = (k - 1) * step;
      const double h = k == steps ? total - a : step;
      if (const std::optional<Y> next = advance(a, y, h)) {
        y = *next;
        reached(a + h, y);
        continue;
      }
      // Stopped within its first step: the step halved says how far it gets (finger_roll.h).
      for (int halving = 1; k == 1 && halving <= how.first_step_halvings; ++halving)
        if (const std::optional<Y> next = advance(0.0, y, std::ldexp(h, -halving))) {
          reached(std::ldexp(h, -halving), *next);
          break;
        }
      return out;
    }
  } catch (const sim::RollingSingularity&) {
  }
  return out;
}

}  // namespace fingergait::plan
