// The MuJoCo export without MuJoCo (mjcf/): the squeeze's contact forces balance the wrench
// asked of them inside their cones and are the nearest such forces to the aim (checked by
// random feasible perturbations, none of which comes closer); an antipodal pinch squeezes
// along its normals in closed form; the targets' torques are Jᵀ F by virtual work on the
// finger's forward kinematics (finite differences, not the cross products the export uses);
// the model's keyframe, pairs and actuators; the polygon's moment of inertia.
#include "fingergait/mjcf/mujoco_export.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <string>

#include "fingergait/core/curve.h"
#include "fingergait/core/error.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/io.h"
#include "fingergait/core/wrench.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/simulator.h"
#include "grip_targets.h"
#include "model_xml.h"
#include "support/test_paths.h"

namespace fingergait::mjcf {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

struct Grasp {
  std::vector<Vec2> p, n;
};
Grasp on_curve(const Curve& curve, const std::vector<double>& u) {
  Grasp g;
  for (const double ui : u) {
    g.p.push_back(curve.point(ui));
    g.n.push_back(curve.inward_normal(ui));
  }
  return g;
}

// The edge coefficients (a, b) of a force f at a contact of normal n: f = a f⁺ + b f⁻.
Eigen::Vector2d coefficients(const Vec2& f, const Vec2& n, double mu) {
  const Vec2 t(n.y(), -n.x());  // the curve's tangent, n = R(+90°) t
  const double fn = f.dot(n), ft = f.dot(t);
  return {0.5 * (fn + ft / mu), 0.5 * (fn - ft / mu)};
}

TEST(SqueezeForces, BalanceInsideTheConesAndNoFeasibleNeighbourIsNearerTheAim) {
  const auto curve = make_ellipse(4.0, 2.5);
  const double mu = 0.5;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, kTwoPi), W(-3.0, 3.0), unit(-1.0, 1.0);
  int tried = 0;
  for (int k = 0; k < 400 && tried < 60; ++k) {
    const int m = 2 + k % 3;
    std::vector<double> u;
    for (int i = 0; i < m; ++i) u.push_back(U(rng));
    const auto w_edges = grasp_map(*curve, u, mu);
    if (!force_closure(w_edges)) continue;
    ++tried;
    const Grasp g = on_curve(*curve, u);
    const Vec3 w(W(rng), W(rng), W(rng));
    const std::vector<double> aim(static_cast<std::size_t>(m), 10.0);
    const internal::ContactForces cf = internal::squeeze_forces(g.p, g.n, mu, Vec2::Zero(), w, aim);
    ASSERT_EQ(cf.f_W.size(), static_cast<std::size_t>(m));
    Vec3 total = Vec3::Zero();
    Eigen::VectorXd x(2 * m), c(2 * m);
    for (int i = 0; i < m; ++i) {
      total += Vec3(cf.f_W[i].x(), cf.f_W[i].y(), cross(g.p[i], cf.f_W[i]));
      const Eigen::Vector2d ab = coefficients(cf.f_W[i], g.n[i], mu);
      x.segment<2>(2 * i) = ab;
      EXPECT_GE(std::min(ab(0), ab(1)), 0.0);
      EXPECT_GE(std::min(ab(0), ab(1)) / ab.sum(), cf.least_margin - 1e-12);
    }
    EXPECT_LT((total - w).norm(), 1e-9 * (1.0 + w.norm()));
    EXPECT_GT(cf.least_margin, 0.0);
    // The aim: c = aim / 2 each, scaled by the doubling the export may have needed (the
    // smallest power of two that makes x's least coefficient at least its margin of it).
    double scale = 1.0;
    while (x.minCoeff() < 0.02 * 5.0 * scale - 1e-9 && scale < 64) scale *= 2;
    c.setConstant(5.0 * scale);
    const double margin = x.minCoeff() / (5.0 * scale);
    // Random moves within W x = w (the null space) that keep x ≥ its bound: none nearer c.
    Eigen::MatrixXd Wm(3, 2 * m);
    for (int i = 0; i < m; ++i) {
      const Vec2 t(g.n[i].y(), -g.n[i].x());
      for (int e = 0; e < 2; ++e) {
        const Vec2 f = g.n[i] + (e == 0 ? mu : -mu) * t;
        Wm.col(2 * i + e) << f.x(), f.y(), cross(g.p[i], f);
      }
    }
    const Eigen::MatrixXd null = Eigen::FullPivLU<Eigen::MatrixXd>(Wm).kernel();
    const double cost = (x - c).squaredNorm();
    for (int s = 0; s < 200; ++s) {
      Eigen::VectorXd d = Eigen::VectorXd::Zero(2 * m);
      for (Eigen::Index j = 0; j < null.cols(); ++j) d += unit(rng) * null.col(j);
      const Eigen::VectorXd y = x + 1e-3 * d / d.norm();
      if ((y.array() < std::min(margin, 0.5) * 5.0 * scale - 1e-12).any()) continue;
      if (y.minCoeff() < x.minCoeff() - 1e-12 && x.minCoeff() <= 0.02 * 5.0 * scale + 1e-9)
        continue;
      EXPECT_GE((y - c).squaredNorm(), cost - 1e-9) << "a feasible neighbour is nearer the aim";
    }
  }
  EXPECT_GE(tried, 30);
}

TEST(SqueezeForces, AnAntipodalPinchSqueezesAlongItsNormals) {
  const auto curve = make_circle(2.0);
  const Grasp g = on_curve(*curve, {0.0, kPi});
  const internal::ContactForces cf =
      internal::squeeze_forces(g.p, g.n, 0.3, Vec2::Zero(), Vec3::Zero(), {7.0, 7.0});
  ASSERT_EQ(cf.f_W.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(cf.f_W[i].dot(g.n[i]), 7.0, 1e-12);
    EXPECT_NEAR(std::abs(cross(g.n[i], cf.f_W[i])), 0.0, 1e-12);
  }
  EXPECT_NEAR(cf.least_margin, 0.5, 1e-12);
  EXPECT_NEAR(cf.largest_normal, 7.0, 1e-12);
}

TEST(SqueezeForces, ContactsThatCannotSqueezeGiveNone) {
  const auto curve = make_ellipse(4.0, 2.5);
  // Two contacts on the same side: no internal force inside both cones.
  const Grasp g = on_curve(*curve, {0.1, 0.4});
  EXPECT_TRUE(
      internal::squeeze_forces(g.p, g.n, 0.3, Vec2::Zero(), Vec3::Zero(), {10, 10}).f_W.empty());
}

// τ_j = F · ∂p/∂q_j for the point p of link 3 at the contact: the virtual work of the tip's
// force, by central differences of forward_kinematics, against the export's targets.
TEST(GripTargets, TheTargetsPushWithTheirForcesByVirtualWork) {
  const sim::Scenario sc = record::load_scenario(
      (std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios/ellipse_rotate_120.yaml")
          .string());
  const sim::RunResult run = sim::run_scenario(sc);
  ASSERT_FALSE(run.failure);
  // The first row held for 0.2 s: at rest, so q̇ = q̈ = 0 and the object's m a = I α = 0
  // exactly, and the targets' torques are the contact forces' alone.
  std::vector<sim::TrajectoryRow> rows(3, run.trajectory.rows.front());
  for (int k = 0; k < 3; ++k) rows[static_cast<std::size_t>(k)].t = 0.1 * k;
  MujocoSettings settings;
  const internal::CtrlTable table =
      internal::grip_targets(sc, rows, settings, {1.0, 5.5625}, Vec2::Zero());
  ASSERT_EQ(table.ctrl.size(), 3u);
  EXPECT_EQ(table.unheld_rows, 0u);
  const sim::TrajectoryRow& row = rows.front();
  Vec3 total = Vec3::Zero();
  int touching = 0;
  for (std::size_t i = 0; i < sc.model.fingers.size(); ++i) {
    if (!row.contacts[i].touching) continue;
    ++touching;
    const sim::FingerModel& fm = sc.model.fingers[i];
    const Vec2 p = transform(row.X_WO, sc.model.curve->point(row.contacts[i].u));
    const sim::FingerKinematics k0 = sim::forward_kinematics(fm, rows[0].q[i]);
    // p in link 3's frame, carried along by each joint.
    const Vec2 p_L3 = rotate(-k0.phi[2], p - k0.tip_centre());
    Eigen::Matrix<double, 2, 3> dp;
    for (int j = 0; j < 3; ++j) {
      auto qp = rows[0].q[i], qm = rows[0].q[i];
      qp[j] += 1e-6;
      qm[j] -= 1e-6;
      const auto kp = sim::forward_kinematics(fm, qp), km = sim::forward_kinematics(fm, qm);
      dp.col(j) = ((kp.tip_centre() + rotate(kp.phi[2], p_L3)) -
                   (km.tip_centre() + rotate(km.phi[2], p_L3))) /
                  2e-6;
    }
    // The force this finger's targets ask for: F from τ = dpᵀ F (least squares over 3 joints).
    Eigen::Vector3d tau;
    for (int j = 0; j < 3; ++j) tau(j) = settings.kp * (table.ctrl[0][3 * i + j] - rows[0].q[i][j]);
    const Eigen::Vector2d F = dp.transpose().colPivHouseholderQr().solve(tau);
    // Consistent: dpᵀ F reproduces every joint's torque.
    EXPECT_LT((dp.transpose() * F - tau).norm(), 1e-6 * (1.0 + tau.norm()));
    total += Vec3(F.x(), F.y(), cross(p - row.X_WO.p, F));
    const Vec2 n = rotate(row.X_WO.theta, sc.model.curve->inward_normal(row.contacts[i].u));
    EXPECT_GT(F.dot(n), 0.0);  // pushing into the object
  }
  EXPECT_GE(touching, 2);
  // At rest the forces balance: no net wrench on the object.
  EXPECT_LT(total.norm(), 1e-6);
}

TEST(MujocoExport, TheModelStatesTheKeyframePairsAndActuators) {
  const sim::Scenario sc = record::load_scenario(
      (std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios/ellipse_rotate_120.yaml")
          .string());
  const sim::RunResult run = sim::run_scenario(sc);
  ASSERT_FALSE(run.failure);
  const MujocoExport e = export_mujoco(sc, run.trajectory.rows);
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t k = 0; (k = e.model_xml.find(what, k)) != std::string::npos; ++k) ++n;
    return n;
  };
  // 3 fingers: 4·3 body–object pairs, 16·3 between fingers, 3·3 self pairs.
  EXPECT_EQ(count("<pair "), 12u + 48u + 9u);
  EXPECT_EQ(count("<position name="), 9u);
  EXPECT_EQ(count("type=\"hinge\" axis=\"0 0 1\" armature=\"0\""), 1u);  // object_theta
  const sim::TrajectoryRow& first = run.trajectory.rows.front();
  std::string qpos = "qpos=\"" + format_double(first.X_WO.p.x()) + " " +
                     format_double(first.X_WO.p.y()) + " " + format_double(first.X_WO.theta);
  for (const auto& q : first.q)
    for (const double v : q) qpos += " " + format_double(v);
  EXPECT_NE(e.model_xml.find(qpos + "\""), std::string::npos);
  EXPECT_EQ(e.ctrl_rows, run.trajectory.rows.size());
  EXPECT_GT(e.mesh_vertices, 100u);
  EXPECT_EQ(e.unheld_rows, 0u);
}

TEST(MujocoExport, RowsOfAnotherHandAreRefused) {
  const sim::Scenario sc = record::load_scenario(
      (std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios/ellipse_rotate_120.yaml")
          .string());
  sim::TrajectoryRow row;
  row.q.resize(2);
  row.contacts.resize(2);
  row.slip.resize(2);
  EXPECT_THROW(export_mujoco(sc, {row}), InputError);
  EXPECT_THROW(export_mujoco(sc, {}), InputError);
}

// A gait's path may end on the same posture named 2π away (joints are taken modulo 2π); a
// servo target must not turn the finger the whole way round.
TEST(GripTargets, JointsAreUnwrappedAcrossWholeTurns) {
  std::vector<sim::TrajectoryRow> rows(3);
  const double q[3] = {3.1, -3.1, 3.0 - kTwoPi};
  for (int k = 0; k < 3; ++k)
    rows[static_cast<std::size_t>(k)].q = {{q[k], 0.0, -4.0 + kTwoPi * k}};
  const auto out = internal::unwrapped_joints(rows);
  EXPECT_DOUBLE_EQ(out[0].q[0][0], 3.1);
  EXPECT_NEAR(out[1].q[0][0], -3.1 + kTwoPi, 1e-12);
  EXPECT_NEAR(out[2].q[0][0], 3.0, 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(out[static_cast<std::size_t>(k)].q[0][2], -4.0, 1e-12);
}

TEST(ModelXml, ThePolygonsMomentIsTheEllipses) {
  std::vector<Vec2> poly;
  for (int k = 0; k < 4096; ++k) {
    const double u = kTwoPi * k / 4096;
    poly.emplace_back(4.0 * std::cos(u), 2.5 * std::sin(u));
  }
  EXPECT_NEAR(internal::polar_moment_per_area(poly), (16.0 + 6.25) / 4.0, 1e-5);
}

}  // namespace
}  // namespace fingergait::mjcf
