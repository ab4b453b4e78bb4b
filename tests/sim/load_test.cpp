// Tests sim/load.h on every row of a loaded run of the paper's example (gravity 9.81 on a
// unit mass and a force with a torque): the grip force against the GLPK LP reference
// (tests/support/lp_force_closure.h: lp_grip_force) to 1e-7 relative, and each finger's
// joint torques against τ = J(q)ᵀ [f; (p − c) × f] with hand.h's Jacobian, for the forces
// core/grip_force.h finds; then the limits: a max_normal_force below what the run needs
// stops a roll that must be completed (exit 3's load_limit, naming the finger and the
// numbers), and a limit under which the holders cannot carry the load refuses the lift.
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
#include "fingergait/sim/hand.h"
#include "fingergait/sim/simulator.h"
#include "support/lp_force_closure.h"
#include "support/test_paths.h"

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

}  // namespace
}  // namespace fingergait::sim
