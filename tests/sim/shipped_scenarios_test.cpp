// Every shipped scenario (scenarios/*.yaml) is one a hand can carry out: it runs to its
// end, no finger overlaps itself in any row (an independent geometric test,
// tests/support/self_overlap.h), and every phase that starts or ends at rest by its
// profile has joint speed 0 in its first and last rows (trajectory.h: PhaseRecord).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/simulator.h"
#include "support/self_overlap.h"
#include "support/test_paths.h"

namespace fingergait::sim {
namespace {

std::vector<std::filesystem::path> shipped_scenarios() {
  std::vector<std::filesystem::path> files;
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios"))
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
