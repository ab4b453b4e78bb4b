// Tests plan/src/plan_record.cpp on its own, on results built by hand: the counts of stages
// and phases in words, how far a plan got, its friction margin, plan.json read back by a JSON
// parser (its keys in the documented order, nulls where a value is not finite), and plan.yaml's
// header over the scenario, with the loader's own words where `run` would refuse it.
#include "fingergait/plan/plan_record.h"

#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "fingergait/record/scenario_yaml.h"
#include "support/minimal_scenario.h"

namespace fingergait::plan {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

PlanStats stats(int stages, int rolls, int gaits, int slides = 0) {
  PlanStats st;
  st.stages = stages;
  st.rolls = rolls;
  st.gaits = gaits;
  st.slides = slides;
  return st;
}

TEST(PlanRecord, StageCountsAddUp) {
  EXPECT_EQ(stage_counts(stats(12, 6, 20)), "12 stages (6 rolls, 6 re-grasps of 20 gaits)");
  EXPECT_EQ(stage_counts(stats(1, 1, 0)), "1 stage (1 roll, 0 re-grasps)");
  EXPECT_EQ(stage_counts(stats(2, 1, 1)), "2 stages (1 roll, 1 re-grasp of 1 gait)");
  EXPECT_EQ(stage_counts(stats(3, 1, 1, 1)),
            "3 stages (1 roll, 2 re-grasps of 1 gait and 1 slide)");
  EXPECT_EQ(stage_counts(stats(3, 2, 0, 2)),
            "3 stages (2 rolls, 1 re-grasp of 0 gaits and 2 slides)");
  EXPECT_EQ(stage_counts(stats(0, 0, 0)), "0 stages (0 rolls, 0 re-grasps)");
}

Task task_of(double rotation_deg, const Vec2& translation = Vec2::Zero()) {
  Task t;
  t.goal.rotation = rotation_deg * kDegree;
  t.goal.translation = translation;
  t.scenario.model.mu = 0.3;
  return t;
}

TEST(PlanRecord, ReachedWordsAndFrictionWords) {
  PlanStats st;
  st.rotation = 104.1 * kDegree;
  EXPECT_EQ(reached_words(task_of(120), st), "reached 104.1° of 120°");
  st.translation = Vec2(0.31, 0.18);
  EXPECT_EQ(reached_words(task_of(120, Vec2(0.5, 0.3)), st),
            "reached 104.1° of 120° and a translation of (0.31, 0.18) of (0.5, 0.3)");
  EXPECT_EQ(reached_words(task_of(-90), stats(0, 0, 0)), "reached 0° of -90°");
  // μ 0.3 against a critical 0.211: a margin of 1.4218…, three significant digits.
  st.mu_critical = 0.211;
  EXPECT_EQ(friction_words(task_of(120), st), ", friction margin 1.42 (needs μ ≥ 0.211)");
  st.mu_critical = kInfinity;
  EXPECT_EQ(friction_words(task_of(120), st), "");
}

PlanResult result_of(bool found) {
  PlanResult r;
  r.found = found;
  PlanStats& st = r.stats;
  st = stats(2, 1, 1);
  st.min_epsilon = 0.05;
  st.min_clearance = 0.125;
  st.mu_critical = 0.2;
  st.rotation = 24.0 * kDegree;
  st.translation = Vec2(0.5, -0.25);
  st.expansions = 7;
  st.simulated_rows = 1234;
  st.repeated_rows = 234;
  st.look_ahead_steps = 56;
  st.wall_s = 1.5;
  st.blocked_by = "the budget";
  StageRecord roll{"roll", 1, 1, "end", "12 23", 24.0 * kDegree, 0.05, 0.125};
  StageRecord regrasp{"regrasp", 0, 0, "place 3", "12 13 23", 0.0, 0.06, 0.5};
  st.stage_records = {regrasp, roll};
  return r;
}

TEST(PlanRecord, PlanJsonReadsBackWithTheDocumentedKeys) {
  const Task task = task_of(120, Vec2(1, 2));
  const std::string text = plan_json(task, result_of(true));
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.rfind("{\n  \"found\": true,\n", 0), 0u) << text;  // two-space indents
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  const std::vector<std::string> keys{"found",
                                      "goal_rotation",
                                      "rotation",
                                      "goal_translation",
                                      "translation",
                                      "stages",
                                      "rolls",
                                      "gaits",
                                      "slides",
                                      "min_epsilon",
                                      "min_clearance",
                                      "mu_critical",
                                      "mu_margin",
                                      "expansions",
                                      "simulated_rows",
                                      "repeated_rows",
                                      "look_ahead_steps",
                                      "wall_s",
                                      "blocked_by",
                                      "stage_records"};
  std::vector<std::string> got;
  for (const auto& item : j.items()) got.push_back(item.key());
  EXPECT_EQ(got, keys);
  EXPECT_EQ(j["goal_rotation"].get<double>(), 120.0 * kDegree);
  EXPECT_EQ(j["rotation"].get<double>(), 24.0 * kDegree);
  EXPECT_EQ(j["goal_translation"], nlohmann::ordered_json({1.0, 2.0}));
  EXPECT_EQ(j["translation"], nlohmann::ordered_json({0.5, -0.25}));
  EXPECT_EQ(j["stages"].get<int>(), 2);
  EXPECT_EQ(j["mu_critical"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(j["mu_margin"].get<double>(), 1.5);  // 0.3 / 0.2
  EXPECT_EQ(j["simulated_rows"].get<long>(), 1234);
  EXPECT_EQ(j["repeated_rows"].get<long>(), 234);
  EXPECT_TRUE(j["blocked_by"].is_null());  // found
  ASSERT_EQ(j["stage_records"].size(), 2u);
  const auto& regrasp = j["stage_records"][0];
  EXPECT_EQ(regrasp["kind"], "regrasp");
  EXPECT_EQ(regrasp["phases"], nlohmann::ordered_json({0, 0}));
  EXPECT_EQ(regrasp["ended_by"], "place 3");
  EXPECT_FALSE(regrasp.contains("rotation"));  // rolls only
  const auto& roll = j["stage_records"][1];
  EXPECT_EQ(roll["modes"], "12 23");
  EXPECT_EQ(roll["rotation"].get<double>(), 24.0 * kDegree);
  EXPECT_EQ(roll["min_clearance"].get<double>(), 0.125);

  // Not found: why; a critical μ that is not finite: null, and so its margin.
  PlanResult none = result_of(false);
  none.stats.mu_critical = kInfinity;
  const nlohmann::ordered_json n = nlohmann::ordered_json::parse(plan_json(task, none));
  EXPECT_FALSE(n["found"].get<bool>());
  EXPECT_EQ(n["blocked_by"], "the budget");
  EXPECT_TRUE(n["mu_critical"].is_null());
  EXPECT_TRUE(n["mu_margin"].is_null());
}

// A valid scenario for the plan's body (tests/support/minimal_scenario.h's, its gait left out).
const std::string kScenario =
    test_support::minimal_scenario_with("phases:\n  - roll: {rotation_deg: 24}\n");

TEST(PlanRecord, PlanYamlIsAHeaderOverTheScenario) {
  PlanResult r = result_of(true);
  r.scenario = record::parse_scenario(kScenario, "t.yaml");
  const std::string body = record::scenario_to_yaml(r.scenario);
  EXPECT_EQ(plan_yaml("t.yaml", task_of(120), r),
            "# A plan found by `fingergait plan t.yaml`:\n"
            "# 2 stages (1 roll, 1 re-grasp of 1 gait): the object turned by 24° of 120°; "
            "smallest ε 0.05, smallest clearance 0.125.\n"
            "# `fingergait run` replays it as it is.\n" +
                body);
  // With a goal translation, how far it moved; a partial plan that `run` accepts.
  r.found = false;
  EXPECT_EQ(plan_yaml("t.yaml", task_of(120, Vec2(1, 2)), r),
            "# The best partial plan of `fingergait plan t.yaml` (no plan reached the goal):\n"
            "# 2 stages (1 roll, 1 re-grasp of 1 gait): the object turned by 24° of 120° and "
            "moved by (0.5, -0.25) of (1, 2); smallest ε 0.05, smallest clearance 0.125.\n"
            "# `fingergait run` replays it as it is.\n" +
                body);
  // A partial plan whose replay fails (planner.h: partial_fails) says where and why.
  r.partial_fails = "at t = 0 (force_closure): roll starts without force closure";
  EXPECT_NE(plan_yaml("t.yaml", task_of(120), r)
                .find("\n# `fingergait run` replays it until it fails at t = 0 (force_closure): "
                      "roll starts without force closure\n"),
            std::string::npos);
  r.found = true;  // a plan found replays to its end
  EXPECT_NE(
      plan_yaml("t.yaml", task_of(120), r).find("\n# `fingergait run` replays it as it is.\n"),
      std::string::npos);
}

TEST(PlanRecord, APartialPlanRunWouldRefuseSaysWhyInTheLoadersWords) {
  PlanResult r = result_of(false);
  r.scenario = record::parse_scenario(kScenario, "t.yaml");
  r.scenario.initial[0].u = 0.25;  // out of finger 1's reach
  const std::string yaml = plan_yaml("t.yaml", task_of(120), r);
  EXPECT_NE(yaml.find("\n# `fingergait run` refuses it: initial.fingers[0].contact.u: finger 1 "
                      "cannot reach the contact at u = 0.25 with link 3 at 0° and elbow 1 "
                      "(inverse kinematics has no solution)\n"),
            std::string::npos)
      << yaml;
  EXPECT_EQ(yaml.find("t.yaml line"), std::string::npos);
  // A plan found is not checked again.
  r.found = true;
  EXPECT_EQ(plan_yaml("t.yaml", task_of(120), r).find("refuses"), std::string::npos);
}

}  // namespace
}  // namespace fingergait::plan
