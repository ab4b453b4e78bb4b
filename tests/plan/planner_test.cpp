// Tests plan/src/planner.cpp: plans found for tasks and checked by independent means (the
// GLPK LP force-closure reference on every row, the kinematic residual, the final rotation,
// the replay from the written YAML), determinism, and a task without a plan.
#include "fingergait/plan/planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/types.h"
#include "fingergait/plan/task.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/simulator.h"
#include "support/plan_checks.h"
#include "support/test_paths.h"

namespace fingergait::plan {
namespace {

std::string task_file(const std::string& name) {
  return (std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios/tasks" / name)
      .lexically_normal()
      .string();
}

// The task with its initial grasp left to the planner.
Task without_initial_grasp(Task task) {
  task.initial_given = false;
  task.scenario.initial.clear();
  return task;
}

// The task with its goal rotation replaced.
Task with_goal(Task task, double degrees) {
  task.goal.rotation = degrees * kDeg;
  return task;
}

// Replays the plan from its YAML and checks it by means the planner does not use
// (support/plan_checks.h): every row's residual below 1e-8, the bound the paper's example
// keeps (issue 25; the planner tightens a plan's rtol where its replay drifts further).
void expect_sound(const Task& task, const PlanResult& r) {
  test_support::expect_sound(task, r, {.max_residual = 1e-8});
}

TEST(Planner, QuarterTurnOfADiskWithThreeFingers) {
  const Task task = load_task(task_file("disk_three_fingers_90.yaml"));
  const PlanResult r = plan(task);
  expect_sound(task, r);
  EXPECT_GE(r.stats.gaits, 2);  // fingers 1 and 2 alone cannot turn it 90°
  EXPECT_GT(r.stats.min_epsilon, 0.05);
}

// Section 7.3's task: the 120° turn of the ellipse with the shipped hand and initial grasp,
// which the shipped scenario does by hand in 9 stages with a smallest ε of 0.0155: the plan
// keeps at least twice that margin in at most as many stages.
TEST(Planner, ThePapersTask) {
  const Task task = load_task(task_file("ellipse_rotate_120.yaml"));
  const PlanResult r = plan(task);
  expect_sound(task, r);
  EXPECT_LE(r.stats.stages, 9);
  EXPECT_GE(r.stats.min_epsilon, 2 * 0.0155);
}

// The paper's task clockwise from the same grasp: with the least joint speed the grasp rolls
// only 12.7° (finger 2's second link meets the object), so the plan needs rolls that
// penalise rolling (rolling_weight > 0).
TEST(Planner, ThePapersTaskClockwise) {
  const Task task = with_goal(load_task(task_file("ellipse_rotate_120.yaml")), -120);
  const PlanResult r = plan(task);
  expect_sound(task, r);
  EXPECT_LE(r.stats.stages, 9);
  EXPECT_GE(r.stats.min_epsilon, 2 * 0.0155);
  bool weighted = false;
  for (const sim::Phase& p : r.scenario.phases)
    if (const auto* roll = std::get_if<sim::RollPhase>(&p)) weighted |= roll->rolling_weight > 0;
  EXPECT_TRUE(weighted);
  EXPECT_EQ(r.stats.slides, 0);  // not allowed by default
}

// The same task with planner.allow_slide (ellipse_slide_minus120.yaml): a finger that the
// plan without slides lifts and moves slides instead, along the ellipse, the other fingers
// holding; the slide rows keep the holders force-closure by the LP (expect_sound) with a
// finite holding force.
TEST(Planner, SlidesWhereAGaitWouldMoveAFinger) {
  const Task task = load_task(task_file("ellipse_slide_minus120.yaml"));
  ASSERT_TRUE(task.planner.allow_slide);
  const PlanResult r = plan(task);
  expect_sound(task, r);
  EXPECT_LE(r.stats.stages, 9);
  EXPECT_GE(r.stats.min_epsilon, 2 * 0.0155);
  int slides = 0, gaits = 0;
  for (const sim::Phase& p : r.scenario.phases) {
    slides += std::holds_alternative<sim::SlidePhase>(p);
    gaits += std::holds_alternative<sim::GaitPhase>(p);
  }
  EXPECT_GE(slides, 1);
  EXPECT_EQ(r.stats.slides, slides);
  EXPECT_EQ(r.stats.gaits, gaits);
  bool said = false;
  for (const StageRecord& st : r.stats.stage_records)
    said |= st.ended_by.find("slide ") != std::string::npos;
  EXPECT_TRUE(said);
}

// The paper's task both ways with the initial grasp left to the planner.
TEST(Planner, ThePapersTaskWithoutAnInitialGrasp) {
  for (const double deg : {120.0, -120.0}) {
    SCOPED_TRACE(deg);
    Task task = with_goal(load_task(task_file("ellipse_rotate_120.yaml")), deg);
    task = without_initial_grasp(task);
    const PlanResult r = plan(task);
    ASSERT_TRUE(r.found) << r.stats.blocked_by;
    expect_sound(task, r);
  }
}

// planner.mu_margin: the paper's task with the initial grasp left to the planner, planned to
// hold at μ / 1.3 everywhere (the paper's own initial grasp needs μ > 0.2311, a margin of
// 1.298 at most, and is refused with a message that says so); the plan, its μ lowered to
// 0.3 / 1.3, replays to the goal.
TEST(Planner, AFrictionMarginIsKeptAndThePlanReplaysAtTheLowerFriction) {
  Task given = load_task(task_file("ellipse_rotate_120.yaml"));
  given.planner.mu_margin = 1.3;
  const PlanResult refused = plan(given);
  EXPECT_FALSE(refused.found);
  EXPECT_NE(
      refused.stats.blocked_by.find("the initial grasp is force-closure only for mu > 0.2311"),
      std::string::npos)
      << refused.stats.blocked_by;
  Task task = given;
  task = without_initial_grasp(task);
  const PlanResult r = plan(task);
  ASSERT_TRUE(r.found) << r.stats.blocked_by;
  expect_sound(task, r);
  EXPECT_GE(task.scenario.model.mu / r.stats.mu_critical, 1.3);
  sim::Scenario lower =
      record::parse_scenario(record::scenario_to_yaml(r.scenario), r.scenario.source);
  lower.model.mu = 0.3 / 1.3;
  const sim::RunResult at_lower = sim::run_scenario(lower);
  ASSERT_FALSE(at_lower.failure) << at_lower.failure->what();
  EXPECT_NEAR(at_lower.final_state.X_WO.theta, task.goal.rotation, task.goal.tolerance);
}

// The paper's task against gravity in the plane (9.81 on a unit mass), each finger pressing
// with at most 70 and every row force-closure at μ / 1.3, the initial grasp left to the
// planner: the same task planned without the limit needs up to 111 at μ / 1.3. The plan
// keeps every row within the limit, at μ and at μ / 1.3, and replays at μ / 1.3 with exit 0.
TEST(Planner, ALoadWithinTheHandsLimitsAtAFrictionMargin) {
  Task task = load_task(task_file("ellipse_rotate_120.yaml"));
  task = without_initial_grasp(task);
  sim::Load gravity;
  gravity.gravity = Vec2(0.0, -9.81);
  gravity.mass = 1.0;
  task.scenario.model.loads = {gravity};
  for (sim::FingerModel& f : task.scenario.model.fingers) f.max_normal_force = 70.0;
  task.planner.mu_margin = 1.3;
  const PlanResult r = plan(task);
  ASSERT_TRUE(r.found) << r.stats.blocked_by;
  expect_sound(task, r);
  sim::Scenario lower =
      record::parse_scenario(record::scenario_to_yaml(r.scenario), r.scenario.source);
  ASSERT_EQ(lower.model.loads.size(), 1u);
  ASSERT_EQ(lower.model.fingers[0].max_normal_force, 70.0);
  const sim::RunResult at_mu = sim::run_scenario(lower);
  lower.model.mu = 0.3 / 1.3;
  const sim::RunResult at_lower = sim::run_scenario(lower);
  ASSERT_FALSE(at_lower.failure) << at_lower.failure->what();
  for (const sim::RunResult* run : {&at_mu, &at_lower})
    for (const sim::TrajectoryRow& row : run->trajectory.rows) {
      ASSERT_TRUE(row.grip_force) << "t = " << row.t;
      EXPECT_LE(*row.grip_force, 70.0) << "t = " << row.t;
      EXPECT_FALSE(row.past_limit) << "t = " << row.t;
    }
}

// Four fingers turn the paper's ellipse a full turn (section 7.3's hand and initial grasp
// with a fourth finger opposite the third).
TEST(Planner, AFullTurnOfTheEllipseWithFourFingers) {
  const Task task = load_task(task_file("ellipse_four_fingers_360.yaml"));
  const PlanResult r = plan(task);
  expect_sound(task, r);
  EXPECT_GE(r.stats.gaits, 4);
}

// The ellipse a full turn by three fingers (a hand of three equal fingers 120° apart, μ = 0.4,
// the initial grasp chosen).
TEST(Planner, AFullTurnOfTheEllipseWithThreeFingers) {
  const Task task = load_task(task_file("ellipse_three_fingers_360.yaml"));
  ASSERT_EQ(task.scenario.model.fingers.size(), 3u);
  const PlanResult r = plan(task);
  expect_sound(task, r);
  EXPECT_GE(r.stats.gaits, 4);
}

// The disk at μ = 0.2, where two fingers hold it alone only within 22.6° of antipodal: four
// fingers, the initial grasp chosen.
TEST(Planner, TheDiskWithLittleFriction) {
  const Task task = load_task(task_file("disk_four_fingers_90.yaml"));
  ASSERT_EQ(task.scenario.model.mu, 0.2);
  const PlanResult r = plan(task);
  expect_sound(task, r);
  EXPECT_GE(r.stats.gaits, 2);
}

// Two full turns of centrally symmetric objects: the plan closes a half-turn period (back
// to a grasp it passed, turned by π: the same contacts in the world, the same joints) and
// repeats it, the gaits' contacts moved by π each time. The repeated phases are checked
// here by their structure, and the whole plan by its replay like every other.
void expect_periodic(const PlanResult& r) {
  const std::vector<sim::Phase>& ph = r.scenario.phases;
  // Some period P and start k0 with phase k + P the same as phase k (a gait's u moved by π)
  // over at least one whole period.
  bool found = false;
  for (std::size_t period = 2; period <= ph.size() / 2 && !found; ++period) {
    for (std::size_t k0 = 0; k0 + 2 * period <= ph.size() && !found; ++k0) {
      bool same = true;
      for (std::size_t k = k0; k < k0 + period && same; ++k) {
        const sim::Phase& a = ph[k];
        const sim::Phase& b = ph[k + period];
        if (a.index() != b.index()) {
          same = false;
        } else if (const auto* ra = std::get_if<sim::RollPhase>(&a)) {
          same = ra->rotation == std::get<sim::RollPhase>(b).rotation &&
                 ra->rolling_weight == std::get<sim::RollPhase>(b).rolling_weight;
        } else if (const auto* ga = std::get_if<sim::GaitPhase>(&a)) {
          const auto& gb = std::get<sim::GaitPhase>(b);
          same = ga->finger == gb.finger && ga->target.u.has_value() == gb.target.u.has_value();
          if (same && ga->target.u)
            same = std::abs(std::remainder(*gb.target.u - *ga->target.u - kPi, 2 * kPi)) < 1e-12;
        } else if (const auto* sa = std::get_if<sim::SlidePhase>(&a)) {
          const auto& sb = std::get<sim::SlidePhase>(b);
          same = sa->finger == sb.finger &&
                 std::abs(std::remainder(sb.u - sa->u - kPi, 2 * kPi)) < 1e-12;
        }
      }
      found = same;
    }
  }
  EXPECT_TRUE(found) << "no repeated period in the plan's " << ph.size() << " phases";
}

TEST(Planner, TwoFullTurnsRepeatAPeriod) {
  for (const char* file : {"ellipse_four_fingers_360.yaml", "disk_three_fingers_90.yaml"}) {
    SCOPED_TRACE(file);
    const Task task = with_goal(load_task(task_file(file)), 720);
    const PlanResult r = plan(task);
    expect_sound(task, r);
    expect_periodic(r);
  }
}

// The four-finger ellipse turned twice with planner.allow_slide: the period holds slides
// (their u moved by π in each copy, like the gaits'), and the copies replay to the goal, the
// last roll taking up the rounding error a slide carries over into a copy (planner.h).
TEST(Planner, AFullTurnTwiceWithSlidesInThePeriod) {
  Task task = with_goal(load_task(task_file("ellipse_four_fingers_360.yaml")), 720);
  task.planner.allow_slide = true;
  const PlanResult r = plan(task);
  expect_sound(task, r);
  expect_periodic(r);
  EXPECT_GE(r.stats.slides, 2);
}

// The superellipse |x/3|^4 + |y/2|^4 = 1 held by four fingers at its sides, a quarter turn at
// the two ends of the range of friction, mu = 0.2 and 1.
TEST(Planner, AQuarterTurnOfASuperellipseWithLittleAndMuchFriction) {
  const Task base = load_task(task_file("superellipse_four_fingers_90.yaml"));
  for (const double mu : {0.2, 1.0}) {
    SCOPED_TRACE(mu);
    Task task = base;
    task.scenario.model.mu = mu;
    expect_sound(task, plan(task));
  }
}

// A convex shape from a points file (an egg), the initial grasp chosen, at mu = 0.5 (the
// task's) and at the two ends of the range of friction, 0.2 and 1.
TEST(Planner, AShapeFromAPointsFileWithTheInitialGraspChosen) {
  const Task base = load_task(task_file("egg_points_120.yaml"));
  ASSERT_FALSE(base.initial_given);
  for (const double mu : {0.5, 0.2, 1.0}) {
    SCOPED_TRACE(mu);
    Task task = base;
    task.scenario.model.mu = mu;
    const PlanResult r = plan(task);
    ASSERT_TRUE(r.found) << r.stats.blocked_by;
    expect_sound(task, r);
  }
}

// The disk with three fingers a full turn, and a quarter turn with mu = 1.
TEST(Planner, TheDiskAFullTurnAndWithMuchFriction) {
  const Task base = load_task(task_file("disk_three_fingers_90.yaml"));
  expect_sound(with_goal(base, 360), plan(with_goal(base, 360)));
  Task grippy = base;
  grippy.scenario.model.mu = 1.0;
  expect_sound(grippy, plan(grippy));
}

TEST(Planner, ClockwiseTurns) {
  const Task base = load_task(task_file("disk_three_fingers_90.yaml"));
  for (const double deg : {-90.0, -360.0}) {
    SCOPED_TRACE(deg);
    const Task task = with_goal(base, deg);
    expect_sound(task, plan(task));
  }
}

// Without initial.fingers the planner chooses the initial grasp; the plan writes it out.
TEST(Planner, ChoosesTheInitialGraspWhenTheTaskLeavesItOut) {
  Task task = load_task(task_file("disk_three_fingers_90.yaml"));
  task = without_initial_grasp(task);
  const PlanResult r = plan(task);
  ASSERT_TRUE(r.found) << r.stats.blocked_by;
  ASSERT_EQ(r.scenario.initial.size(), 3u);
  int touching = 0;
  for (const sim::FingerPlacement& p : r.scenario.initial) touching += p.u.has_value();
  EXPECT_GE(touching, 2);  // a pair, the third parked, or all three down
  expect_sound(task, r);
}

// Initial grasps of every finger count, not pairs alone: the four-finger disk turned 720°,
// which stalled near 100° from every pair's grasp, plans with the defaults.
TEST(Planner, ChoosesAGraspOfEveryFingerWhereThePairsStall) {
  const Task task = load_task(task_file("disk_four_fingers_720.yaml"));
  ASSERT_FALSE(task.initial_given);
  const PlanResult r = plan(task);
  ASSERT_TRUE(r.found) << r.stats.blocked_by;
  int touching = 0;
  for (const sim::FingerPlacement& p : r.scenario.initial) touching += p.u.has_value();
  EXPECT_EQ(touching, 4);
  expect_sound(task, r);
}

TEST(Planner, SameTaskSamePlan) {
  const Task task = load_task(task_file("disk_three_fingers_90.yaml"));
  const PlanResult a = plan(task), b = plan(task);
  EXPECT_EQ(record::scenario_to_yaml(a.scenario), record::scenario_to_yaml(b.scenario));
  EXPECT_EQ(a.stats.simulated_rows, b.stats.simulated_rows);
  EXPECT_EQ(a.stats.look_ahead_steps, b.stats.look_ahead_steps);
}

TEST(Planner, AMarginFloorIsKept) {
  Task task = load_task(task_file("disk_three_fingers_90.yaml"));
  task.planner.min_epsilon = 0.2;
  const PlanResult r = plan(task);
  if (r.found) {
    expect_sound(task, r);
  } else {
    EXPECT_FALSE(r.stats.blocked_by.empty());
  }
  for (const StageRecord& s : r.stats.stage_records) EXPECT_GE(s.min_epsilon, 0.2);
}

TEST(Planner, AGraspThatDoesNotHoldHasNoPlan) {
  // μ = 0.05 on the ellipse: the paper's initial grasp is not force-closure.
  Task task = load_task(task_file("ellipse_rotate_120.yaml"));
  task.scenario.model.mu = 0.05;
  const PlanResult r = plan(task);
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.stats.blocked_by.find("is not force-closure with mu = 0.05"), std::string::npos)
      << r.stats.blocked_by;
  // The partial plan is a scenario that loads.
  ASSERT_FALSE(r.scenario.phases.empty());
  EXPECT_NO_THROW(record::parse_scenario(record::scenario_to_yaml(r.scenario), "partial.yaml"));
}

// Rolls turn the object about its origin: a goal that also displaces it has no plan (and
// never a plan that ignores the displacement).
// A goal translation goes along with the rotation: the disk turned a quarter turn and moved
// by (0.4, -0.3), and the paper's ellipse turned 120° and moved by (0.3, 0.2).
TEST(Planner, AGoalTranslationIsReachedWithTheRotation) {
  for (const char* file : {"disk_three_fingers_90.yaml", "ellipse_rotate_120.yaml"}) {
    SCOPED_TRACE(file);
    Task task = load_task(task_file(file));
    task.goal.translation =
        std::string(file).starts_with("disk") ? Vec2(0.4, -0.3) : Vec2(0.3, 0.2);
    const PlanResult r = plan(task);
    expect_sound(task, r);
    const sim::RunResult run = sim::run_scenario(
        record::parse_scenario(record::scenario_to_yaml(r.scenario), "plan.yaml"));
    // In proportion to the rotation done, to rounding.
    const Vec2 moved = run.final_state.X_WO.p - task.scenario.initial_pose.p;
    const double turned = run.final_state.X_WO.theta - task.scenario.initial_pose.theta;
    EXPECT_LT((moved - task.goal.translation * (turned / task.goal.rotation)).norm(), 1e-12);
  }
}

// A pure translation is planned as a turn is: rolls along the line, every roll's rotation 0.
// The disk moved by (0.5, 0.3) (one roll's reach), and ellipse_translate.yaml: the paper's
// ellipse moved by (-2.5, -1), beyond the reach of one roll of its hand (roll, re-grasp, roll
// again).
TEST(Planner, APureTranslation) {
  Task disk = with_goal(load_task(task_file("disk_three_fingers_90.yaml")), 0);
  disk.goal.translation = Vec2(0.5, 0.3);
  for (const Task& task : {disk, load_task(task_file("ellipse_translate.yaml"))}) {
    SCOPED_TRACE(task.scenario.model.curve->spec());
    const Vec2 by = task.goal.translation;
    ASSERT_EQ(task.goal.rotation, 0.0);
    const PlanResult r = plan(task);
    expect_sound(task, r);
    for (const sim::Phase& ph : r.scenario.phases)
      if (const auto* roll = std::get_if<sim::RollPhase>(&ph)) {
        EXPECT_EQ(roll->rotation, 0.0);
        // Along the line: the roll's translation parallel to the goal's.
        EXPECT_NEAR(roll->translation.x() * by.y() - roll->translation.y() * by.x(), 0.0, 1e-15);
        EXPECT_GT(roll->translation.dot(by), 0.0);
      }
    EXPECT_EQ(r.stats.rotation, 0.0);
    EXPECT_LT((r.stats.translation - by).norm(), 1e-6);
  }
  EXPECT_GE(plan(load_task(task_file("ellipse_translate.yaml"))).stats.rolls, 2);
}

// Goal poses: the disk moved by (-0.6, 0.4) as it turns 10° (the translation leads), and
// ellipse_pose.yaml, the paper's ellipse to the pose (-2, 1, 120°) (the rotation leads); the
// translation and the rotation in proportion in every roll.
TEST(Planner, AGoalPose) {
  Task disk = with_goal(load_task(task_file("disk_three_fingers_90.yaml")), 10.0);
  disk.goal.translation = Vec2(-0.6, 0.4);
  const Task ellipse = load_task(task_file("ellipse_pose.yaml"));
  EXPECT_EQ(ellipse.goal.translation, Vec2(-2, 1));
  for (const Task& task : {disk, ellipse}) {
    SCOPED_TRACE(task.scenario.model.curve->spec());
    const PlanResult r = plan(task);
    expect_sound(task, r);
    for (const sim::Phase& ph : r.scenario.phases)
      if (const auto* roll = std::get_if<sim::RollPhase>(&ph)) {
        EXPECT_LT(
            (roll->translation - task.goal.translation * (roll->rotation / task.goal.rotation))
                .norm(),
            1e-12);
      }
  }
}

TEST(Planner, TheBudgetEndsTheSearch) {
  Task task = load_task(task_file("disk_three_fingers_90.yaml"));
  task.planner.budget = 50;
  const PlanResult r = plan(task);
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.stats.blocked_by.find("budget of 50 simulated rows"), std::string::npos)
      << r.stats.blocked_by;
  EXPECT_LT(r.stats.simulated_rows, 2000);
}

TEST(Planner, StopEndsTheSearch) {
  const Task task = load_task(task_file("disk_three_fingers_90.yaml"));
  PlanControl control;
  control.stop = [] { return std::optional<std::string>("interrupted by SIGINT"); };
  const PlanResult r = plan(task, control);
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.stats.blocked_by, "interrupted by SIGINT");
}

}  // namespace
}  // namespace fingergait::plan
