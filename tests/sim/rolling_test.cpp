// Tests sim/src/rolling.cpp: the commanded motion and the rolling and sliding rates, checked
// against the contact kinematics of contact/ (no slip or the stated slip, no separation,
// equations C.1–C.2) and against closed forms of a tip sliding without turning.
#include "fingergait/sim/rolling.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "fingergait/contact/contact_equations.h"
#include "fingergait/sim/hand.h"

namespace fingergait::sim {
namespace {

TEST(ObjectMotion, TwistIsThePoseDerivativeAndEndsAtRest) {
  const ObjectMotion m{Pose2{Vec2(0.5, -0.2), 0.3}, 2.0, 1.5, 0.8, Vec2(0.1, 0.4), Vec2(0.3, -0.1)};
  for (double t = 2.05; t < 3.5; t += 0.1) {
    const double h = 1e-6;
    const Pose2 a = m.pose(t - h), b = m.pose(t + h);
    const Twist2 V = m.twist(t);
    EXPECT_NEAR((b.theta - a.theta) / (2 * h), V.omega, 1e-8);
    EXPECT_NEAR(((b.p - a.p) / (2 * h) - V.v).norm(), 0.0, 1e-8);
  }
  EXPECT_NEAR(m.pose(3.5).theta, 0.3 + 0.8, 1e-15);
  EXPECT_EQ(m.twist(2.0).omega, 0.0);
  EXPECT_EQ(m.twist(3.5).omega, 0.0);
  // The centre of rotation, translated, stays where the rigid motion takes it.
  const Pose2 end = m.pose(3.5);
  EXPECT_NEAR((end.p - (Vec2(0.1, 0.4) + rotate(0.8, Vec2(0.4, -0.6)) + Vec2(0.3, -0.1))).norm(), 0,
              1e-14);
}

TEST(RollingRates, NoSlipNoSeparation) {
  const auto curve = make_ellipse(4, 2.5);
  FingerModel f;
  f.X_WB = Pose2{Vec2(0.0, 9.0), -1.6};
  f.links = {3.0, 3.0, 2.0};
  f.tip_radius = 0.7;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(-1, 1);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Pose2 X_WO{Vec2(0.3 * uni(rng), 0.3 * uni(rng)), 0.5 * uni(rng)};
    const Twist2 V_WO{uni(rng), Vec2(uni(rng), uni(rng))};
    const double u = 1.5708 + 0.5 * uni(rng);
    const Vec2 n_W = rotate(X_WO.theta, curve->inward_normal(u));
    const Vec2 c = transform(X_WO, curve->point(u)) - f.tip_radius * n_W;
    const double phi3 = std::atan2(n_W.y(), n_W.x()) + 0.3 * uni(rng);
    const auto sols = inverse_kinematics(f, c, phi3);
    if (sols.empty()) continue;
    const std::array<double, 3> q = sols[0];
    const double w = trial % 2 ? 0.0 : 2.0;
    const RollingRates r = rolling_rates(f, q, *curve, u, X_WO, V_WO, w);

    // The tip body's pose and twist from the joint rates.
    const FingerKinematics k = forward_kinematics(f, q);
    const Eigen::Vector3d tw = k.J * Eigen::Vector3d(r.qdot[0], r.qdot[1], r.qdot[2]);
    const Pose2 X_WF{k.tip_centre(), k.phi[2]};
    const Twist2 V_WF{tw.z(), Vec2(tw.x(), tw.y())};
    const Vec2 p_WC = transform(X_WO, curve->point(u));
    const Vec2 t_WF = -rotate(X_WO.theta, curve->tangent(u));  // the tip's ccw tangent at C
    const contact::RelativeContactMotion rel =
        contact::relative_contact_motion(X_WO, V_WO, X_WF, V_WF, p_WC, t_WF);
    EXPECT_NEAR(rel.v_t, 0.0, 1e-9) << "rolling without slipping";
    EXPECT_NEAR(rel.v_n, 0.0, 1e-9) << "contact kept";
    // (C.1)-(C.2) with v_t = 0.
    const contact::ContactRates cr =
        contact::contact_rates(curve->curvature(u), 1.0 / f.tip_radius, rel.omega_rel, 0.0);
    EXPECT_NEAR(cr.ds_o, curve->speed(u) * r.udot, 1e-9);
    EXPECT_NEAR(cr.ds_f, f.tip_radius * r.psidot, 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(RollingRates, MinimisesJointSpeed) {
  // Any other rolling rate, with its joint rates from the same constraint, is slower.
  const auto curve = make_circle(2.0);
  FingerModel f;
  f.X_WB = Pose2{Vec2(0.0, 7.0), -1.5};
  f.links = {2.5, 2.5, 1.5};
  const Pose2 X_WO{Vec2::Zero(), 0.0};
  const Twist2 V_WO{0.7, Vec2(0.1, 0.0)};
  const double u = 1.4;
  const Vec2 n_W = curve->inward_normal(u);
  const auto sols =
      inverse_kinematics(f, curve->point(u) - 0.7 * n_W, std::atan2(n_W.y(), n_W.x()) + 0.2);
  ASSERT_FALSE(sols.empty());
  const RollingRates best = rolling_rates(f, sols[0], *curve, u, X_WO, V_WO, 0.0);
  const double best_speed = Eigen::Vector3d(best.qdot[0], best.qdot[1], best.qdot[2]).norm();
  // Joint rates for a prescribed u̇ via the same linear system.
  const FingerKinematics k = forward_kinematics(f, sols[0]);
  for (const double du : {-0.3, -0.01, 0.01, 0.3}) {
    const double udot = best.udot + du;
    const Vec2 c = curve->point(u) - 0.7 * n_W;
    const Vec2 cdot =
        point_velocity(X_WO, V_WO, c) + 2.0 * (1.0 + 0.7 / 2.0) * curve->tangent(u) * udot;
    const double phidot = V_WO.omega + (1.0 / 0.7 + 0.5) * 2.0 * udot;
    const Eigen::Vector3d qdot = k.J.lu().solve(Eigen::Vector3d(cdot.x(), cdot.y(), phidot));
    EXPECT_GT(qdot.norm(), best_speed);
  }
}

// The two places where the rates are undefined throw RollingSingularity with their kind.
TEST(RollingRates, SingularitiesAreReportedWithTheirKind) {
  // κ_o = 0 at the flat point u = 0 of the superellipse |x/2|^4 + |y/2|^4 = 1 and a tip so
  // large that κ_f = 1/r is negligible: κ_f + κ_o ≈ 0.
  const auto flat = make_superellipse(2.0, 2.0, 4.0);
  ASSERT_LT(std::fabs(flat->curvature(0.0)), 1e-12);
  FingerModel f;
  f.X_WB = Pose2{Vec2(0.0, 0.0), 0.0};
  f.links = {3.0, 3.0, 2.0};
  f.tip_radius = 1e12;
  const std::array<double, 3> q{0.3, 1.0, -0.4};
  const Twist2 V{0.1, Vec2(0.0, 0.0)};
  try {
    rolling_rates(f, q, *flat, 0.0, Pose2{}, V, 0.0);
    ADD_FAILURE() << "no exception";
  } catch (const RollingSingularity& e) {
    EXPECT_EQ(e.kind(), RollingSingularity::Kind::contact);
    EXPECT_NE(std::string(e.what()).find("kappa_f + kappa_o"), std::string::npos) << e.what();
  }
  // A normal tip there is fine.
  f.tip_radius = 0.7;
  EXPECT_NO_THROW(rolling_rates(f, q, *flat, 0.0, Pose2{}, V, 0.0));

  // q_2 = 0: the arm is straight, det J_q = l_1 l_2 sin q_2 = 0.
  const auto disk = make_circle(2.0);
  try {
    rolling_rates(f, {0.3, 0.0, -0.4}, *disk, 1.0, Pose2{}, V, 0.0);
    ADD_FAILURE() << "no exception";
  } catch (const RollingSingularity& e) {
    EXPECT_EQ(e.kind(), RollingSingularity::Kind::kinematic);
    EXPECT_NE(std::string(e.what()).find("kinematic singularity"), std::string::npos) << e.what();
  }
  // Just off the threshold it is not.
  EXPECT_NO_THROW(rolling_rates(f, {0.3, 2.0 * kSingularSin, -0.4}, *disk, 1.0, Pose2{}, V, 0.0));
}

// The sliding rates keep the contact (v_n = 0) and move the contact along the object at the
// commanded rate; the slip and the relative rotation they report are those of the tip's
// motion measured from the bodies' twists (relative_contact_motion), and they satisfy
// (C.1)-(C.2) as contact_rates states them.
TEST(SlidingRates, SlipAndRotationAreTheTipsMotion) {
  const auto curve = make_ellipse(4, 2.5);
  FingerModel f;
  f.X_WB = Pose2{Vec2(0.0, 9.0), -1.6};
  f.links = {3.0, 3.0, 2.0};
  f.tip_radius = 0.7;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uni(-1, 1);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Pose2 X_WO{Vec2(0.3 * uni(rng), 0.3 * uni(rng)), 0.5 * uni(rng)};
    const Twist2 V_WO{uni(rng), Vec2(uni(rng), uni(rng))};
    const double u = 1.5708 + 0.5 * uni(rng);
    const double udot = 2.0 * uni(rng);
    const Vec2 n_W = rotate(X_WO.theta, curve->inward_normal(u));
    const Vec2 c = transform(X_WO, curve->point(u)) - f.tip_radius * n_W;
    const auto sols = inverse_kinematics(f, c, std::atan2(n_W.y(), n_W.x()) + 0.3 * uni(rng));
    if (sols.empty()) continue;
    const std::array<double, 3> q = sols[0];
    const SlidingRates r = sliding_rates(f, q, *curve, u, udot, X_WO, V_WO, trial % 2 ? 0.0 : 2.0);
    EXPECT_EQ(r.udot, udot);

    const FingerKinematics k = forward_kinematics(f, q);
    const Eigen::Vector3d tw = k.J * Eigen::Vector3d(r.qdot[0], r.qdot[1], r.qdot[2]);
    const Pose2 X_WF{k.tip_centre(), k.phi[2]};
    const Twist2 V_WF{tw.z(), Vec2(tw.x(), tw.y())};
    const Vec2 p_WC = transform(X_WO, curve->point(u));
    const Vec2 t_WF = -rotate(X_WO.theta, curve->tangent(u));
    const contact::RelativeContactMotion rel =
        contact::relative_contact_motion(X_WO, V_WO, X_WF, V_WF, p_WC, t_WF);
    EXPECT_NEAR(rel.v_n, 0.0, 1e-9) << "contact kept";
    EXPECT_NEAR(rel.v_t, r.v_t, 1e-9);
    EXPECT_NEAR(rel.omega_rel, r.omega_rel, 1e-9);
    const contact::ContactRates cr =
        contact::contact_rates(curve->curvature(u), 1.0 / f.tip_radius, rel.omega_rel, rel.v_t);
    EXPECT_NEAR(cr.ds_o, curve->speed(u) * udot, 1e-9);
    EXPECT_NEAR(cr.ds_f, f.tip_radius * r.psidot, 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// Any other relative rotation, with its joint rates from the same constraint, costs more.
TEST(SlidingRates, MinimisesJointSpeedPlusWeightedRotation) {
  const auto curve = make_circle(2.0);
  FingerModel f;
  f.X_WB = Pose2{Vec2(0.0, 7.0), -1.5};
  f.links = {2.5, 2.5, 1.5};
  const Twist2 V_WO{0.7, Vec2(0.1, 0.0)};
  const double u = 1.4, udot = -0.6;
  const Vec2 n_W = curve->inward_normal(u);
  const Vec2 c = curve->point(u) - 0.7 * n_W;
  const auto sols = inverse_kinematics(f, c, std::atan2(n_W.y(), n_W.x()) + 0.2);
  ASSERT_FALSE(sols.empty());
  const FingerKinematics k = forward_kinematics(f, sols[0]);
  for (const double w : {0.0, 3.0}) {
    const SlidingRates best = sliding_rates(f, sols[0], *curve, u, udot, Pose2{}, V_WO, w);
    auto cost = [&](double omega_rel) {
      const Vec2 cdot =
          point_velocity(Pose2{}, V_WO, c) + 2.0 * (1.0 + 0.7 / 2.0) * curve->tangent(u) * udot;
      const Eigen::Vector3d qdot =
          k.J.lu().solve(Eigen::Vector3d(cdot.x(), cdot.y(), V_WO.omega + omega_rel));
      return qdot.squaredNorm() + w * 0.49 * omega_rel * omega_rel;
    };
    const Eigen::Vector3d qdot(best.qdot[0], best.qdot[1], best.qdot[2]);
    EXPECT_NEAR(cost(best.omega_rel),
                qdot.squaredNorm() + w * 0.49 * best.omega_rel * best.omega_rel, 1e-9);
    for (const double d : {-0.3, -0.01, 0.01, 0.3})
      EXPECT_GT(cost(best.omega_rel + d), cost(best.omega_rel));
  }
}

// A tip that slides from u_0 to u_1 on an object held still, integrated with RK4 from
// sliding_rates with a rolling weight so large that it does not turn (ω_rel → 0). Returns
// the joint angles and ψ at the end, and checks the closed forms of a tip that translates:
//   v_t = −(κ_f + κ_o) ds_o/dt / κ_f = −(1 + r κ_o) σ u̇      (C.1 with ω_rel = 0),
//   ds_f/dt = κ_o ds_o/dt / κ_f = r κ_o σ u̇                   (C.2 with ω_rel = 0),
// at every step, and at the end: φ_3 unchanged, ψ turned as the normal did,
//   ψ − ψ_0 = α_n(u_1) − α_n(u_0),
// and the contact kept with the slip δ = −(s_o(u_0 → u_1) + r (α_n(u_1) − α_n(u_0))):
// contact_residual with that slip below 1e-8.
void slide_without_turning(const Curve& curve, const FingerModel& f, double u0, double u1,
                           double phi3_offset) {
  const double r = f.tip_radius;
  const ContactPath path{u0, u1, 0.0, 1.0};
  const Vec2 n0 = curve.inward_normal(u0);
  const double alpha0 = std::atan2(n0.y(), n0.x());
  const auto sols = inverse_kinematics(f, curve.point(u0) - r * n0, alpha0 + phi3_offset);
  ASSERT_FALSE(sols.empty());
  std::array<double, 4> y{sols[0][0], sols[0][1], sols[0][2], -phi3_offset};  // q, ψ
  const double phi3_start = forward_kinematics(f, sols[0]).phi[2];
  constexpr double kHeavy = 1e12;
  double largest_slip = 0.0;
  auto rate = [&](double t, const std::array<double, 4>& s) {
    const SlidingRates sr = sliding_rates(f, {s[0], s[1], s[2]}, curve, path.u(t), path.udot(t),
                                          Pose2{}, Twist2{}, kHeavy);
    const double u = path.u(t), ds_o = curve.speed(u) * path.udot(t);
    const double kappa = curve.curvature(u);
    EXPECT_NEAR(sr.omega_rel, 0.0, 1e-10);
    EXPECT_NEAR(sr.v_t, -(1.0 + r * kappa) * ds_o, 1e-9);
    EXPECT_NEAR(ds_o, -(1.0 / r) * sr.v_t / (1.0 / r + kappa), 1e-9);  // (C.1)
    EXPECT_NEAR(r * sr.psidot, r * kappa * ds_o, 1e-9);                // (C.2)
    largest_slip = std::max(largest_slip, std::fabs(sr.v_t));
    return std::array<double, 4>{sr.qdot[0], sr.qdot[1], sr.qdot[2], sr.psidot};
  };
  const int steps = 2000;
  const double h = 1.0 / steps;
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    auto axpy = [&](const std::array<double, 4>& a, double s, const std::array<double, 4>& b) {
      std::array<double, 4> out{};
      for (std::size_t i = 0; i < 4; ++i) out[i] = a[i] + s * b[i];
      return out;
    };
    const auto k1 = rate(t, y);
    const auto k2 = rate(t + h / 2, axpy(y, h / 2, k1));
    const auto k3 = rate(t + h / 2, axpy(y, h / 2, k2));
    const auto k4 = rate(t + h, axpy(y, h, k3));
    for (std::size_t i = 0; i < 4; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  EXPECT_GT(largest_slip, 0.1);
  const std::array<double, 3> q{y[0], y[1], y[2]};
  EXPECT_NEAR(forward_kinematics(f, q).phi[2], phi3_start, 1e-9) << "the tip does not turn";
  const Vec2 n1 = curve.inward_normal(u1);
  const double turn = std::atan2(cross2(n0, n1), n0.dot(n1));
  EXPECT_NEAR(y[3] - (-phi3_offset), turn, 1e-9);
  const double slip = -(curve.arc_length(u0, u1) + r * turn);
  EXPECT_LT(contact_residual(f, q, curve, Pose2{}, Contact{true, u1, y[3]},
                             Contact{true, u0, -phi3_offset}, slip),
            1e-8);
  // Without the slip the arcs do not balance: the residual sees the slide.
  EXPECT_GT(contact_residual(f, q, curve, Pose2{}, Contact{true, u1, y[3]},
                             Contact{true, u0, -phi3_offset}),
            0.1);
}

// Around a circle of radius R (κ_o = 1/R): ds_o/dt = −κ_f v_t / (κ_f + κ_o), i.e. the tip
// slips by −(R + r) Δu, its centre's path, and its contact runs around it by r Δu.
TEST(ContactPath, SlideEndIsTheNearerTurnOfTheTarget) {
  EXPECT_EQ(slide_end(1.0, 2.0), 2.0);  // within π: the target itself, bit for bit
  EXPECT_EQ(slide_end(2.0, 2.0 - kPi), 2.0 - kPi);
  EXPECT_NEAR(slide_end(0.1, 6.2), 6.2 - 2.0 * kPi, 1e-15);
  EXPECT_NEAR(slide_end(6.0, 0.2), 0.2 + 2.0 * kPi, 1e-15);
  EXPECT_NEAR(slide_end(-1.0, 5.0), 5.0 - 2.0 * kPi, 1e-15);
  EXPECT_NEAR(slide_end(7.0, -5.0), -5.0 + 4.0 * kPi, 1e-15);
  for (const double u0 : {-7.0, -1.0, 0.0, 3.0, 9.0})
    for (const double u : {-6.0, -2.0, 0.5, 4.0, 6.2})
      EXPECT_LE(std::abs(slide_end(u0, u) - u0), kPi + 1e-12) << u0 << " " << u;
}

TEST(SlidingRates, TipSlidingAroundACircleWithoutTurning) {
  const auto circle = make_circle(2.0);
  FingerModel f;
  f.X_WB = Pose2{Vec2(0.0, 7.0), -1.5};
  f.links = {2.5, 2.5, 1.5};
  f.tip_radius = 0.7;
  slide_without_turning(*circle, f, 1.4, 1.9, 0.2);
  // The closed form of the circle: α_n turns by Δu, the slip is −(R + r) Δu.
  EXPECT_NEAR(circle->arc_length(1.4, 1.9) + 0.7 * 0.5, (2.0 + 0.7) * 0.5, 1e-12);
}

// Along the flat top side of the superellipse |x/3|^8 + |y/2|^8 = 1 (κ_o ≈ 0 there): the
// tip slips by minus the arc length, its contact stays on the same tip point.
TEST(SlidingRates, TipSlidingOnAFlatSideOfASuperellipse) {
  const auto flat = make_superellipse(3.0, 2.0, 8.0);
  const double u0 = 1.5708 - 0.15, u1 = 1.5708 + 0.15;
  for (double u = u0; u <= u1; u += 0.01) ASSERT_LT(std::fabs(flat->curvature(u)), 0.05) << u;
  FingerModel f;
  f.X_WB = Pose2{Vec2(0.5, 8.0), -1.6};
  f.links = {3.0, 3.0, 1.5};
  f.tip_radius = 0.7;
  slide_without_turning(*flat, f, u0, u1, -0.25);
}

}  // namespace
}  // namespace fingergait::sim
