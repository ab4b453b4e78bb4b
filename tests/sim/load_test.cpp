// Tests sim/load.h on every row of a loaded run of the paper's example (gravity 9.81 on a
// unit mass and a force with a torque): the grip force against the GLPK LP reference
// (tests/support/lp_force_closure.h: lp_grip_force) to 1e-7 relative, and each finger's
// joint torques against τ = J(q)ᵀ [f; (p − c) × f] with hand.h's Jacobian, for the forces
// core/grip_force.h finds; then the limits: a max_normal_force below what the run needs
// stops a roll that must be completed (exit 3's load_limit, naming the finger and the
// numbers), and a limit under which the holders cannot carry the load refuses the lift; and
// "past a limit" is whether ANY forces are within the limits: on every row of the run, with
// per-finger normal-force and joint-torque limits, against GLPK's feasibility LP of the same
// limits formulated on its own (tests/support: lp_within_limits, the torques through hand.h's
// Jacobian) — rows whose least-largest-normal-force solution breaks a limit but other forces
// keep every one are not flagged, rows where no forces do are.
#include "fingergait/sim/load.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "fingergait/core/grip_force.h"
#include "fingergait/core/wrench.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/simulator.h"
#include "support/lp_force_closure.h"
#include "support/random_grasps.h"
#include "support/test_paths.h"
#include "support/three_fingers_on_ellipse.h"

namespace fingergait::sim {
namespace {

Scenario loaded_example() {
  Scenario sc = record::load_scenario(
      (std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios/ellipse_rotate_120.yaml")
          .lexically_normal()
          .string());
  Load gravity;
  gravity.gravity = Vec2(0.0, -9.81);
  gravity.mass = 1.0;
  Load push;
  push.force = Vec2(2.0, 1.0);
  push.torque = 0.5;
  sc.model.loads = {gravity, push};
  return sc;
}

TEST(Load, GripForcesAndTorquesOfEveryRowAgreeWithIndependentReferences) {
  const Scenario sc = loaded_example();
  const RunResult run = run_scenario(sc);
  ASSERT_FALSE(run.failure) << run.failure->what();
  const Model& m = sc.model;
  double worst = 0.0;
  for (const TrajectoryRow& row : run.trajectory.rows) {
    SCOPED_TRACE("t = " + std::to_string(row.t));
    ASSERT_TRUE(row.grip_force);
    ASSERT_EQ(row.torque.size(), m.fingers.size());
    std::vector<int> holders;
    std::vector<double> u;
    for (std::size_t i = 0; i < row.contacts.size(); ++i)
      if (row.contacts[i].touching) {
        holders.push_back(static_cast<int>(i));
        u.push_back(row.contacts[i].u);
      }
    const std::vector<Wrench> w = grasp_map(*m.curve, u, m.mu);
    double reference = 0.0;
    std::vector<double> torque(m.fingers.size(), 0.0);
    for (const Load& load : m.loads) {
      const Vec2 f_W = load.gravity ? Vec2(load.mass * *load.gravity) : load.force;
      const Vec2 f_O = rotate(-row.X_WO.theta, f_W);
      const Wrench w_ext(f_O.x(), f_O.y(), load.torque);
      reference = std::max(reference, test_support::lp_grip_force(w, w_ext));
      const GripForce g = grip_force(*m.curve, u, m.mu, w_ext);
      ASSERT_TRUE(g.feasible());
      for (std::size_t k = 0; k < holders.size(); ++k) {
        const auto i = static_cast<std::size_t>(holders[k]);
        const FingerKinematics kin = forward_kinematics(m.fingers[i], row.q[i]);
        const Vec2 f = rotate(row.X_WO.theta, g.f_O[k]);
        const Vec2 p = transform(row.X_WO, m.curve->point(u[k]));
        const Vec2 r = p - kin.tip_centre();
        const Eigen::Vector3d F(f.x(), f.y(), r.x() * f.y() - r.y() * f.x());
        const Eigen::Vector3d tau = kin.J.transpose() * F;
        torque[i] = std::max(torque[i], tau.cwiseAbs().maxCoeff());
      }
    }
    EXPECT_NEAR(*row.grip_force, reference, 1e-7 * reference);
    for (std::size_t i = 0; i < torque.size(); ++i)
      EXPECT_NEAR(row.torque[i], torque[i], 1e-9 * std::max(1.0, torque[i])) << "finger " << i + 1;
    worst = std::max(worst, *row.grip_force);
  }
  EXPECT_GT(worst, 30.0);  // the two-finger holds against gravity at μ = 0.3
  std::printf("largest grip force %.6g over %zu rows\n", worst, run.trajectory.rows.size());
}

TEST(Load, ALimitBelowWhatTheRunNeedsStopsItThere) {
  Scenario sc = loaded_example();
  sc.model.loads.resize(1);  // gravity alone
  sc.phases.resize(1);       // the first roll, fingers 1 and 2
  const RunResult free = run_scenario(sc);
  ASSERT_FALSE(free.failure) << free.failure->what();
  double needs = 0.0;
  for (const TrajectoryRow& row : free.trajectory.rows) needs = std::max(needs, *row.grip_force);
  for (FingerModel& f : sc.model.fingers) f.max_normal_force = 0.95 * needs;
  const RunResult stopped = run_scenario(sc);
  ASSERT_TRUE(stopped.failure);
  EXPECT_EQ(stopped.failure->kind(), FailureKind::load_limit);
  const std::string what = stopped.failure->what();
  EXPECT_NE(what.find("normal force"), std::string::npos) << what;
  EXPECT_NE(what.find("above its max_normal_force"), std::string::npos) << what;
  EXPECT_TRUE(stopped.trajectory.rows.back().past_limit);
  for (std::size_t k = 0; k + 1 < stopped.trajectory.rows.size(); ++k)
    EXPECT_LE(*stopped.trajectory.rows[k].grip_force, 0.95 * needs);
}

TEST(Load, ALiftTheHoldersCannotCarryIsRefused) {
  Scenario sc = loaded_example();
  sc.model.loads.resize(1);
  // After the first roll finger 3 is put down and finger 1 lifted: fingers 2 and 3 alone
  // cannot hold the unit mass with at most 1 of normal force each.
  for (FingerModel& f : sc.model.fingers) f.max_normal_force = 1000.0;
  sc.model.fingers[2].max_normal_force = 1.0;
  sc.phases.resize(3);
  const RunResult run = run_scenario(sc);
  ASSERT_TRUE(run.failure);
  EXPECT_EQ(run.failure->kind(), FailureKind::load_limit);
  EXPECT_NE(std::string(run.failure->what()).find("cannot lift finger 1"), std::string::npos)
      << run.failure->what();
}

// The state of a logged row (ψ aside, which no force depends on).
State state_of(const TrajectoryRow& row) {
  State s;
  s.t = row.t;
  s.X_WO = row.X_WO;
  s.q = row.q;
  s.contacts = row.contacts;
  return s;
}

// The reference: whether every entry of m.loads is carried by the touching fingers of `row`
// within their limits, by GLPK's feasibility LP on the grasp map of tests/support (the
// ellipse (4, 2.5)), each limited quantity a row of L x ≤ limits: a finger's normal force
// a + b, and its joint torques τ = J(q)ᵀ [f; (p − c) × f] of each edge force f± in W, both
// signs; and the least limit scale over the entries that fails (GLPK's lp_limit_scale).
struct Reference {
  bool within = true;
  double scale = 0.0;       // the largest s* over the entries
  bool grip_within = true;  // the forces of least largest normal force within every limit
};

Reference reference(const Model& m, const TrajectoryRow& row) {
  std::vector<std::size_t> holders;
  std::vector<double> u;
  for (std::size_t i = 0; i < row.contacts.size(); ++i)
    if (row.contacts[i].touching) {
      holders.push_back(i);
      u.push_back(row.contacts[i].u);
    }
  const std::vector<Wrench> w = test_support::ellipse_grasp_map(4.0, 2.5, m.mu, u);
  const auto n = static_cast<Eigen::Index>(w.size());
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> limits;
  for (std::size_t k = 0; k < holders.size(); ++k) {
    const FingerModel& f = m.fingers[holders[k]];
    const auto a = static_cast<Eigen::Index>(2 * k);
    if (f.max_normal_force) {
      Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(n);
      r(a) = r(a + 1) = 1.0;
      rows.push_back(r);
      limits.push_back(*f.max_normal_force);
    }
    if (f.max_joint_torque) {
      const FingerKinematics kin = forward_kinematics(f, row.q[holders[k]]);
      const Vec2 p = transform(row.X_WO, m.curve->point(u[k]));
      const Vec2 c = p - kin.tip_centre();
      Eigen::Matrix<double, 3, 2> tau;  // the joint torques of the two edge forces
      for (int e = 0; e < 2; ++e) {
        const Vec2 fe = rotate(row.X_WO.theta, w[2 * k + static_cast<std::size_t>(e)].head<2>());
        tau.col(e) =
            kin.J.transpose() * Eigen::Vector3d(fe.x(), fe.y(), c.x() * fe.y() - c.y() * fe.x());
      }
      for (int j = 0; j < 3; ++j)
        for (const double sign : {1.0, -1.0}) {
          Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(n);
          r(a) = sign * tau(j, 0);
          r(a + 1) = sign * tau(j, 1);
          rows.push_back(r);
          limits.push_back(*f.max_joint_torque);
        }
    }
  }
  Eigen::MatrixXd L(static_cast<Eigen::Index>(rows.size()), n);
  Eigen::VectorXd bound(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    L.row(static_cast<Eigen::Index>(k)) = rows[k];
    bound(static_cast<Eigen::Index>(k)) = limits[k];
  }
  const Eigen::MatrixXd G = bound.cwiseInverse().asDiagonal() * L;
  Reference out;
  for (const Load& load : m.loads) {
    const Vec2 f_O = rotate(-row.X_WO.theta, load_force_W(load));
    const Wrench w_ext(f_O.x(), f_O.y(), load.torque);
    out.within = out.within && test_support::lp_within_limits(w, w_ext, L, bound);
    out.scale = std::max(out.scale, test_support::lp_limit_scale(w, w_ext, G));
    const GripForce g = grip_force(*m.curve, u, m.mu, w_ext);
    const Eigen::Map<const Eigen::VectorXd> x(g.x.data(), n);
    if (rows.size() > 0 && (G * x).maxCoeff() > 1.0) out.grip_within = false;
  }
  return out;
}

// Limits under which the run's grasps are carried, or not, depending on how the forces are
// shared: in each case the least-largest-normal-force solution breaks a limit on some rows
// where other forces keep them all, and on others none do.
struct LimitCase {
  const char* name;
  std::vector<std::optional<double>> normal, torque;  // per finger; of its largest need
};

// The example's hand with all three fingers on the ellipse (tests/support), turning it 30°
// and back against gravity on a unit mass and a force (−5, 0) with a torque 2.
Scenario three_finger_rolls() {
  Scenario sc = record::parse_scenario(
      test_support::three_fingers_on_ellipse("  - roll: {rotation_deg: 30, duration: 1.0}\n"
                                             "  - roll: {rotation_deg: -30, duration: 1.0}\n"),
      "three.yaml");
  Load gravity;
  gravity.gravity = Vec2(0.0, -9.81);
  gravity.mass = 1.0;
  Load push;
  push.force = Vec2(-5.0, 0.0);
  push.torque = 2.0;
  sc.model.loads = {gravity, push};
  return sc;
}

TEST(Load, PastALimitIsWhetherAnyForcesKeepEveryLimit) {
  const Scenario sc = three_finger_rolls();
  const RunResult run = run_scenario(sc);
  ASSERT_FALSE(run.failure) << run.failure->what();
  // Each finger's largest normal force and joint |torque| in the forces of least largest
  // normal force, over the rows and the entries: the limits are fractions of them.
  std::vector<double> normal(3, 0.0), torque(3, 0.0);
  for (const TrajectoryRow& row : run.trajectory.rows) {
    std::vector<double> u;
    for (const Contact& c : row.contacts) u.push_back(c.u);
    ASSERT_EQ(u.size(), 3u);
    for (const Load& load : sc.model.loads) {
      const Vec2 f_O = rotate(-row.X_WO.theta, load_force_W(load));
      const GripForce g =
          grip_force(*sc.model.curve, u, sc.model.mu, Wrench(f_O.x(), f_O.y(), load.torque));
      ASSERT_TRUE(g.feasible());
      for (std::size_t i = 0; i < 3; ++i)
        normal[i] = std::max(normal[i], g.x[2 * i] + g.x[2 * i + 1]);
    }
    for (std::size_t i = 0; i < 3; ++i) torque[i] = std::max(torque[i], row.torque[i]);
  }
  const std::vector<LimitCase> cases = {
      {"finger 3's normal force low", {1.5, 1.5, 0.5}, {}},
      {"finger 1's normal force low", {0.5, 1.5, 1.5}, {}},
      {"finger 3's joints weak", {}, {1.5, 1.5, 0.5}},
      {"finger 1's joints weak", {}, {0.5, 1.5, 1.5}},
      {"fingers 1 and 3 weak, joints and tips", {0.8, 1.2, 0.6}, {0.9, 1.2, 0.7}},
  };
  int freed_total = 0, refused_total = 0;
  for (const LimitCase& c : cases) {
    SCOPED_TRACE(c.name);
    Model m = sc.model;
    for (std::size_t i = 0; i < m.fingers.size(); ++i) {
      if (i < c.normal.size() && c.normal[i])
        m.fingers[i].max_normal_force = *c.normal[i] * normal[i];
      if (i < c.torque.size() && c.torque[i])
        m.fingers[i].max_joint_torque = *c.torque[i] * torque[i];
    }
    int freed = 0, refused = 0, near = 0;
    for (const TrajectoryRow& row : run.trajectory.rows) {
      SCOPED_TRACE("t = " + std::to_string(row.t));
      const Reference ref = reference(m, row);
      if (std::abs(ref.scale - 1.0) < 1e-6) {
        ++near;  // either verdict is right to rounding
        continue;
      }
      const State s = state_of(row);
      const LoadReport report = load_report(m, s, touching_fingers(s));
      EXPECT_EQ(!report.past_limit, ref.within) << (report.past_limit ? *report.past_limit : "");
      if (ref.within && !ref.grip_within) ++freed;
      if (!ref.within) ++refused;
      // The columns are the least-largest-normal-force solution's, whatever the limits.
      EXPECT_EQ(report.grip_force, *row.grip_force);
      EXPECT_EQ(report.torque, row.torque);
    }
    std::printf(
        "%s: %d rows carried by other forces than the least largest normal force's, %d "
        "past a limit, %d at it\n",
        c.name, freed, refused, near);
    EXPECT_GE(freed, 5);
    EXPECT_GE(refused, 5);
    freed_total += freed;
    refused_total += refused;
  }
  EXPECT_GT(freed_total, 200);
  EXPECT_GT(refused_total, 200);
}

// A roll under limits that the forces of least largest normal force break well before all
// forces must: it goes on past the first such row, every row it logs carried within the
// limits (GLPK), and fails where no forces are, naming the finger and the numbers. Finger 3
// may press with half of what those forces ask of it over the run, fingers 1 and 2 with 1.5
// times; the roll back from 30°, where the grasp starts within the limits.
TEST(Load, ARollGoesOnWhileOtherForcesKeepTheLimits) {
  const Scenario sc = three_finger_rolls();
  const RunResult free = run_scenario(sc);
  ASSERT_FALSE(free.failure) << free.failure->what();
  std::vector<double> normal(3, 0.0);
  for (const TrajectoryRow& row : free.trajectory.rows) {
    std::vector<double> u;
    for (const Contact& c : row.contacts) u.push_back(c.u);
    for (const Load& load : sc.model.loads) {
      const Vec2 f_O = rotate(-row.X_WO.theta, load_force_W(load));
      const GripForce g =
          grip_force(*sc.model.curve, u, sc.model.mu, Wrench(f_O.x(), f_O.y(), load.torque));
      for (std::size_t i = 0; i < 3; ++i)
        normal[i] = std::max(normal[i], g.x[2 * i] + g.x[2 * i + 1]);
    }
  }
  Model limited = sc.model;
  for (std::size_t i = 0; i < 3; ++i)
    limited.fingers[i].max_normal_force = (i == 2 ? 0.5 : 1.5) * normal[i];

  State s = initial_state(sc);
  Trajectory there, back;
  ASSERT_FALSE(PhaseRunner(sc.model).run(sc.phases[0], 0, s, there));
  const std::optional<RunError> failure = PhaseRunner(limited).run(sc.phases[1], 1, s, back);
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->kind(), FailureKind::load_limit);
  const std::string what = failure->what();
  EXPECT_NE(what.find(" normal force "), std::string::npos) << what;
  EXPECT_NE(what.find("above its max_normal_force"), std::string::npos) << what;
  EXPECT_NE(what.find("at best every limit ×"), std::string::npos) << what;
  // Every row but the last within the limits, by other forces from some row on; the last not.
  const std::vector<TrajectoryRow>& rows = back.rows;
  ASSERT_GE(rows.size(), 2u);
  EXPECT_TRUE(reference(limited, rows.front()).grip_within);
  double first_freed = -1.0;
  int freed = 0;
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    const Reference ref = reference(limited, rows[k]);
    EXPECT_TRUE(ref.within) << "t = " << rows[k].t;
    if (!ref.grip_within && first_freed < 0.0) first_freed = rows[k].t;
    freed += !ref.grip_within;
  }
  EXPECT_FALSE(reference(limited, rows.back()).within);
  EXPECT_GT(freed, 20);
  EXPECT_GT(failure->t(), first_freed);
  std::printf(
      "failed at t = %.6g, %d rows after the forces of least largest normal force broke "
      "the limit at t = %.6g: %s\n",
      failure->t(), freed, first_freed, what.c_str());
}

}  // namespace
}  // namespace fingergait::sim
