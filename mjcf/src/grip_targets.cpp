#include "grip_targets.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <variant>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/core/pose.h"
#include "fingergait/sim/hand.h"

namespace fingergait::mjcf::internal {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
Vec2 perp(const Vec2& v) { return Vec2(-v.y(), v.x()); }

// The first and second time derivatives of a sampled signal at sample k, from the quadratic
// through three samples of distinct times: k and its neighbours, or the three at the end
// where k has only one. idx: the samples of one phase in time order, times strictly
// increasing.
struct Derivatives {
  double d1 = 0.0;
  double d2 = 0.0;
};
template <typename Value>
Derivatives differentiate(const std::vector<double>& t, const std::vector<std::size_t>& idx,
                          std::size_t k, const Value& value) {
  if (idx.size() < 3) {
    if (idx.size() < 2) return {};
    const double h = t[idx[1]] - t[idx[0]];
    return {(value(idx[1]) - value(idx[0])) / h, 0.0};
  }
  const std::size_t mid = std::clamp<std::size_t>(k, 1, idx.size() - 2);
  const double t0 = t[idx[mid - 1]], t1 = t[idx[mid]], t2 = t[idx[mid + 1]];
  const double y0 = value(idx[mid - 1]), y1 = value(idx[mid]), y2 = value(idx[mid + 1]);
  // Lagrange basis derivatives at τ = t[idx[k]].
  const double tk = t[idx[k]];
  const double d01 = t0 - t1, d02 = t0 - t2, d12 = t1 - t2;
  const double l0 = ((tk - t1) + (tk - t2)) / (d01 * d02);
  const double l1 = ((tk - t0) + (tk - t2)) / (-d01 * d12);
  const double l2 = ((tk - t0) + (tk - t1)) / (d02 * d12);
  const double s2 = 2.0 * (y0 / (d01 * d02) - y1 / (d01 * d12) + y2 / (d02 * d12));
  return {l0 * y0 + l1 * y1 + l2 * y2, s2};
}

// The rows of each phase (consecutive rows of one phase index), times strictly increasing: a
// row at the time of the one before it is left out and takes that row's derivatives.
std::vector<std::vector<std::size_t>> phase_samples(const std::vector<sim::TrajectoryRow>& rows,
                                                    std::vector<std::size_t>& sample_of) {
  std::vector<std::vector<std::size_t>> groups;
  sample_of.assign(rows.size(), 0);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (r == 0 || rows[r].phase != rows[r - 1].phase) groups.emplace_back();
    auto& g = groups.back();
    if (g.empty() || rows[r].t > rows[g.back()].t) g.push_back(r);
    sample_of[r] = g.size() - 1;
  }
  return groups;
}

// The slider's push in a slide row, f_n (n − sign(v_t) μ_k t) in W, its sign the phase's.
struct Slider {
  int finger = -1;
  double normal_force = 0.0;
  double mu_kinetic = 0.0;
  double sign = 0.0;
};

}  // namespace

namespace {

// argmin |x − c|² subject to W x = w and x ≥ l, by its active set: for every set S of
// coefficients held at their bounds, the least-squares point with x_S = l_S on W x = w;
// the optimum is the feasible one of least |x − c| (it is that of its own active set, and
// every feasible point lies above it). Empty when no set gives a feasible point.
std::optional<Eigen::VectorXd> nearest_balanced(const Eigen::MatrixXd& W, const Eigen::Vector3d& w,
                                                const Eigen::VectorXd& c,
                                                const Eigen::VectorXd& l) {
  const auto k = static_cast<int>(c.size());
  std::optional<Eigen::VectorXd> best;
  double best_cost = 0.0;
  for (unsigned set = 0; set < (1u << k); ++set) {
    Eigen::VectorXd x = c;
    std::vector<int> free;
    for (int j = 0; j < k; ++j) {
      if (set & (1u << j))
        x(j) = l(j);
      else
        free.push_back(j);
    }
    if (free.size() < 3) continue;  // W has rank 3 for every grasp that can squeeze
    Eigen::MatrixXd A(3, static_cast<Eigen::Index>(free.size()));
    for (std::size_t f = 0; f < free.size(); ++f)
      A.col(static_cast<Eigen::Index>(f)) = W.col(free[f]);
    const Eigen::Vector3d r = w - W * x;  // what the free coefficients must add
    const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(A);
    const Eigen::VectorXd dx = cod.solve(r);  // the least-norm correction
    if ((A * dx - r).norm() > 1e-9 * (1.0 + w.norm() + c.norm())) continue;
    for (std::size_t f = 0; f < free.size(); ++f) x(free[f]) += dx(static_cast<Eigen::Index>(f));
    if (((x - l).array() < -1e-12 * (1.0 + c.norm())).any()) continue;
    const double cost = (x - c).squaredNorm();
    if (!best || cost < best_cost) {
      best = x;
      best_cost = cost;
    }
  }
  return best;
}

}  // namespace

ContactForces squeeze_forces(const std::vector<Vec2>& p_W, const std::vector<Vec2>& n_W, double mu,
                             const Vec2& p_WO, const Vec3& w_W, const std::vector<double>& aim) {
  const auto m = static_cast<Eigen::Index>(p_W.size());
  FINGERGAIT_DEMAND(m >= 2 && m <= kMaxHolders && aim.size() == p_W.size() &&
                    n_W.size() == p_W.size());
  Eigen::MatrixXd W(3, 2 * m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const Vec2& n = n_W[static_cast<std::size_t>(i)];
    const Vec2 t = -perp(n);  // the curve's tangent, n = R(+90°) t
    const Vec2 r = p_W[static_cast<std::size_t>(i)] - p_WO;
    for (int e = 0; e < 2; ++e) {
      const Vec2 f = n + (e == 0 ? mu : -mu) * t;
      W.col(2 * i + e) << f.x(), f.y(), cross(r, f);
    }
  }
  // Every contact pushing along its normal with its aim (a = b = aim / 2); its coefficients
  // kept at least a margin δ of that, the largest δ of the list the grasp allows, and where
  // none does the aim doubled (up to 64 times) so that it dilutes w.
  ContactForces out;
  std::optional<Eigen::VectorXd> x;
  Eigen::VectorXd c(2 * m);
  for (Eigen::Index i = 0; i < m; ++i)
    c(2 * i) = c(2 * i + 1) = 0.5 * std::max(aim[static_cast<std::size_t>(i)], 1e-3);
  for (int doubling = 0; !x && doubling <= 6; ++doubling, c *= 2.0)
    for (const double margin : {0.5, 0.25, 0.1, 0.02}) {
      x = nearest_balanced(W, w_W, c, margin * c);
      if (x) break;
    }
  if (!x) return out;
  out.least_margin = 0.5;
  for (Eigen::Index i = 0; i < m; ++i) {
    const double a = (*x)(2 * i), b = (*x)(2 * i + 1);
    const Vec2& n = n_W[static_cast<std::size_t>(i)];
    const Vec2 t = -perp(n);
    out.f_W.push_back((a + b) * n + (a - b) * mu * t);
    out.largest_normal = std::max(out.largest_normal, a + b);
    out.least_margin = std::min(out.least_margin, std::min(a, b) / (a + b));
  }
  return out;
}

std::vector<sim::TrajectoryRow> unwrapped_joints(std::vector<sim::TrajectoryRow> rows) {
  for (std::size_t r = 1; r < rows.size(); ++r)
    for (std::size_t i = 0; i < rows[r].q.size(); ++i)
      for (std::size_t j = 0; j < 3; ++j) {
        double& q = rows[r].q[i][j];
        q += kTwoPi * std::round((rows[r - 1].q[i][j] - q) / kTwoPi);
      }
  return rows;
}

namespace {

// The slide phases' sliders (by phase index), their friction's sign from the slip of their
// rows.
std::vector<Slider> phase_sliders(const sim::Scenario& scenario,
                                  const std::vector<sim::TrajectoryRow>& rows) {
  std::vector<Slider> sliders(scenario.phases.size());
  for (std::size_t p = 0; p < scenario.phases.size(); ++p)
    if (const auto* slide = std::get_if<sim::SlidePhase>(&scenario.phases[p]))
      sliders[p] = Slider{slide->finger, slide->normal_force, slide->mu_kinetic, 0.0};
  for (const sim::TrajectoryRow& row : rows) {
    const auto p = static_cast<std::size_t>(row.phase);
    if (p < sliders.size() && sliders[p].finger >= 0 && sliders[p].sign == 0.0) {
      const double v = row.slip[static_cast<std::size_t>(sliders[p].finger)];
      if (v != 0.0) sliders[p].sign = v > 0.0 ? 1.0 : -1.0;
    }
  }
  return sliders;
}

// A row's sample among those of its phase (phase_samples), for time derivatives there.
struct PhaseSample {
  const std::vector<double>& t;
  const std::vector<std::size_t>& idx;
  std::size_t k;
  template <typename Value>
  Derivatives of(const Value& value) const {
    return differentiate(t, idx, k, value);
  }
};

// What the contacts must give the object: m a − m g and I α (moments about O's origin).
Vec3 object_wrench(const std::vector<sim::TrajectoryRow>& rows, const PhaseSample& at,
                   const ObjectInertia& object, const Vec2& gravity) {
  return Vec3(object.mass * at.of([&](std::size_t i) { return rows[i].X_WO.p.x(); }).d2 -
                  object.mass * gravity.x(),
              object.mass * at.of([&](std::size_t i) { return rows[i].X_WO.p.y(); }).d2 -
                  object.mass * gravity.y(),
              object.izz * at.of([&](std::size_t i) { return rows[i].X_WO.theta; }).d2);
}

// A row's holders, its touching fingers but a slide row's slider: their contact points and
// inward normals in W, and the wrench they must give the object, w less the slider's push.
struct Holders {
  std::vector<int> fingers;
  std::vector<Vec2> p_W, n_W;
  Vec3 w;
};

// The row's holders; the slider's push goes into force.
Holders row_holders(const sim::Model& model, const sim::TrajectoryRow& row, const Slider& slider,
                    const Vec3& w, std::vector<Vec2>& force) {
  Holders out;
  out.w = w;
  for (std::size_t i = 0; i < model.fingers.size(); ++i) {
    if (!row.contacts[i].touching) continue;
    const double u = row.contacts[i].u;
    const Vec2 pi = transform(row.X_WO, model.curve->point(u));
    const Vec2 ni = rotate(row.X_WO.theta, model.curve->inward_normal(u));
    if (row.kind == sim::PhaseKind::slide && static_cast<int>(i) == slider.finger) {
      const Vec2 ti = -perp(ni);
      force[i] = slider.normal_force * (ni - slider.sign * slider.mu_kinetic * ti);
      out.w -= Vec3(force[i].x(), force[i].y(), cross(pi - row.X_WO.p, force[i]));
      continue;
    }
    out.fingers.push_back(static_cast<int>(i));
    out.p_W.push_back(pi);
    out.n_W.push_back(ni);
  }
  return out;
}

// The holders' squeeze (squeeze_forces) of a row: whether they hold the object, whether a
// holder's force passes its max_normal_force, the squeeze's largest normal force and least
// cone margin.
struct Squeeze {
  bool held = false, over_limit = false;
  double largest_normal = 0.0, least_margin = 0.5;
};

// The squeeze of two or more holders, their forces into force.
Squeeze squeeze_holders(const sim::Model& model, const MujocoSettings& settings,
                        const sim::TrajectoryRow& row, const Holders& holders,
                        std::vector<Vec2>& force) {
  Squeeze out;
  if (holders.fingers.size() < 2) return out;
  // Each holder's aim: the grip, or half its max_normal_force where that is less.
  std::vector<double> aim;
  for (const int h : holders.fingers) {
    const auto& limit = model.fingers[static_cast<std::size_t>(h)].max_normal_force;
    aim.push_back(limit ? std::min(settings.grip, 0.5 * *limit) : settings.grip);
  }
  const ContactForces cf =
      squeeze_forces(holders.p_W, holders.n_W, model.mu, row.X_WO.p, holders.w, aim);
  out.held = !cf.f_W.empty();
  if (!out.held) return out;
  for (std::size_t h = 0; h < holders.fingers.size(); ++h) {
    const auto i = static_cast<std::size_t>(holders.fingers[h]);
    force[i] = cf.f_W[h];
    const auto& limit = model.fingers[i].max_normal_force;
    if (limit && force[i].dot(holders.n_W[h]) > *limit) out.over_limit = true;
  }
  out.largest_normal = cf.largest_normal;
  out.least_margin = cf.least_margin;
  return out;
}

// Row r's servo targets, 3 per finger: q + τ / kp, τ the joint's torque that presses force[i]
// on the object at the contact (the tip's centre out of contact), less the links' weight,
// plus the armature's q̈ and the damping's q̇.
std::vector<double> joint_targets(const sim::Model& model, const MujocoSettings& settings,
                                  const std::vector<sim::TrajectoryRow>& rows, std::size_t r,
                                  const PhaseSample& at, const std::vector<Vec2>& force,
                                  const Vec2& gravity) {
  const std::size_t n = model.fingers.size();
  const sim::TrajectoryRow& row = rows[r];
  std::vector<double> c(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const sim::FingerModel& fm = model.fingers[i];
    const sim::FingerKinematics kin = sim::forward_kinematics(fm, row.q[i]);
    const Vec2 contact = row.contacts[i].touching
                             ? transform(row.X_WO, model.curve->point(row.contacts[i].u))
                             : kin.tip_centre();
    for (std::size_t j = 0; j < 3; ++j) {
      const Derivatives dq = at.of([&](std::size_t s) { return rows[s].q[i][j]; });
      // The links' weight about joint j: their centres, the midpoints of links j … 3.
      double weight = 0.0;
      for (std::size_t l = j; l < 3; ++l)
        weight += cross(0.5 * (kin.joints[l] + kin.joints[l + 1]) - kin.joints[j],
                        settings.link_mass * gravity);
      const double tau = cross(contact - kin.joints[j], force[i]) - weight +
                         settings.armature * dq.d2 + settings.damping * dq.d1;
      c[3 * i + j] = row.q[i][j] + tau / settings.kp;
      // Finite from a run's own rows; an edited trajectory may put a body beyond any scale.
      if (!std::isfinite(c[3 * i + j]))
        throw InputError("the row at t = " + format_double(row.t) + " gives finger " +
                         std::to_string(i + 1) + " joint " + std::to_string(j + 1) +
                         " a servo target that is not finite (its trajectory and scenario "
                         "disagree)");
    }
  }
  return c;
}

}  // namespace

CtrlTable grip_targets(const sim::Scenario& scenario,
                       const std::vector<sim::TrajectoryRow>& rows_as_run,
                       const MujocoSettings& settings, const ObjectInertia& object,
                       const Vec2& gravity) {
  const sim::Model& model = scenario.model;
  const std::vector<sim::TrajectoryRow> rows = unwrapped_joints(rows_as_run);
  std::vector<double> t(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) t[r] = rows[r].t;
  std::vector<std::size_t> sample_of;
  const auto groups = phase_samples(rows, sample_of);
  const std::vector<Slider> sliders = phase_sliders(scenario, rows);

  CtrlTable out;
  out.t = t;
  out.ctrl.resize(rows.size());
  std::size_t group = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (r > 0 && rows[r].phase != rows[r - 1].phase) ++group;
    const PhaseSample at{t, groups[group], sample_of[r]};
    const sim::TrajectoryRow& row = rows[r];
    const auto p = static_cast<std::size_t>(row.phase);
    const Slider slider = p < sliders.size() ? sliders[p] : Slider{};
    std::vector<Vec2> force(model.fingers.size(), Vec2::Zero());
    const Holders holders =
        row_holders(model, row, slider, object_wrench(rows, at, object, gravity), force);
    if (holders.fingers.size() > static_cast<std::size_t>(kMaxHolders))
      throw InputError(scenario.source + ": the MuJoCo export squeezes with at most " +
                       std::to_string(kMaxHolders) + " touching fingers, the row at t " +
                       format_double(row.t) + " has " + std::to_string(holders.fingers.size()));
    const Squeeze squeeze = squeeze_holders(model, settings, row, holders, force);
    if (squeeze.held) {
      out.largest_normal_force = std::max(out.largest_normal_force, squeeze.largest_normal);
      out.least_cone_margin = std::min(out.least_cone_margin, squeeze.least_margin);
    }
    if (!squeeze.held && !holders.fingers.empty()) ++out.unheld_rows;
    if (squeeze.over_limit) ++out.over_limit_rows;
    out.ctrl[r] = joint_targets(model, settings, rows, r, at, force, gravity);
  }
  return out;
}

}  // namespace fingergait::mjcf::internal
