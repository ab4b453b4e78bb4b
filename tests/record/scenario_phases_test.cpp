// Tests record/src/scenario_phases.cpp on its own: the rule of one kind per phase entry and its
// words (the kinds in their table's order), the finger bound from the hand's size, a slide's
// mu_kinetic from the scenario's mu wherever mu stands in the file, and a slide written with
// its keys in the order scenario_yaml.h documents.
#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "fingergait/core/error.h"
#include "fingergait/record/scenario_yaml.h"
#include "support/three_fingers_on_ellipse.h"

namespace fingergait::record {
namespace {

using namespace fingergait::sim;  // the scenarios the files hold

std::string with_phases(const std::string& phases) {
  return test_support::three_fingers_on_ellipse(phases);
}
std::string at_first_phase() {
  return "s.yaml line " + std::to_string(test_support::three_fingers_on_ellipse_phase_line()) +
         ": ";
}

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioPhases, OneKindPerEntryNamedInTheTablesOrder) {
  EXPECT_EQ(
      error_of(with_phases("  - {}\n")),
      at_first_phase() + "phases[0]: must be one of roll: {...}, gait: {...} or slide: {...}");
  // Two kinds named in the table's order (roll, gait, slide), whatever the file's.
  EXPECT_EQ(error_of(with_phases("  - {slide: {finger: 3, u: 0.9}, gait: {finger: 3, u: 1}}\n")),
            at_first_phase() + "phases[0]: has both gait and slide; give one per phase entry");
  EXPECT_EQ(error_of(with_phases("  - {slide: {finger: 3, u: 0.9}, roll: {}, gait: {finger: 1, "
                                 "u: 1}}\n")),
            at_first_phase() + "phases[0]: has both roll and gait; give one per phase entry");
  EXPECT_EQ(error_of(with_phases("  - {twirl: {}}\n")),
            at_first_phase() + "phases[0].twirl: unknown key (expected one of: roll, gait, slide)");
}

TEST(ScenarioPhases, FingersCountFromOneUpToTheHandsSize) {
  EXPECT_EQ(error_of(with_phases("  - slide: {finger: 4, u: 0.9}\n")),
            at_first_phase() + "phases[0].slide.finger: must be from 1 to 3, got 4");
  EXPECT_EQ(error_of(with_phases("  - gait: {finger: 0, u: null, joints_deg: [0, 0, 0]}\n")),
            at_first_phase() + "phases[0].gait.finger: must be from 1 to 3, got 0");
  const Scenario s = parse_scenario(
      with_phases("  - gait: {finger: 3, u: null, joints_deg: [-60, 130, 80]}\n"), "s.yaml");
  EXPECT_EQ(std::get<GaitPhase>(s.phases[0]).finger, 2);
}

TEST(ScenarioPhases, ASlidesKineticFrictionDefaultsToMuWhereverMuIsGiven) {
  // mu moved to the end of the file, after the phases: still read first.
  std::string text = with_phases("  - slide: {finger: 3, u: 0.9}\n");
  text.erase(text.find("mu: 0.3\n"), 8);
  text += "mu: 0.45\n";
  const Scenario s = parse_scenario(text, "s.yaml");
  EXPECT_EQ(s.model.mu, 0.45);
  EXPECT_EQ(std::get<SlidePhase>(s.phases[0]).mu_kinetic, 0.45);
  EXPECT_EQ(error_of(with_phases("  - slide: {finger: 3, u: 0.9, mu_kinetic: 11}\n")),
            at_first_phase() +
                "phases[0].slide.mu_kinetic: above 10 is not a friction coefficient (a percent? "
                "write 0.3 for 30 %), got 11");
}

TEST(ScenarioPhases, ASlideIsWrittenWithEveryKeyInTheDocumentedOrder) {
  const Scenario s = parse_scenario(with_phases("  - slide: {finger: 3, u: 0.9}\n"), "s.yaml");
  const std::string yaml = scenario_to_yaml(s);
  EXPECT_NE(yaml.find("  - slide: {finger: 3, u: 0.9, duration: 1, normal_force: 1, mu_kinetic: "
                      "0.3, rotation_deg: 0, center: [0, 0], translation: [0, 0], "
                      "rolling_weight: 0, until: end, max_holding_force: null}\n"),
            std::string::npos)
      << yaml;
}

TEST(ScenarioPhases, AParkingGaitIsWrittenWithoutPostureKeys) {
  const Scenario s = parse_scenario(
      with_phases("  - gait: {finger: 3, u: null, joints_deg: [-60, 130, 80], settle: 0.25}\n"),
      "s.yaml");
  const std::string yaml = scenario_to_yaml(s);
  EXPECT_NE(yaml.find("  - gait: {finger: 3, u: null, joints_deg: [-60, 130, 80], duration: 0.5, "
                      "lift: 0.3, settle: 0.25, samples: 30, seed: 1}\n"),
            std::string::npos)
      << yaml;
}

}  // namespace
}  // namespace fingergait::record
