// Tests record/src/scenario_fields.cpp on its own: the tables it holds that the scenario tests
// leave aside: the load entries (either kind, its keys, its refusals), the hand's limits as
// every finger's defaults, the integrator's rule between min_step and max_step and its limits,
// the contact's posture keys, and the top level's keys in the order scenario_yaml.h documents.
#include "scenario_fields.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/record/yaml_fields.h"
#include "support/minimal_scenario.h"

namespace fingergait::record {
namespace {

using namespace fingergait::sim;  // the scenarios the files hold

// The minimal scenario (tests/support/minimal_scenario.h); lines 3 on follow what is
// inserted after "mu: 0.3\n".
const std::string& kMinimal = test_support::kMinimalScenario;

std::string after_mu(const std::string& lines) {
  return test_support::edited(kMinimal, "mu: 0.3\n", "mu: 0.3\n" + lines);
}

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioFields, LoadEntriesOfEitherKind) {
  const Scenario s = parse_scenario(
      after_mu("load:\n  - {force: [1.5, -2], torque: 0.25}\n  - {gravity: [0, -9.81], mass: 2}\n"
               "  - {torque: -1}\n  - {force: [3, 4]}\n"),
      "s.yaml");
  ASSERT_EQ(s.model.loads.size(), 4u);
  EXPECT_EQ(s.model.loads[0].force, Vec2(1.5, -2));
  EXPECT_EQ(s.model.loads[0].torque, 0.25);
  EXPECT_FALSE(s.model.loads[0].gravity);
  ASSERT_TRUE(s.model.loads[1].gravity);
  EXPECT_EQ(*s.model.loads[1].gravity, Vec2(0, -9.81));
  EXPECT_EQ(s.model.loads[1].mass, 2.0);
  EXPECT_EQ(s.model.loads[1].force, Vec2::Zero());
  // Either key of a wrench may be left out: 0.
  EXPECT_EQ(s.model.loads[2].force, Vec2::Zero());
  EXPECT_EQ(s.model.loads[2].torque, -1.0);
  EXPECT_EQ(s.model.loads[3].torque, 0.0);
  // Without a load key there is none.
  EXPECT_TRUE(parse_scenario(kMinimal, "s.yaml").model.loads.empty());
}

TEST(ScenarioFields, BadLoadEntriesAreRefusedNamingTheEntry) {
  const std::string wrench = "must be {force: [fx, fy], torque: t} or {gravity: [gx, gy], mass: m}";
  struct Case {
    std::string load;
    std::string message;
  };
  const Case cases[] = {
      {"load:\n  - {force: [1, 0]}\n  - {}\n", "s.yaml line 5: load[1]: " + wrench},
      {"load:\n  - {force: [1, 0], gravity: [0, -1], mass: 1}\n",
       "s.yaml line 4: load[0]: " + wrench},
      {"load:\n  - {torque: 1, mass: 1}\n", "s.yaml line 4: load[0]: " + wrench},
      {"load:\n  - {gravity: [0, -1]}\n",
       "s.yaml line 4: load[0]: a gravity entry needs both gravity and mass"},
      {"load:\n  - {mass: 1}\n",
       "s.yaml line 4: load[0]: a gravity entry needs both gravity and mass"},
      {"load:\n  - {gravity: [0, -1], mass: 0}\n",
       "s.yaml line 4: load[0].mass: must be > 0, got 0"},
      {"load:\n  - {force: [1]}\n",
       "s.yaml line 4: load[0].force: must be a list of 2 numbers, got 1"},
      {"load:\n  - {weight: 1}\n",
       "s.yaml line 4: load[0].weight: unknown key (expected one of: force, torque, gravity, "
       "mass)"},
      {"load: {force: [1, 0]}\n", "s.yaml line 3: load: must be a list, got a map"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.load);
    EXPECT_EQ(error_of(after_mu(c.load)), c.message);
  }
}

TEST(ScenarioFields, TheHandsLimitsAreEveryFingersDefaults) {
  const Scenario s = parse_scenario(
      test_support::edited(
          test_support::edited(kMinimal, "hand:\n",
                               "hand:\n  max_normal_force: 70\n  max_joint_torque: 50\n"),
          "    - base: [9, 0, 180]\n      links: [3, 2.5, 1.5]\n",
          "    - base: [9, 0, 180]\n      links: [3, 2.5, 1.5]\n      max_normal_force: 12\n"),
      "s.yaml");
  EXPECT_EQ(s.model.fingers[0].max_normal_force, 70.0);
  EXPECT_EQ(s.model.fingers[0].max_joint_torque, 50.0);
  EXPECT_EQ(s.model.fingers[1].max_normal_force, 12.0);  // its own
  EXPECT_EQ(s.model.fingers[1].max_joint_torque, 50.0);
  // Without them, no limit.
  const Scenario none = parse_scenario(kMinimal, "s.yaml");
  EXPECT_FALSE(none.model.fingers[0].max_normal_force);
  EXPECT_FALSE(none.model.fingers[1].max_joint_torque);
  EXPECT_EQ(error_of(test_support::edited(kMinimal, "hand:\n", "hand:\n  max_joint_torque: 0\n")),
            "s.yaml line 4: hand.max_joint_torque: must be > 0, got 0");
}

TEST(ScenarioFields, TheIntegratorsStepBoundsAndLimits) {
  EXPECT_EQ(error_of(after_mu("integrator: {min_step: 0.2, max_step: 0.1}\n")),
            "s.yaml line 3: integrator.min_step: must not exceed max_step (0.1), got 0.2");
  // max_step 0 is no bound; equal bounds are allowed.
  const Scenario free = parse_scenario(after_mu("integrator: {min_step: 0.2}\n"), "s.yaml");
  EXPECT_EQ(free.model.integrator.min_step, 0.2);
  EXPECT_EQ(free.model.integrator.max_step, 0.0);
  const Scenario equal =
      parse_scenario(after_mu("integrator: {min_step: 0.1, max_step: 0.1}\n"), "s.yaml");
  EXPECT_EQ(equal.model.integrator.min_step, equal.model.integrator.max_step);
  const Scenario limits = parse_scenario(
      after_mu("integrator: {max_error_test_failures: 1, max_convergence_failures: 1000, "
               "max_nonlinear_iterations: 42}\n"),
      "s.yaml");
  EXPECT_EQ(limits.model.integrator.max_error_test_failures, 1);
  EXPECT_EQ(limits.model.integrator.max_convergence_failures, 1000);
  EXPECT_EQ(limits.model.integrator.max_nonlinear_iterations, 42);
  for (const char* key :
       {"max_error_test_failures", "max_convergence_failures", "max_nonlinear_iterations"}) {
    for (const char* value : {"0", "1001"}) {
      SCOPED_TRACE(std::string(key) + " " + value);
      EXPECT_EQ(error_of(after_mu(std::string("integrator: {") + key + ": " + value + "}\n")),
                std::string("s.yaml line 3: integrator.") + key + ": must be from 1 to 1000, got " +
                    value);
    }
  }
  EXPECT_EQ(error_of(after_mu("integrator: {max_step: -1}\n")),
            "s.yaml line 3: integrator.max_step: must be ≥ 0, got -1");
}

TEST(ScenarioFields, AnElbowWithoutALinkAngleLeavesTheAngleToTheEngineOnly) {
  const Scenario s = parse_scenario(
      test_support::edited(kMinimal, "{u: 3.14159, phi3_deg: 0}", "{u: 3.14159, elbow: -1}"),
      "s.yaml");
  EXPECT_TRUE(s.initial[0].choose_phi3);
  EXPECT_FALSE(s.initial[0].choose_elbow);
  EXPECT_EQ(s.initial[0].elbow, -1);
  // With a link angle and no elbow, neither is the engine's: the elbow is the default's.
  EXPECT_FALSE(s.initial[1].choose_phi3);
  EXPECT_FALSE(s.initial[1].choose_elbow);
  EXPECT_EQ(s.initial[1].elbow, FingerPlacement{}.elbow);
  const std::string yaml = scenario_to_yaml(s);
  EXPECT_NE(yaml.find("- contact: {u: 3.14159, elbow: -1}\n"), std::string::npos) << yaml;
}

TEST(ScenarioFields, TheTopLevelsKeysInTheDocumentedOrder) {
  const std::vector<std::string> documented{
      "object",          "mu",    "hand", "load", "initial", "integrator", "clearance_threshold",
      "curve_tolerance", "frames"};
  const auto shared = yaml::scenario_top_fields();
  ASSERT_EQ(shared.size(), documented.size());
  for (std::size_t k = 0; k < documented.size(); ++k) EXPECT_EQ(shared[k].key, documented[k]);
  // A scenario's are those and phases.
  ASSERT_EQ(internal::kScenarioMap.fields.size(), documented.size() + 1);
  for (std::size_t k = 0; k < documented.size(); ++k)
    EXPECT_EQ(internal::kScenarioMap.fields[k].key, documented[k]);
  EXPECT_EQ(internal::kScenarioMap.fields.back().key, "phases");
  // Required: object, mu, hand, initial and phases.
  for (const auto& f : internal::kScenarioMap.fields) {
    const bool required = f.key == "object" || f.key == "mu" || f.key == "hand" ||
                          f.key == "initial" || f.key == "phases";
    EXPECT_EQ(f.required, required) << f.key;
  }
}

}  // namespace
}  // namespace fingergait::record
