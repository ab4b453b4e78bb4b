// One finger rolling alone (finger_roll.h).
#include "finger_roll.h"

#include <algorithm>
#include <cmath>

#include "fingergait/sim/grasp.h"
#include "fingergait/sim/rolling.h"

namespace fingergait::plan {

FingerRollPath roll_alone(const sim::Model& model, const sim::InterferenceChecker& checker,
                          const sim::State& s, int f, const std::array<double, 3>& q0, double u0,
                          const RollAlone& how) {
  FingerRollPath out;
  const auto fi = static_cast<std::size_t>(f);
  const sim::FingerModel& finger = model.fingers[fi];
  const double sign = how.rotation >= 0 ? 1.0 : -1.0;
  const double total = std::min(std::abs(how.rotation), how.reach_max);
  const double step = how.step;
  const int steps = static_cast<int>(std::ceil(total / step - 1e-9));
  const Twist2 V{sign, Vec2::Zero()};
  std::vector<std::array<double, 3>> q = s.q;
  std::vector<bool> touching = sim::touching_mask(s);
  touching[fi] = true;
  using Y = std::array<double, 4>;  // q1, q2, q3, u
  const auto rate = [&](double alpha, const Y& y, Y& dy) {
    const Pose2 X{s.X_WO.p, s.X_WO.theta + sign * alpha};
    const sim::RollingRates r = sim::rolling_rates(finger, {y[0], y[1], y[2]}, *model.curve, y[3],
                                                   X, V, how.rolling_weight);
    dy = {r.qdot[0], r.qdot[1], r.qdot[2], r.udot};
  };
  Y y{q0[0], q0[1], q0[2], u0};
  try {
    for (int k = 1; k <= steps; ++k) {
      // One RK4 step in α, the last one to `total` exactly.
      const double a = (k - 1) * step;
      const double h = k == steps ? total - a : step;
      Y k1, k2, k3, k4, t;
      rate(a, y, k1);
      for (int j = 0; j < 4; ++j) t[j] = y[j] + 0.5 * h * k1[j];
      rate(a + 0.5 * h, t, k2);
      for (int j = 0; j < 4; ++j) t[j] = y[j] + 0.5 * h * k2[j];
      rate(a + 0.5 * h, t, k3);
      for (int j = 0; j < 4; ++j) t[j] = y[j] + h * k3[j];
      rate(a + h, t, k4);
      for (int j = 0; j < 4; ++j) y[j] += h / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
      // Joint limits, then clearance.
      for (std::size_t j = 0; j < 3; ++j)
        if (const auto& l = finger.limits[j]; l && (y[j] < l->lower || y[j] > l->upper)) return out;
      q[fi] = {y[0], y[1], y[2]};
      const Pose2 X{s.X_WO.p, s.X_WO.theta + sign * (a + h)};
      if (!(checker.check_finger(f, X, q, touching).clearance > how.threshold)) return out;
      out.reach = a + h;
      out.alpha.push_back(a + h);
      out.u.push_back(y[3]);
    }
  } catch (const sim::RollingSingularity&) {
  }
  return out;
}

}  // namespace fingergait::plan
