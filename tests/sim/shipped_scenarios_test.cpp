// Every shipped scenario (scenarios/*.yaml) is one a hand can carry out: it runs to its
// end, no finger overlaps itself in any row (an independent geometric test,
// tests/support/self_overlap.h), every phase that starts or ends at rest by its profile has
// joint speed 0 in its first and last rows (trajectory.h: PhaseRecord), and every row's
// mu_critical is where the GLPK LP reference (tests/support/lp_force_closure.h) changes its
// verdict: force-closure 1e-6 (relative) above it, not 1e-6 below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/wrench.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/simulator.h"
#include "support/lp_force_closure.h"
#include "support/self_overlap.h"
#include "support/test_paths.h"

namespace fingergait::sim {
namespace {

std::vector<std::filesystem::path> shipped_scenarios() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(
           std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios"))
    if (e.path().extension() == ".yaml") files.push_back(e.path().lexically_normal());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ShippedScenarios, RunWithNoFingerThroughItselfAndAtRestAtTheirBoundaries) {
  const std::vector<std::filesystem::path> files = shipped_scenarios();
  ASSERT_GE(files.size(), 5u);
  for (const std::filesystem::path& file : files) {
    SCOPED_TRACE(file.string());
    const Scenario sc = record::load_scenario(file.string());
    EXPECT_TRUE(sc.model.self_interference);
    const RunResult run = run_scenario(sc);
    ASSERT_FALSE(run.failure) << run.failure->what();
    std::vector<test_support::RawFinger> raw;
    for (const FingerModel& f : sc.model.fingers)
      raw.push_back(
          {{f.X_WB.p.x(), f.X_WB.p.y(), f.X_WB.theta}, f.links, f.link_width, f.tip_radius});
    int overlapping = 0;
    for (const TrajectoryRow& row : run.trajectory.rows)
      for (std::size_t i = 0; i < raw.size(); ++i)
        overlapping += !test_support::self_overlaps(raw[i], row.q[i]).empty();
    EXPECT_EQ(overlapping, 0);
    int checked = 0;
    for (const TrajectoryRow& row : run.trajectory.rows) {
      const int slider = row.kind == PhaseKind::slide
                             ? run.trajectory.phases[static_cast<std::size_t>(row.phase)].finger
                             : -1;
      std::vector<double> u;
      for (std::size_t i = 0; i < row.contacts.size(); ++i)
        if (row.contacts[i].touching && static_cast<int>(i) != slider)
          u.push_back(row.contacts[i].u);
      ASSERT_TRUE(std::isfinite(row.mu_critical)) << "t = " << row.t;
      EXPECT_LT(row.mu_critical, sc.model.mu) << "t = " << row.t;
      // The LP decides to 1e-9 of its margin, which a μ within 1e-3 of 0 can fall below (the
      // disk's contacts need no friction at all): it is asked 1e-3 above then.
      EXPECT_TRUE(test_support::lp_force_closure(
          grasp_map(*sc.model.curve, u, row.mu_critical + std::max(1e-6 * row.mu_critical, 1e-3))))
          << "t = " << row.t;
      if (row.mu_critical > 1e-3) {
        EXPECT_FALSE(test_support::lp_force_closure(
            grasp_map(*sc.model.curve, u, row.mu_critical * (1 - 1e-6))))
            << "t = " << row.t;
      }
      ++checked;
    }
    EXPECT_EQ(checked, static_cast<int>(run.trajectory.rows.size()));
    ASSERT_EQ(run.trajectory.phases.size(), sc.phases.size());
    for (std::size_t k = 0; k < sc.phases.size(); ++k) {
      const auto* roll = std::get_if<RollPhase>(&sc.phases[k]);
      if (roll != nullptr && roll->until == RollPhase::Until::event) continue;
      EXPECT_LT(run.trajectory.phases[k].joint_speed_first, 1e-12) << "phase " << k;
      EXPECT_LT(run.trajectory.phases[k].joint_speed_last, 1e-12) << "phase " << k;
    }
  }
}

}  // namespace
}  // namespace fingergait::sim
