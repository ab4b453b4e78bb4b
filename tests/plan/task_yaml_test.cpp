// Tests the task file (plan/task.h; plan/src/task_yaml.cpp): the goal and the planner's
// settings, their defaults, initial.fingers left out, and the one-line refusal of what is not a
// task, by line or, for text made from a mapping, by key path alone.
#include <gtest/gtest.h>

#include <string>

#include "fingergait/core/error.h"
#include "fingergait/core/types.h"
#include "fingergait/plan/task.h"
#include "fingergait/record/scenario_yaml.h"
#include "support/minimal_scenario.h"

namespace fingergait::plan {
namespace {

// The minimal scenario (tests/support/minimal_scenario.h): two fingers on an ellipse.
const std::string& kMinimal = test_support::kMinimalScenario;

// kMinimal's model and initial grasp with a goal instead of phases.
std::string task_text(const std::string& goal, bool fingers = true) {
  std::string text = kMinimal;
  text = text.substr(0, text.find("phases:"));
  if (!fingers) text = text.substr(0, text.find("  fingers:\n    - contact"));
  return text + goal;
}

std::string task_error(const std::string& text) {
  try {
    parse_task(text, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Task, TextFromAMappingIsPlacedByKeyPathAlone) {
  const auto error = [](const std::string& text) {
    try {
      parse_task(text, "<task>", record::TextOrigin::mapping);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error(task_text("goal: {rotation_deg: 3.14159}\n")),
            "<task>: goal.rotation_deg: rotation_deg is in degrees; 3.14159 looks like radians "
            "(180°?): write the angle in degrees");
  EXPECT_EQ(error(task_text("goal: {}\n")),
            "<task>: goal: gives no motion: give rotation_deg, translation or pose");
  EXPECT_EQ(error(task_text("goal: {rotation_deg: 90}\nplanner: {budget: 0}\n")),
            "<task>: planner.budget: must be from 1 to 1000000000, got 0");
}

TEST(Task, ReadsTheGoalAndThePlannerSettings) {
  const Task t = parse_task(task_text("goal: {rotation_deg: -120, translation: [0.5, 0], "
                                      "tolerance_deg: 0.01}\nplanner: {max_stages: 9, "
                                      "min_epsilon: 0.02, seed: 7, budget: 5000}\n"),
                            "t.yaml");
  EXPECT_TRUE(t.initial_given);
  EXPECT_EQ(t.scenario.initial.size(), 2u);
  EXPECT_TRUE(t.scenario.phases.empty());
  EXPECT_EQ(t.goal.rotation, -120.0 * (kTwoPi / 360.0));
  EXPECT_EQ(t.goal.translation, Vec2(0.5, 0.0));
  EXPECT_EQ(t.goal.tolerance, 0.01 * (kTwoPi / 360.0));
  EXPECT_EQ(t.planner.max_stages, 9);
  EXPECT_EQ(t.planner.min_epsilon, 0.02);
  EXPECT_EQ(t.planner.seed, 7u);
  EXPECT_EQ(t.planner.budget, 5000);
  // Defaults.
  const Task d = parse_task(task_text("goal: {rotation_deg: 360}\n"), "t.yaml");
  EXPECT_EQ(d.goal.tolerance, 1e-6);  // rad
  EXPECT_EQ(d.planner.budget, 0);     // the search's default, scaled by the goal
  EXPECT_EQ(d.planner.max_stages, PlannerSettings{}.max_stages);
  EXPECT_EQ(d.planner.budget, PlannerSettings{}.budget);
}

TEST(Task, ReadsAPoseOrATranslationAsTheGoal) {
  // kMinimal's object starts at initial.pose [0, 0, 0].
  std::string text = task_text("goal: {pose: [0.5, -0.25, 30], tolerance_position: 1e-5}\n");
  Task t = parse_task(text, "t.yaml");
  EXPECT_EQ(t.goal.rotation, 30.0 * kDeg);
  EXPECT_EQ(t.goal.translation, Vec2(0.5, -0.25));
  EXPECT_EQ(t.goal.position_tolerance, 1e-5);
  // Absolute: from another initial pose, the rotation and translation that reach it.
  text.replace(text.find("pose: [0, 0, 0]"), 15, "pose: [1, 2, 10]");
  t = parse_task(text, "t.yaml");
  EXPECT_DOUBLE_EQ(t.goal.rotation, 20.0 * kDeg);
  EXPECT_EQ(t.goal.translation, Vec2(-0.5, -2.25));
  // A pure translation; the position tolerance is derived where not given.
  t = parse_task(task_text("goal: {translation: [0.5, 0.3]}\n"), "t.yaml");
  EXPECT_EQ(t.goal.rotation, 0.0);
  EXPECT_EQ(t.goal.translation, Vec2(0.5, 0.3));
  EXPECT_FALSE(t.goal.position_tolerance);
  // A pose with a rotation or translation besides; an angle in radians; no tolerance.
  EXPECT_NE(task_error(task_text("goal: {rotation_deg: 10, pose: [0, 0, 10]}\n"))
                .find("goal.pose: is the goal's absolute pose [x, y, theta_deg]: give it, or "
                      "rotation_deg and translation"),
            std::string::npos);
  EXPECT_NE(task_error(task_text("goal: {pose: [1, 0, 3.14159]}\n"))
                .find("goal.pose[2]: theta_deg is in degrees; 3.14159 looks like radians"),
            std::string::npos);
  EXPECT_NE(task_error(task_text("goal: {pose: [0, 0, 0]}\n")).find("goal: asks for no motion"),
            std::string::npos);
  EXPECT_NE(task_error(task_text("goal: {translation: [1, 0], tolerance_position: 0}\n"))
                .find("goal.tolerance_position: must be > 0, got 0"),
            std::string::npos);
}

TEST(Task, InitialFingersMayBeLeftOut) {
  const Task t = parse_task(task_text("goal: {rotation_deg: 90}\n", false), "t.yaml");
  EXPECT_FALSE(t.initial_given);
  EXPECT_TRUE(t.scenario.initial.empty());
}

TEST(Task, RefusesWhatIsNotATask) {
  EXPECT_EQ(task_error(std::string(kMinimal) + "goal: {rotation_deg: 90}\n")
                .rfind("t.yaml line 14: phases: a task has no phases", 0),
            0u);
  EXPECT_EQ(task_error(task_text("")).rfind("t.yaml line 1: goal: missing (required)", 0), 0u);
  EXPECT_NE(task_error(task_text("goal: {}\n"))
                .find("goal: gives no motion: give rotation_deg, translation or pose"),
            std::string::npos);
  EXPECT_NE(task_error(task_text("goal: {rotation_deg: 0, translation: [0, 0]}\n"))
                .find("goal: asks for no motion"),
            std::string::npos);
  // A round angle in radians, refused with a hint; degrees that are not one pass.
  for (const char* radians : {"3.14159", "-2.0943951", "6.2832", "1.5708"})
    EXPECT_NE(task_error(task_text("goal: {rotation_deg: " + std::string(radians) + "}\n"))
                  .find("goal.rotation_deg: rotation_deg is in degrees; " + std::string(radians) +
                        " looks like radians"),
              std::string::npos)
        << radians;
  for (const char* degrees : {"0.001", "1", "3.2", "7", "90", "-360"})
    EXPECT_EQ(task_error(task_text("goal: {rotation_deg: " + std::string(degrees) + "}\n")), "")
        << degrees;
  EXPECT_NE(task_error(task_text("goal: {rotation_deg: 90, tolerance_deg: 0}\n"))
                .find("goal.tolerance_deg: must be > 0, got 0"),
            std::string::npos);
  EXPECT_NE(
      task_error(task_text("goal: {rotation_deg: 90, speed: 2}\n")).find("goal.speed: unknown key"),
      std::string::npos);
  // Every unknown key of a map in the one line.
  EXPECT_NE(task_error(task_text("goal: {rotation_deg: 90, speed: 2, colour: red}\n"))
                .find("goal.speed: unknown key; also unknown: goal.colour (line "),
            std::string::npos);
  EXPECT_NE(task_error(task_text("goal: {rotation_deg: 90}\nplanner: {max_stages: 0}\n"))
                .find("planner.max_stages: must be from 1 to 1000, got 0"),
            std::string::npos);
  EXPECT_NE(task_error(task_text("goal: {rotation_deg: 90}\nplanner: {min_epsilon: -1}\n"))
                .find("planner.min_epsilon: must be ≥ 0, got -1"),
            std::string::npos);
  // A finger that cannot touch the object at all, named with the distances, with or without
  // initial fingers; a base inside the object, in a task or a scenario.
  for (const bool fingers : {true, false}) {
    std::string far = task_text("goal: {rotation_deg: 90}\n", fingers);
    far.replace(far.find("base: [-9, 0, 0]"), 16, "base: [-19, 0, 0]");
    EXPECT_NE(task_error(far).find("hand.fingers[0].base: finger 1 cannot reach the object: its "
                                   "base is 15 from the object's nearest point"),
              std::string::npos)
        << task_error(far);
  }
  std::string inside = task_text("goal: {rotation_deg: 90}\n", false);
  inside.replace(inside.find("base: [-9, 0, 0]"), 16, "base: [-1, 0, 0]");
  EXPECT_NE(task_error(inside).find("finger 1's base lies inside the object at its initial pose"),
            std::string::npos)
      << task_error(inside);
  std::string scenario = kMinimal;
  scenario.replace(scenario.find("base: [-9, 0, 0]"), 16, "base: [-1, 0, 0]");
  try {
    record::parse_scenario(scenario, "s.yaml");
    ADD_FAILURE() << "a base inside the object was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("finger 1's base lies inside the object"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace fingergait::plan
