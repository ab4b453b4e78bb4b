// Tests sim/src/rolling.cpp: the commanded motion and the rolling rates, checked against
// the contact kinematics of contact/ (no slip, no separation, equations C.1–C.2).
#include "fingergait/sim/rolling.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace fingergait::sim
