// Tests plan/src/search_periods.cpp's free functions: the object's symmetry period (π for
// the centrally symmetric curves, p(u + π) = −p(u) in closed form; 0 for the egg of
// scenarios/tasks/egg.txt) and when a task may close a period (a pure rotation beyond it by
// more than the goal's tolerance). Closing and repeating a period are the planner tests' (its
// two full turns).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "fingergait/core/curve.h"
#include "fingergait/plan/task.h"
#include "search.h"
#include "support/test_paths.h"

namespace fingergait::plan::internal {
namespace {

std::shared_ptr<const Curve> egg() {
  return parse_object_spec(
      "points:" +
      (std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios/tasks/egg.txt").string());
}

TEST(SearchPeriods, CentrallySymmetricCurvesHaveAHalfTurnPeriod) {
  EXPECT_EQ(symmetry_period(*make_ellipse(4.0, 2.5)), kPi);
  EXPECT_EQ(symmetry_period(*make_circle(2.0)), kPi);
  EXPECT_EQ(symmetry_period(*make_superellipse(3.0, 2.0, 4.0)), kPi);
  EXPECT_EQ(symmetry_period(*egg()), 0.0);
}

Task rotation_task(std::shared_ptr<const Curve> curve, double degrees,
                   const Vec2& translation = Vec2::Zero()) {
  Task t;
  t.scenario.model.curve = std::move(curve);
  t.goal.rotation = degrees * kDeg;
  t.goal.translation = translation;
  return t;
}

TEST(SearchPeriods, ATaskIsPeriodicWhenItTurnsBeyondThePeriod) {
  const auto ellipse = make_ellipse(4.0, 2.5);
  EXPECT_TRUE(periodic_task(rotation_task(ellipse, 360.0)));
  EXPECT_TRUE(periodic_task(rotation_task(ellipse, -720.0)));
  EXPECT_FALSE(periodic_task(rotation_task(ellipse, 120.0)));
  // Half a turn is the period itself: nothing to repeat; beyond it by the tolerance and more.
  EXPECT_FALSE(periodic_task(rotation_task(ellipse, 180.0)));
  Task just = rotation_task(ellipse, 0.0);
  just.goal.rotation = kPi + 2.0 * just.goal.tolerance;
  EXPECT_TRUE(periodic_task(just));
  just.goal.rotation = kPi + 0.5 * just.goal.tolerance;
  EXPECT_FALSE(periodic_task(just));
  // A displacement, or an object without the symmetry: never.
  EXPECT_FALSE(periodic_task(rotation_task(ellipse, 360.0, Vec2(0.1, 0.0))));
  EXPECT_FALSE(periodic_task(rotation_task(egg(), 360.0)));
}

TEST(SearchPeriods, FileAnglesAreWhatTheScenarioFileWritesBack) {
  for (const double rad : {0.1, 1.0, -2.5, kPi}) {
    const double a = file_angle(rad);
    EXPECT_EQ(a, (a / kDeg) * kDeg) << rad;  // a fixed point: written and read back the same
    EXPECT_NEAR(a, rad, 4e-16 * std::abs(rad));
  }
}

}  // namespace
}  // namespace fingergait::plan::internal
