// Tests record/src/scenario_loader.cpp on its own: the seam through which a document that
// extends a scenario's is read (yaml_fields.h: read_document with scenario_top_fields_for and a
// key of the document's own), with its options (initial fingers optional), its pre-flight and
// its messages, and read_document_text's refusals of files that cannot be read. The expected
// keys and words are those scenario_yaml.h and yaml_fields.h document.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "fingergait/core/error.h"
#include "fingergait/record/yaml_fields.h"
#include "support/minimal_scenario.h"

namespace fingergait::record {
namespace {

using yaml::Field;
using yaml::FieldSpec;
using yaml::Loader;

// A document of the test's own: a scenario's top level without phases, and a goal.
struct GoalDoc : yaml::ScenarioRead {
  double goal = 0.0;
};

const yaml::MapSpec<GoalDoc, sim::Scenario>& goal_map() {
  static const std::array<FieldSpec<GoalDoc, sim::Scenario>, yaml::kScenarioTopFieldCount + 1>
      fields = [] {
        std::array<FieldSpec<GoalDoc, sim::Scenario>, yaml::kScenarioTopFieldCount + 1> out{};
        const auto top = yaml::scenario_top_fields_for<GoalDoc>();
        for (std::size_t i = 0; i < top.size(); ++i) out[i] = top[i];
        out.back() = {
            .key = "goal",
            .read = [](const Loader& l, const Field& f, GoalDoc& d) { d.goal = l.degrees(f); },
            .required = true};
        return out;
      }();
  static const yaml::MapSpec<GoalDoc, sim::Scenario> spec{fields};
  return spec;
}

// The minimal scenario's hand and grasp (tests/support/minimal_scenario.h) with a goal.
const std::string kDoc = test_support::minimal_scenario_with("goal: 90\n");

std::string error_of(const std::string& text, bool fingers_optional = false,
                     TextOrigin origin = TextOrigin::file) {
  GoalDoc doc;
  doc.fingers_optional = fingers_optional;
  try {
    yaml::read_document(text, "d.yaml", origin, goal_map(), doc);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioLoader, ADocumentReadsTheScenariosKeysAndItsOwn) {
  GoalDoc doc;
  yaml::read_document(kDoc, "d.yaml", TextOrigin::file, goal_map(), doc);
  EXPECT_EQ(doc.goal, 90.0 * (std::numbers::pi / 180.0));
  EXPECT_EQ(doc.scenario.source, "d.yaml");
  EXPECT_EQ(doc.scenario.model.mu, 0.3);
  ASSERT_EQ(doc.scenario.model.fingers.size(), 2u);
  ASSERT_EQ(doc.scenario.initial.size(), 2u);
  EXPECT_EQ(doc.scenario.initial[0].u, 3.14159);
  EXPECT_TRUE(doc.scenario.phases.empty());
  // The fields of the initial contacts point into the tree, which is gone: cleared.
  EXPECT_TRUE(doc.initial_u.empty());
}

TEST(ScenarioLoader, TheDocumentsKeysAreTheScenariosButPhasesThenItsOwn) {
  EXPECT_EQ(error_of(test_support::edited(kDoc, "goal: 90\n", "goal: 90\nphases: []\n")),
            "d.yaml line 15: phases: unknown key (expected one of: object, mu, hand, load, "
            "initial, integrator, clearance_threshold, curve_tolerance, frames, goal)");
  EXPECT_EQ(error_of(test_support::edited(kDoc, "goal: 90\n", "")),
            "d.yaml line 1: goal: missing (required)");
  EXPECT_EQ(error_of(test_support::edited(kDoc, "goal: 90\n", "goal: ninety\n")),
            "d.yaml line 14: goal: must be a number, got 'ninety'");
  // The scenario's own refusals, at their lines, as in a scenario file.
  EXPECT_EQ(error_of(test_support::edited(kDoc, "mu: 0.3", "mu: 30")),
            "d.yaml line 2: mu: above 10 is not a friction coefficient (a percent? write 0.3 for "
            "30 %), got 30");
}

TEST(ScenarioLoader, InitialFingersMayBeLeftOutWhereTheDocumentAllows) {
  const std::string without =
      test_support::edited(kDoc,
                           "  fingers:\n    - contact: {u: 3.14159, phi3_deg: 0}\n"
                           "    - contact: {u: 0, phi3_deg: 180}\n",
                           "");
  EXPECT_EQ(error_of(without), "d.yaml line 9: initial.fingers: missing (required)");
  EXPECT_EQ(error_of(without, true), "");
  GoalDoc doc;
  doc.fingers_optional = true;
  yaml::read_document(without, "d.yaml", TextOrigin::file, goal_map(), doc);
  EXPECT_TRUE(doc.scenario.initial.empty());
  // Given, they are checked as a scenario's are.
  EXPECT_NE(
      error_of(test_support::edited(kDoc, "{u: 0, phi3_deg: 180}", "{u: 3.14159, phi3_deg: 180}"),
               true)
          .find("d.yaml line 13: initial.fingers[1].contact.u: coincides with the contact "
                "of finger 1"),
      std::string::npos);
}

TEST(ScenarioLoader, ThePreFlightRunsOnTheDocument) {
  EXPECT_EQ(
      error_of(test_support::edited(kDoc, "{u: 3.14159, phi3_deg: 0}", "{u: 0.25, phi3_deg: 0}")),
      "d.yaml line 12: initial.fingers[0].contact.u: finger 1 cannot reach the contact "
      "at u = 0.25 with link 3 at 0° and elbow 1 (inverse kinematics has no solution)");
  // From a mapping the same words, by key path alone.
  EXPECT_EQ(
      error_of(test_support::edited(kDoc, "{u: 3.14159, phi3_deg: 0}", "{u: 0.25, phi3_deg: 0}"),
               false, TextOrigin::mapping),
      "d.yaml: initial.fingers[0].contact.u: finger 1 cannot reach the contact "
      "at u = 0.25 with link 3 at 0° and elbow 1 (inverse kinematics has no solution)");
  EXPECT_EQ(error_of(kDoc + "---\n"),
            "d.yaml line 15: (document): a second YAML document is not allowed");
}

TEST(ScenarioLoader, DocumentTextIsReadOrRefusedNamingTheFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("fingergait_loader_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string missing = (dir / "none.yaml").string();
  try {
    yaml::read_document_text(missing, "task");
    ADD_FAILURE() << "a missing file was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open the task file");
  }
  try {
    yaml::read_document_text(dir.string(), "task");
    ADD_FAILURE() << "a directory was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + ": is a directory, not a task file");
  }
  const std::string text = kDoc + "# \xc3\xa9\n";
  std::ofstream(dir / "d.yaml", std::ios::binary) << text;
  EXPECT_EQ(yaml::read_document_text((dir / "d.yaml").string(), "task"), text);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fingergait::record
