#include "fingergait/sim/load.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fingergait/core/error.h"
#include "fingergait/core/grip_force.h"
#include "fingergait/core/io.h"
#include "fingergait/core/limit_scale.h"
#include "fingergait/core/wrench.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/hand.h"

namespace fingergait::sim {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// One limited quantity of the holders' forces, for the message that names it.
struct Limit {
  enum class What : std::uint8_t { normal_force, joint_torque, total_normal_force };
  What what = What::normal_force;
  std::size_t finger = 0;  // of the model (normal force, joint torque)
  int joint = 0;           // 0-based (joint torque)
  double limit = 0.0;      // N_i, T_i or H
};

// The limit rows of past_limit's LP (load.h) for holders with edge wrenches w (in O): finger
// i's normal force over N_i, ± each joint torque over T_i, the total over H; G's row k the
// coefficients in x of quantity k over its limit.
struct LimitRows {
  Eigen::MatrixXd G;
  std::vector<Limit> limits;
};

LimitRows limit_rows(const Model& model, const State& s, const std::vector<int>& holders,
                     std::span<const Wrench> w, std::optional<double> max_total) {
  const auto n = static_cast<Eigen::Index>(w.size());
  std::vector<Eigen::RowVectorXd> rows;
  LimitRows out;
  const auto add = [&](Eigen::RowVectorXd row, const Limit& limit) {
    rows.push_back(row / limit.limit);
    out.limits.push_back(limit);
  };
  for (std::size_t k = 0; k < holders.size(); ++k) {
    const auto i = static_cast<std::size_t>(holders[k]);
    const FingerModel& fm = model.fingers[i];
    const auto a = static_cast<Eigen::Index>(2 * k), b = a + 1;
    if (fm.max_normal_force) {
      Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(n);
      row(a) = row(b) = 1.0;
      add(row, {Limit::What::normal_force, i, 0, *fm.max_normal_force});
    }
    if (fm.max_joint_torque) {
      // τ_ij = (p − o_ij) × R(θ) f, f = a f^+ + b f^-: the coefficients of a and b.
      const Vec2 p_W = transform(s.X_WO, model.curve->point(s.contacts[i].u));
      const Vec2 f_plus = rotate(s.X_WO.theta, w[2 * k].head<2>());
      const Vec2 f_minus = rotate(s.X_WO.theta, w[2 * k + 1].head<2>());
      const FingerKinematics kin = forward_kinematics(fm, s.q[i]);
      for (int j = 0; j < 3; ++j) {
        const Vec2 r = p_W - kin.joints[static_cast<std::size_t>(j)];
        Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(n);
        row(a) = cross(r, f_plus);
        row(b) = cross(r, f_minus);
        const Limit limit{Limit::What::joint_torque, i, j, *fm.max_joint_torque};
        add(row, limit);
        add(-row, limit);
      }
    }
  }
  if (max_total)
    add(Eigen::RowVectorXd::Ones(n), {Limit::What::total_normal_force, 0, 0, *max_total});
  out.G = Eigen::MatrixXd(static_cast<Eigen::Index>(rows.size()), n);
  for (std::size_t k = 0; k < rows.size(); ++k) out.G.row(static_cast<Eigen::Index>(k)) = rows[k];
  return out;
}

// Whether x balances the load within every row of G (x from another LP, in the same W).
bool within(const Eigen::MatrixXd& G, std::span<const double> x) {
  if (G.rows() == 0) return true;
  const Eigen::Map<const Eigen::VectorXd> v(x.data(), static_cast<Eigen::Index>(x.size()));
  return (G * v).maxCoeff() <= 1.0;
}

// The message of a binding limit at the optimum, and whose limit it is: its quantity is s*
// times its limit.
PastLimit binding(const Limit& l, double scale, const CarriedLoad& load) {
  const std::string value = format_significant(scale * l.limit, 4);
  const std::string finger = "finger " + std::to_string(l.finger + 1);
  std::string quantity;
  switch (l.what) {
    case Limit::What::normal_force:
      quantity = finger + " normal force " + value + " above its max_normal_force ";
      break;
    case Limit::What::joint_torque:
      quantity = finger + " joint " + std::to_string(l.joint + 1) + " torque " + value +
                 " above its max_joint_torque ";
      break;
    case Limit::What::total_normal_force:
      quantity = "the holders' total normal force " + value + " above max_holding_force ";
      break;
  }
  const PastLimit::Limit whose = l.what == Limit::What::total_normal_force
                                     ? PastLimit::Limit::holding
                                     : PastLimit::Limit::finger;
  return {whose, quantity + format_double(l.limit) + " (" + load.name +
                     "): no forces within the friction cones hold it within every limit; at "
                     "best every limit × " +
                     format_significant(scale, 4)};
}

// Whether some holder has a limit of its own (max_normal_force or max_joint_torque).
bool has_finger_limits(const Model& model, const std::vector<int>& holders) {
  return std::any_of(holders.begin(), holders.end(), [&](int f) {
    const FingerModel& fm = model.fingers[static_cast<std::size_t>(f)];
    return fm.max_normal_force || fm.max_joint_torque;
  });
}

// The holders in s: their contact parameters, their edge wrenches at mu (grasp-map order) and
// the limit rows of their limits and the bound on their total (past_limit's LP), made once
// for every wrench they carry at that friction.
struct Holders {
  std::vector<double> u;
  std::vector<Wrench> w;
  LimitRows rows;
};

Holders holders_at(const Model& model, const State& s, const std::vector<int>& holders, double mu,
                   std::optional<double> max_total) {
  Holders h;
  for (const int f : holders) h.u.push_back(s.contacts[static_cast<std::size_t>(f)].u);
  h.w = grasp_map(*model.curve, h.u, mu);
  h.rows = limit_rows(model, s, holders, h.w, max_total);
  return h;
}

// past_limit (load.h) on holders made by holders_at at load.mu and its bound.
std::optional<PastLimit> decide(const Holders& h, const std::vector<int>& holders,
                                const CarriedLoad& load, std::span<const double> tried) {
  // Forces already known to balance the load settle it when they are within every limit.
  if (tried.size() == h.w.size() && within(h.rows.G, tried)) return std::nullopt;
  const LimitScale best = limit_scale(h.w, load.w_O, h.rows.G);
  if (best.within()) return std::nullopt;
  if (!std::isfinite(best.scale))
    return PastLimit{PastLimit::Limit::finger,
                     load.name + " cannot be held by fingers " + finger_list(holders)};
  // A limit that binds at the optimum: the first whose row reaches s* (to rounding).
  const Eigen::Map<const Eigen::VectorXd> x(best.x.data(),
                                            static_cast<Eigen::Index>(best.x.size()));
  const Eigen::VectorXd fraction = h.rows.G * x;
  std::size_t k = 0;
  while (k + 1 < h.rows.limits.size() &&
         fraction(static_cast<Eigen::Index>(k)) < best.scale * (1.0 - 1e-9))
    ++k;
  return binding(h.rows.limits[k], best.scale, load);
}

}  // namespace

Vec2 load_force_W(const Load& load) {
  return load.gravity ? Vec2(load.mass * *load.gravity) : load.force;
}

std::optional<PastLimit> past_limit(const Model& model, const State& s,
                                    const std::vector<int>& holders, const CarriedLoad& load,
                                    std::span<const double> tried) {
  return decide(holders_at(model, s, holders, load.mu, load.max_total_normal_force), holders, load,
                tried);
}

std::optional<PastLimit> push_past_limit(const Model& model, const State& s,
                                         const std::vector<int>& holders, const Wrench& w_O,
                                         std::optional<double> max_holding_force) {
  // Nothing to be within: a push the holders cannot balance is a loss of force closure,
  // which the row records (fc) and which ends the motion first.
  if (!has_finger_limits(model, holders) && !max_holding_force) return std::nullopt;
  const CarriedLoad push{"the slider's push", w_O, model.mu, max_holding_force};
  const Holders h = holders_at(model, s, holders, model.mu, max_holding_force);
  return decide(h, holders, push, grip_force(h.w, w_O).x);
}

LoadReport load_report(const Model& model, const State& s, const std::vector<int>& holders) {
  FINGERGAIT_DEMAND(!model.loads.empty());
  const double inf = std::numeric_limits<double>::infinity();
  const double mu = model.load_mu.value_or(model.mu);
  const bool limited = has_finger_limits(model, holders);
  const Holders h = holders_at(model, s, holders, mu, std::nullopt);
  const std::vector<double>& u = h.u;
  LoadReport out;
  out.torque.assign(model.fingers.size(), 0.0);
  for (std::size_t e = 0; e < model.loads.size(); ++e) {
    const Load& load = model.loads[e];
    const std::string name = "load " + std::to_string(e + 1);
    const Vec2 f_O = rotate(-s.X_WO.theta, load_force_W(load));
    const Wrench w_ext(f_O.x(), f_O.y(), load.torque);
    const GripForce g = grip_force(h.w, w_ext);
    if (!g.feasible()) {
      out.grip_force = inf;
      std::fill(out.torque.begin(), out.torque.end(), inf);
      if (!out.past_limit)
        out.past_limit = name + " cannot be held by fingers " + finger_list(holders);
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
      // τ_ij = (p − o_ij) × f: the force at the contact point about each joint.
      const Vec2 fi_W = rotate(s.X_WO.theta, g.f_O[k]);
      const Vec2 p_W = transform(s.X_WO, model.curve->point(u[k]));
      const FingerKinematics kin = forward_kinematics(model.fingers[i], s.q[i]);
      double largest = 0.0;
      for (std::size_t j = 0; j < 3; ++j)
        largest = std::max(largest, std::abs(cross(p_W - kin.joints[j], fi_W)));
      out.torque[i] = std::max(out.torque[i], largest);
    }
    // Within the limits: by any forces, these of least largest normal force tried first.
    if (limited && !out.past_limit)
      if (std::optional<PastLimit> past =
              decide(h, holders, CarriedLoad{name, w_ext, mu, std::nullopt}, g.x))
        out.past_limit = std::move(past->why);
  }
  return out;
}

}  // namespace fingergait::sim
