#include "fingergait/sim/load.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fingergait/core/error.h"
#include "fingergait/core/grip_force.h"
#include "fingergait/core/io.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/hand.h"

namespace fingergait::sim {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

Vec2 load_force_W(const Load& load) {
  return load.gravity ? Vec2(load.mass * *load.gravity) : load.force;
}

LoadReport load_report(const Model& model, const State& s, const std::vector<int>& holders) {
  FINGERGAIT_DEMAND(!model.loads.empty());
  const double inf = std::numeric_limits<double>::infinity();
  LoadReport out;
  out.torque.assign(model.fingers.size(), 0.0);
  std::vector<double> u;
  for (const int f : holders) u.push_back(s.contacts[static_cast<std::size_t>(f)].u);
  for (std::size_t e = 0; e < model.loads.size(); ++e) {
    const Load& load = model.loads[e];
    const Vec2 f_O = rotate(-s.X_WO.theta, load_force_W(load));
    const GripForce g = grip_force(*model.curve, u, model.load_mu.value_or(model.mu),
                                   Wrench(f_O.x(), f_O.y(), load.torque));
    if (!g.feasible()) {
      out.grip_force = inf;
      std::fill(out.torque.begin(), out.torque.end(), inf);
      if (!out.past_limit)
        out.past_limit =
            "load " + std::to_string(e + 1) + " cannot be held by fingers " + finger_list(holders);
      continue;
    }
    if (out.worst_forces_W.empty() || g.grip > out.grip_force) {
      out.worst = e;
      out.worst_forces_W.clear();
      for (const Vec2& f : g.f_O) out.worst_forces_W.push_back(rotate(s.X_WO.theta, f));
    }
    out.grip_force = std::max(out.grip_force, g.grip);
    for (std::size_t k = 0; k < holders.size(); ++k) {
      const auto i = static_cast<std::size_t>(holders[k]);
      const FingerModel& fm = model.fingers[i];
      const double normal = g.x[2 * k] + g.x[2 * k + 1];
      if (fm.max_normal_force && normal > *fm.max_normal_force && !out.past_limit)
        out.past_limit = "finger " + std::to_string(i + 1) + " normal force " +
                         format_significant(normal, 4) + " above its max_normal_force " +
                         format_double(*fm.max_normal_force) + " (load " + std::to_string(e + 1) +
                         ")";
      // τ_ij = (p − o_ij) × f: the force at the contact point about each joint.
      const Vec2 fi_W = rotate(s.X_WO.theta, g.f_O[k]);
      const Vec2 p_W = transform(s.X_WO, model.curve->point(u[k]));
      const FingerKinematics kin = forward_kinematics(fm, s.q[i]);
      double largest = 0.0;
      for (std::size_t j = 0; j < 3; ++j)
        largest = std::max(largest, std::abs(cross(p_W - kin.joints[j], fi_W)));
      out.torque[i] = std::max(out.torque[i], largest);
      if (fm.max_joint_torque && largest > *fm.max_joint_torque && !out.past_limit)
        out.past_limit = "finger " + std::to_string(i + 1) + " joint torque " +
                         format_significant(largest, 4) + " above its max_joint_torque " +
                         format_double(*fm.max_joint_torque) + " (load " + std::to_string(e + 1) +
                         ")";
    }
  }
  return out;
}

}  // namespace fingergait::sim
