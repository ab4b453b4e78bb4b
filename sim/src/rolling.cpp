#include "fingergait/sim/rolling.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fingergait/core/io.h"
#include "fingergait/sim/hand.h"

namespace fingergait::sim {
namespace {

// s(τ) and ds/dτ of the quintic profile.
void profile(double tau, double& s, double& ds) {
  tau = std::clamp(tau, 0.0, 1.0);
  s = tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
  ds = 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau);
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

RollingRates rolling_rates(const FingerModel& finger, const std::array<double, 3>& q,
                           const Curve& curve, double u, const Pose2& X_WO, const Twist2& V_WO,
                           double rolling_weight) {
  const double r = finger.tip_radius;
  // The object's geometry at the contact, in W.
  const Vec2 d1 = curve.d1(u);
  const double sigma = d1.norm();
  const Vec2 t_W = rotate(X_WO.theta, d1 / sigma);
  const Vec2 n_W = perp(t_W);
  const double kappa = curve.curvature(u);
  const Vec2 c_W = transform(X_WO, curve.point(u)) - r * n_W;

  // [ċ; φ̇_3] = a + b u̇.
  const Vec2 v_c = point_velocity(X_WO, V_WO, c_W);
  const Eigen::Vector3d a(v_c.x(), v_c.y(), V_WO.omega);
  const Vec2 b_c = sigma * (1.0 + r * kappa) * t_W;
  const Eigen::Vector3d b(b_c.x(), b_c.y(), (1.0 / r + kappa) * sigma);

  const double kappa_sum = 1.0 / r + kappa;  // κ_f + κ_o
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
  const Eigen::PartialPivLU<Eigen::Matrix3d> lu(k.J);
  const Eigen::Vector3d g = lu.solve(a);
  const Eigen::Vector3d h = lu.solve(b);

  RollingRates rates;
  rates.udot = -g.dot(h) / (h.dot(h) + rolling_weight * sigma * sigma);
  const Eigen::Vector3d qdot = g + h * rates.udot;
  rates.qdot = {qdot.x(), qdot.y(), qdot.z()};
  rates.psidot = -sigma * rates.udot / r;
  return rates;
}

double contact_residual(const FingerModel& finger, const std::array<double, 3>& q,
                        const Curve& curve, const Pose2& X_WO, const Contact& contact,
                        const Contact& at_phase_start) {
  const double r = finger.tip_radius;
  const FingerKinematics k = forward_kinematics(finger, q);
  const Vec2 e = unit(k.phi[2] + contact.psi);
  const Vec2 p_finger = k.tip_centre() + r * e;
  const Vec2 p_object = transform(X_WO, curve.point(contact.u));
  const Vec2 n_W = rotate(X_WO.theta, curve.inward_normal(contact.u));
  const double distance = (p_finger - p_object).norm();
  const double misalignment = r * std::fabs(std::atan2(cross2(e, n_W), e.dot(n_W)));
  const double balance = std::fabs(curve.arc_length(at_phase_start.u, contact.u) +
                                   r * (contact.psi - at_phase_start.psi));
  return std::max({distance, misalignment, balance});
}

}  // namespace fingergait::sim
