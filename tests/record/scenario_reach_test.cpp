// Tests record/src/scenario_reach.cpp on its own: the distances the pre-flight names (a base's
// distance to the object, in closed form for a circle and an ellipse's vertex, the object
// translated and turned by its initial pose), the reach through a roll's translation, and a
// slide's end contact out of reach.
#include <gtest/gtest.h>

#include <string>

#include "fingergait/core/error.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/record/yaml_fields.h"
#include "scenario_fields.h"
#include "support/minimal_scenario.h"
#include "support/three_fingers_on_ellipse.h"

namespace fingergait::record {
namespace {

// A scenario of `object` with one finger of base `base` (links 3, 2.5, 1.5, tip radius 0.7:
// reach 7.7), the object at `pose`, no initial fingers, read with every base within reach
// required when `within`.
std::string bases_error(const std::string& object, const std::string& base, const std::string& pose,
                        bool within = true) {
  const std::string text = "object: " + object +
                           "\n"
                           "mu: 0.3\n"
                           "hand:\n"
                           "  fingers:\n"
                           "    - base: " +
                           base +
                           "\n"
                           "      links: [3, 2.5, 1.5]\n"
                           "initial:\n"
                           "  pose: " +
                           pose +
                           "\n"
                           "phases:\n"
                           "  - roll: {}\n";
  yaml::ScenarioRead doc;
  doc.fingers_optional = true;
  doc.bases_within_reach = within;
  try {
    yaml::read_document(text, "s.yaml", TextOrigin::file, internal::kScenarioMap, doc);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kBeyond =
    " from the object's nearest point at its initial pose, beyond its reach 7.7 (links 3 + 2.5 "
    "+ 1.5, tip radius 0.7)";

TEST(ScenarioReach, ABasesDistanceToTheObjectIsNamed) {
  // The unit circle and a base at (6, 8): |b| − 1 = 9.
  EXPECT_EQ(bases_error("circle:1", "[6, 8, 0]", "[0, 0, 0]"),
            "s.yaml line 5: hand.fingers[0].base: finger 1 cannot reach the object: its base is 9" +
                kBeyond);
  // The circle at (2, 0): |(4, 8)| − 1 = 7.944.
  EXPECT_EQ(bases_error("circle:1", "[6, 8, 0]", "[2, 0, 0]"),
            "s.yaml line 5: hand.fingers[0].base: finger 1 cannot reach the object: its base is "
            "7.944" +
                kBeyond);
  // At (3, 4): 4 from it, within reach.
  EXPECT_EQ(bases_error("circle:1", "[6, 8, 0]", "[3, 4, 0]"), "");
  // Either side of the reach: 8.71 − 1 = 7.71 beyond it, 8.69 − 1 within.
  EXPECT_NE(bases_error("circle:1", "[8.71, 0, 0]", "[0, 0, 0]").find("its base is 7.71" + kBeyond),
            std::string::npos);
  EXPECT_EQ(bases_error("circle:1", "[8.69, 0, 0]", "[0, 0, 0]"), "");
  // Far bases are a planning task's concern only.
  EXPECT_EQ(bases_error("circle:1", "[60, 80, 0]", "[0, 0, 0]", false), "");
}

TEST(ScenarioReach, TheObjectsTurnIsTakenIntoAccount) {
  // The ellipse 4 × 2.5: a base at (0, 12.5) is 10 above its top vertex (0, 2.5); turned by
  // 90° its vertex (0, 4) is 8.5 below the base.
  EXPECT_NE(
      bases_error("ellipse:4,2.5", "[0, 12.5, 0]", "[0, 0, 0]").find("its base is 10" + kBeyond),
      std::string::npos);
  EXPECT_NE(
      bases_error("ellipse:4,2.5", "[0, 12.5, 0]", "[0, 0, 90]").find("its base is 8.5" + kBeyond),
      std::string::npos);
}

TEST(ScenarioReach, ABaseInsideTheObjectIsRefusedWithItsDepth) {
  EXPECT_EQ(bases_error("circle:2", "[0.5, 0, 0]", "[0, 0, 0]", false),
            "s.yaml line 5: hand.fingers[0].base: finger 1's base lies inside the object at its "
            "initial pose (1.5 from its boundary)");
  // Inside once the object is moved onto it: the base (5, 0), the circle of radius 2 at (4, 0).
  EXPECT_EQ(bases_error("circle:2", "[5, 0, 0]", "[4, 0, 0]", false),
            "s.yaml line 5: hand.fingers[0].base: finger 1's base lies inside the object at its "
            "initial pose (1 from its boundary)");
}

// The minimal scenario (tests/support/minimal_scenario.h): finger 2's base at (9, 0), reach 7
// to its tip's centre; its target u = 0, the ellipse's vertex (4, 0), its tip's centre 0.7
// beyond it.
const std::string& kMinimal = test_support::kMinimalScenario;

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioReach, AGaitsTargetIsCheckedWhereTheRollsTranslationTakesTheObject) {
  const auto after = [](const std::string& translation) {
    return test_support::edited(
        test_support::edited(kMinimal, "{rotation_deg: 24}", "{translation: " + translation + "}"),
        "{finger: 2, u: 0.5, phi3_deg: 170}", "{finger: 2, u: 0, lift: 0}");
  };
  // Moved by (−2, 0) the tip's centre is at (2.7, 0), 6.3 from the base: within reach.
  EXPECT_EQ(error_of(after("[-2, 0]")), "");
  // Moved by (−3, 0) it is at (1.7, 0), 7.3 from the base: beyond it.
  const std::string far = error_of(after("[-3, 0]"));
  EXPECT_EQ(far.rfind("s.yaml line 16: phases[1].gait: finger 2 cannot reach its target u = 0 ", 0),
            0u)
      << far;
  EXPECT_NE(far.find("with the object at (x = -3, y = 0, theta = 0°)"), std::string::npos) << far;
  // Moved up by 3 the vertex is at (4, 3): the tip's centre 5.24 from the base.
  EXPECT_EQ(error_of(after("[0, 3]")), "");
}

TEST(ScenarioReach, ASlidesEndContactMustBeWithinReach) {
  const auto with = [](const std::string& slide) {
    return test_support::three_fingers_on_ellipse("  - slide: " + slide + "\n");
  };
  const std::string line =
      "s.yaml line " + std::to_string(test_support::three_fingers_on_ellipse_phase_line()) + ": ";
  EXPECT_EQ(error_of(with("{finger: 3, u: 0.9}")), "");
  // u = 4: the bottom of the ellipse, behind finger 3's base at (3.5, 6.06).
  EXPECT_EQ(error_of(with("{finger: 3, u: 4}")),
            line +
                "phases[0].slide.u: finger 3 cannot reach the contact at u = 4 where the slide "
                "ends (inverse kinematics has no solution)");
  // A slide that stops at its first event leaves its end to the simulator.
  EXPECT_EQ(error_of(with("{finger: 3, u: 4, until: event}")), "");
}

}  // namespace
}  // namespace fingergait::record
