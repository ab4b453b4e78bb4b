#include "fingergait/sim/rolling.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fingergait/contact/contact_equations.h"
#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/sim/hand.h"

namespace fingergait::sim {
double quintic_profile(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
}

double quintic_profile_rate(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau);
}

double quintic_profile_inverse(double s) {
  FINGERGAIT_DEMAND(s >= 0.0 && s <= 1.0);
  double lo = 0.0, hi = 1.0;
  while (true) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (quintic_profile(mid) < s ? lo : hi) = mid;
  }
  return quintic_profile(lo) == s ? lo : hi;
}

namespace {

// s(τ) and ds/dτ of the quintic profile.
void profile(double tau, double& s, double& ds) {
  s = quintic_profile(tau);
  ds = quintic_profile_rate(tau);
}

Vec2 unit(double angle) { return Vec2(std::cos(angle), std::sin(angle)); }

}  // namespace

Pose2 ObjectMotion::pose(double t) const {
  double s = 0.0, ds = 0.0;
  profile((t - t0) / duration, s, ds);
  return Pose2{center + rotate(rotation * s, X_WO0.p - center) + translation * s,
               X_WO0.theta + rotation * s};
}

Twist2 ObjectMotion::twist(double t) const {
  double s = 0.0, ds = 0.0;
  profile((t - t0) / duration, s, ds);
  const double sdot = ds / duration;
  const double omega = rotation * sdot;
  return Twist2{omega, omega * perp(rotate(rotation * s, X_WO0.p - center)) + translation * sdot};
}

Twist2 ObjectMotion::twist_per_rate(double t) const {
  double s = 0.0, ds = 0.0;
  profile((t - t0) / duration, s, ds);
  return Twist2{rotation, rotation * perp(rotate(rotation * s, X_WO0.p - center)) + translation};
}

double ContactPath::u(double t) const {
  double s = 0.0, ds = 0.0;
  profile((t - t0) / duration, s, ds);
  return u0 + (u1 - u0) * s;
}

double ContactPath::udot(double t) const {
  double s = 0.0, ds = 0.0;
  profile((t - t0) / duration, s, ds);
  return (u1 - u0) * ds / duration;
}

double slide_end(double u0, double u) {
  const double d = u - u0;
  if (std::abs(d) <= kPi) return u;
  return u - kTwoPi * std::round(d / kTwoPi);
}

namespace {

// The contact's geometry in W and the finger's Jacobian, shared by rolls and slides:
// [ċ; φ̇_3] = a + b u̇ + e_3 ω_rel (rolling.h), with the singularity checks of both.
struct ContactFrame {
  double r = 0.0;
  double sigma = 0.0;  // |p_O'(u)|
  double kappa = 0.0;  // κ_o
  Vec2 t_W, n_W, c_W;
  Eigen::Vector3d a;  // the object's motion carried to the tip centre, and ω_O
  Vec2 b_c;           // ∂ċ/∂u̇ = σ (1 + r κ_o) t_W
  Eigen::PartialPivLU<Eigen::Matrix3d> lu;  // of J_q
};

ContactFrame contact_frame(const FingerModel& finger, const std::array<double, 3>& q,
                           const Curve& curve, double u, const Pose2& X_WO, const Twist2& V_WO) {
  ContactFrame f;
  f.r = finger.tip_radius;
  // The object's geometry at the contact, in W.
  const CurveJet j = curve.jet(u);
  f.sigma = j.d1.norm();
  f.t_W = rotate(X_WO.theta, j.d1 / f.sigma);
  f.n_W = perp(f.t_W);
  f.kappa = cross2(j.d1, j.d2) / (f.sigma * f.sigma * f.sigma);  // curve.curvature(u)
  f.c_W = transform(X_WO, j.p) - f.r * f.n_W;
  const Vec2 v_c = point_velocity(X_WO, V_WO, f.c_W);
  f.a = Eigen::Vector3d(v_c.x(), v_c.y(), V_WO.omega);
  f.b_c = f.sigma * (1.0 + f.r * f.kappa) * f.t_W;

  const double kappa_sum = 1.0 / f.r + f.kappa;  // κ_f + κ_o
  if (!(kappa_sum * curve.max_radius() >= kSingularKappa))
    throw RollingSingularity(RollingSingularity::Kind::contact,
                             "singular contact equation: kappa_f + kappa_o = " +
                                 format_double(kappa_sum) + " at u = " + format_double(u));
  const FingerKinematics k = forward_kinematics(finger, q);
  const double det = k.J.determinant();
  if (!(std::fabs(det) >= kSingularSin * finger.links[0] * finger.links[1]))
    throw RollingSingularity(RollingSingularity::Kind::kinematic,
                             "kinematic singularity: det J = " + format_double(det) +
                                 " (q2 = " + format_double(q[1]) + ")");
  f.lu.compute(k.J);
  return f;
}

}  // namespace

RollingRates rolling_rates(const FingerModel& finger, const std::array<double, 3>& q,
                           const Curve& curve, double u, const Pose2& X_WO, const Twist2& V_WO,
                           double rolling_weight) {
  const ContactFrame f = contact_frame(finger, q, curve, u, X_WO, V_WO);
  const double kappa_f = 1.0 / f.r;
  // [ċ; φ̇_3] = a + b u̇, φ̇_3's coefficient the relative rotation of (C.1) at v_t = 0 for
  // ds_o/dt = σ per unit u̇.
  const double b_phi =
      contact::contact_motion_from_object_rate(f.kappa, kappa_f, f.sigma, 0.0).omega_rel;
  const Eigen::Vector3d b(f.b_c.x(), f.b_c.y(), b_phi);
  const Eigen::Vector3d g = f.lu.solve(f.a);
  const Eigen::Vector3d h = f.lu.solve(b);

  RollingRates rates;
  rates.udot = -g.dot(h) / (h.dot(h) + rolling_weight * f.sigma * f.sigma);
  const Eigen::Vector3d qdot = g + h * rates.udot;
  rates.qdot = {qdot.x(), qdot.y(), qdot.z()};
  // J_q and the contact equation were checked non-singular above.
  FINGERGAIT_DEMAND(std::isfinite(rates.udot) && qdot.allFinite());
  // (C.2): the contact on the tip, r ψ̇ = ds_f/dt.
  rates.psidot =
      contact::contact_motion_from_object_rate(f.kappa, kappa_f, f.sigma * rates.udot, 0.0).ds_f /
      f.r;
  return rates;
}

SlidingRates sliding_rates(const FingerModel& finger, const std::array<double, 3>& q,
                           const Curve& curve, double u, double udot, const Pose2& X_WO,
                           const Twist2& V_WO, double rolling_weight) {
  const ContactFrame f = contact_frame(finger, q, curve, u, X_WO, V_WO);
  // [ċ; φ̇_3] = (a + b_c u̇) + e_3 ω_rel, q̇ = g + h ω_rel.
  Eigen::Vector3d a = f.a;
  a.x() += f.b_c.x() * udot;
  a.y() += f.b_c.y() * udot;
  const Eigen::Vector3d g = f.lu.solve(a);
  const Eigen::Vector3d h = f.lu.solve(Eigen::Vector3d::UnitZ());

  SlidingRates rates;
  rates.udot = udot;
  rates.omega_rel = -g.dot(h) / (h.dot(h) + rolling_weight * f.r * f.r);
  const Eigen::Vector3d qdot = g + h * rates.omega_rel;
  rates.qdot = {qdot.x(), qdot.y(), qdot.z()};
  FINGERGAIT_DEMAND(std::isfinite(rates.omega_rel) && qdot.allFinite());
  // (C.1)-(C.2) for the slip and the contact's motion on the tip.
  const contact::ContactMotion m =
      contact::contact_motion_from_rotation(f.kappa, 1.0 / f.r, f.sigma * udot, rates.omega_rel);
  rates.v_t = m.v_t;
  rates.psidot = m.ds_f / f.r;
  return rates;
}

double contact_residual(const FingerModel& finger, const std::array<double, 3>& q,
                        const Curve& curve, const Pose2& X_WO, const Contact& contact,
                        const Contact& at_phase_start, double slip) {
  const double r = finger.tip_radius;
  const FingerKinematics k = forward_kinematics(finger, q);
  const Vec2 e = unit(k.phi[2] + contact.psi);
  const Vec2 p_finger = k.tip_centre() + r * e;
  const Vec2 p_object = transform(X_WO, curve.point(contact.u));
  const Vec2 n_W = rotate(X_WO.theta, curve.inward_normal(contact.u));
  const double distance = (p_finger - p_object).norm();
  const double misalignment = r * std::fabs(std::atan2(cross2(e, n_W), e.dot(n_W)));
  const double balance = std::fabs(curve.arc_length(at_phase_start.u, contact.u) +
                                   r * (contact.psi - at_phase_start.psi) + slip);
  return std::max({distance, misalignment, balance});
}

}  // namespace fingergait::sim
