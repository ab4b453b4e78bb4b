// Tests plan/src/finger_roll.cpp: one finger rolling alone (RK4 on sim/rolling.h's rates)
// against the whole simulator (CVODE on the same rates, every finger together), and where
// it stops.
#include "finger_roll.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "fingergait/core/types.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/simulator.h"
#include "support/test_paths.h"

namespace fingergait::plan {
namespace {

sim::Scenario circle_roll() {
  const auto file = std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios/circle_roll.yaml";
  return record::load_scenario(file.lexically_normal().string());
}

// Each finger of sc's roll, rolled alone with `how` (no clearance threshold),
// reaches the whole roll and ends where the simulator's run of sc ends it (u within 1e-7:
// CVODE at rtol 1e-10), and, when `other` is given, more than 1e-3 from where that other
// run ends it (another path).
void expect_matches_simulator(const sim::Scenario& sc, const RollAlone& how,
                              const sim::RunResult* other = nullptr) {
  const sim::RunResult run = sim::run_scenario(sc);
  ASSERT_FALSE(run.failure) << run.failure->what();
  const sim::State start = sim::initial_state(sc);
  const sim::InterferenceChecker checker(sc.model);
  for (int f = 0; f < 2; ++f) {
    SCOPED_TRACE(f);
    const auto fi = static_cast<std::size_t>(f);
    const FingerRollPath path =
        roll_alone(sc.model, checker, start, f, start.q[fi], start.contacts[fi].u, how);
    ASSERT_EQ(path.u.size(), static_cast<std::size_t>(std::lround(how.extent / how.step)));
    EXPECT_NEAR(path.reach, how.extent, 1e-12);
    EXPECT_NEAR(path.u.back(), run.final_state.contacts[fi].u, 1e-7);
    if (other) {
      EXPECT_GT(std::abs(path.u.back() - other->final_state.contacts[fi].u), 1e-3);
    }
  }
}

TEST(FingerRoll, AgreesWithTheSimulatorFingerByFinger) {
  // scenarios/circle_roll.yaml turns the disk by 60° about its centre with two fingers.
  expect_matches_simulator(circle_roll(), RollAlone{.extent = 60.0 * kDeg,
                                                    .step = 1.0 * kDeg,
                                                    .reach_max = 90.0 * kDeg,
                                                    .threshold = 0.0,
                                                    .rolling_weight = 0.0});
}

TEST(FingerRoll, AgreesWithTheSimulatorWithARollingWeight) {
  // The same roll with rolling_weight 10: the contacts roll less, along another path.
  sim::Scenario sc = circle_roll();
  auto& roll = std::get<sim::RollPhase>(sc.phases.at(0));
  roll.rolling_weight = 10.0;
  const sim::RunResult plain = sim::run_scenario(circle_roll());
  expect_matches_simulator(sc,
                           RollAlone{.extent = roll.rotation,
                                     .step = 1.0 * kDeg,
                                     .reach_max = 90.0 * kDeg,
                                     .threshold = 0.0,
                                     .rolling_weight = 10.0},
                           &plain);
}

TEST(FingerRoll, AgreesWithTheSimulatorWhileTheObjectMoves) {
  // The same roll with the disk moved by (0.3, -0.2) as it turns.
  sim::Scenario sc = circle_roll();
  auto& roll = std::get<sim::RollPhase>(sc.phases.at(0));
  roll.translation = Vec2(0.3, -0.2);
  const sim::RunResult still = sim::run_scenario(circle_roll());
  expect_matches_simulator(sc,
                           RollAlone{.extent = roll.rotation,
                                     .velocity = Twist2{1.0, roll.translation / roll.rotation},
                                     .step = 1.0 * kDeg,
                                     .reach_max = 90.0 * kDeg,
                                     .threshold = 0.0,
                                     .rolling_weight = 0.0},
                           &still);
}

TEST(FingerRoll, AgreesWithTheSimulatorInAPureTranslation) {
  // The disk moved by (0.3, -0.2) without turning: α runs over the displacement's fraction
  // (0 … 1, in 60 steps), the rotation no longer the independent variable.
  sim::Scenario sc = circle_roll();
  auto& roll = std::get<sim::RollPhase>(sc.phases.at(0));
  roll.rotation = 0.0;
  roll.translation = Vec2(0.3, -0.2);
  const sim::RunResult turned = sim::run_scenario(circle_roll());
  expect_matches_simulator(sc,
                           RollAlone{.extent = 1.0,
                                     .velocity = Twist2{0.0, roll.translation},
                                     .step = 1.0 / 60.0,
                                     .reach_max = 2.0,
                                     .threshold = 0.0,
                                     .rolling_weight = 0.0},
                           &turned);
}

TEST(FingerRoll, StopsBeforeTheClearanceThreshold) {
  // On circle_roll the smallest clearance falls from 0.70 to about 0.61.
  const sim::Scenario sc = circle_roll();
  const sim::State start = sim::initial_state(sc);
  const sim::InterferenceChecker checker(sc.model);
  double least = 1e300;
  for (int f = 0; f < 2; ++f) {
    const FingerRollPath path =
        roll_alone(sc.model, checker, start, f, start.q[static_cast<std::size_t>(f)],
                   start.contacts[static_cast<std::size_t>(f)].u,
                   RollAlone{.extent = 60.0 * kDeg,
                             .step = 2.0 * kDeg,
                             .reach_max = 90.0 * kDeg,
                             .threshold = 0.65,
                             .rolling_weight = 0.0});
    EXPECT_EQ(path.u.size(), static_cast<std::size_t>(std::lround(path.reach / (2.0 * kDeg))));
    least = std::min(least, path.reach);
  }
  EXPECT_GT(least, 0.0);
  EXPECT_LT(least, 60.0 * kDeg);
  // The other way round, and bounded by reach_max.
  const FingerRollPath back =
      roll_alone(sc.model, checker, start, 0, start.q[0], start.contacts[0].u,
                 RollAlone{.extent = 60.0 * kDeg,
                           .velocity = Twist2{-1.0, Vec2::Zero()},
                           .step = 2.0 * kDeg,
                           .reach_max = 10.0 * kDeg,
                           .threshold = 0.0,
                           .rolling_weight = 0.0});
  EXPECT_NEAR(back.reach, 10.0 * kDeg, 1e-12);
}

}  // namespace
}  // namespace fingergait::plan
