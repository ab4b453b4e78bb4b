// Tests the slide phase of the scenario loader and writer (record/src/scenario_*.cpp): its
// fields and defaults, the write-back round trip, and the one-line refusal of bad slides.
#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "fingergait/core/error.h"
#include "fingergait/record/scenario_yaml.h"
#include "support/three_fingers_on_ellipse.h"

namespace fingergait::record {
namespace {

using namespace fingergait::sim;  // the scenarios and trajectories the files hold

// Three fingers in contact on the ellipse, the third slides (tests/support).
const std::string& slide_text() {
  static const std::string text =
      test_support::three_fingers_on_ellipse("  - slide: {finger: 3, u: 0.9}\n");
  return text;
}

// "s.yaml line L: " for the line of phase entry k.
std::string at(int k) {
  return "s.yaml line " + std::to_string(test_support::three_fingers_on_ellipse_phase_line() + k) +
         ": ";
}

std::string with_slide(const std::string& slide) {
  std::string text = slide_text();
  const std::string from = "{finger: 3, u: 0.9}";
  text.replace(text.find(from), from.size(), slide);
  return text;
}

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioSlide, FieldsAndDefaults) {
  const Scenario d = parse_scenario(slide_text(), "s.yaml");
  const SlidePhase& a = std::get<SlidePhase>(d.phases.at(0));
  EXPECT_EQ(a.finger, 2);
  EXPECT_EQ(a.u, 0.9);
  EXPECT_EQ(a.motion.duration, 1.0);
  EXPECT_EQ(a.normal_force, 1.0);
  EXPECT_EQ(a.mu_kinetic, 0.3);  // the scenario's mu
  EXPECT_EQ(a.motion.rotation, 0.0);
  EXPECT_EQ(a.motion.rolling_weight, 0.0);
  EXPECT_EQ(a.motion.until, RollPhase::Until::end);
  EXPECT_FALSE(a.max_holding_force);

  const Scenario s = parse_scenario(
      with_slide("{finger: 3, u: 1.0, duration: 0.5, normal_force: 2, mu_kinetic: 0.25, "
                 "rotation_deg: 30, center: [0.5, -1], translation: [0.1, 0.2], "
                 "rolling_weight: 0.5, until: event, max_holding_force: 12}"),
      "s.yaml");
  const SlidePhase& b = std::get<SlidePhase>(s.phases.at(0));
  EXPECT_EQ(b.u, 1.0);
  EXPECT_EQ(b.motion.duration, 0.5);
  EXPECT_EQ(b.normal_force, 2.0);
  EXPECT_EQ(b.mu_kinetic, 0.25);
  EXPECT_EQ(b.motion.rotation, 30.0 * kDeg);
  EXPECT_EQ(b.motion.center, Vec2(0.5, -1.0));
  EXPECT_EQ(b.motion.translation, Vec2(0.1, 0.2));
  EXPECT_EQ(b.motion.rolling_weight, 0.5);
  EXPECT_EQ(b.motion.until, RollPhase::Until::event);
  EXPECT_EQ(b.max_holding_force, 12.0);
}

TEST(ScenarioSlide, WrittenBackSlideReadsBackTheSame) {
  for (const std::string slide :
       {"{finger: 3, u: 0.9}",
        "{finger: 3, u: 1.0, duration: 0.5, normal_force: 2, mu_kinetic: 0.25, rotation_deg: 30, "
        "center: [0.5, -1], translation: [0.1, 0.2], rolling_weight: 0.5, until: event, "
        "max_holding_force: 12}"}) {
    const Scenario s = parse_scenario(with_slide(slide), "s.yaml");
    const std::string yaml = scenario_to_yaml(s);
    EXPECT_NE(yaml.find("  - slide: {finger: 3, u: "), std::string::npos) << yaml;
    const Scenario back = parse_scenario(yaml, "s.yaml");
    const SlidePhase& a = std::get<SlidePhase>(s.phases.at(0));
    const SlidePhase& b = std::get<SlidePhase>(back.phases.at(0));
    EXPECT_EQ(a.finger, b.finger);
    EXPECT_EQ(a.u, b.u);
    EXPECT_EQ(a.motion.duration, b.motion.duration);
    EXPECT_EQ(a.normal_force, b.normal_force);
    EXPECT_EQ(a.mu_kinetic, b.mu_kinetic);
    EXPECT_EQ(a.motion.rotation, b.motion.rotation);
    EXPECT_EQ(a.motion.center, b.motion.center);
    EXPECT_EQ(a.motion.translation, b.motion.translation);
    EXPECT_EQ(a.motion.rolling_weight, b.motion.rolling_weight);
    EXPECT_EQ(a.motion.until, b.motion.until);
    EXPECT_EQ(a.max_holding_force, b.max_holding_force);
    EXPECT_EQ(scenario_to_yaml(back), yaml);
  }
}

TEST(ScenarioSlide, BadSlidesAreRefusedNamingTheField) {
  struct Case {
    std::string slide;
    std::string message;
  };
  const Case cases[] = {
      {"{u: 0.9}", at(0) + "phases[0].slide.finger: missing (required)"},
      {"{finger: 3}", at(0) + "phases[0].slide.u: missing (required)"},
      {"{finger: 4, u: 0.9}", at(0) + "phases[0].slide.finger: must be from 1 to 3, got 4"},
      {"{finger: 0, u: 0.9}", at(0) + "phases[0].slide.finger: must be from 1 to 3, got 0"},
      {"{finger: 3, u: 90}",
       at(0) + "phases[0].slide.u: must be within [-2π, 2π]: u is in radians (the object "
               "parameter), got 90"},
      {"{finger: 3, u: 0.9, duration: 0}", at(0) + "phases[0].slide.duration: must be > 0, got 0"},
      {"{finger: 3, u: 0.9, normal_force: -1}",
       at(0) + "phases[0].slide.normal_force: must be ≥ 0, got -1"},
      {"{finger: 3, u: 0.9, mu_kinetic: -0.1}",
       at(0) + "phases[0].slide.mu_kinetic: must be ≥ 0, got -0.1"},
      {"{finger: 3, u: 0.9, mu_kinetic: 25}",
       at(0) + "phases[0].slide.mu_kinetic: above 10 is not a friction coefficient (a "
               "percent? write 0.3 for 30 %), got 25"},
      {"{finger: 3, u: 0.9, max_holding_force: 0}",
       at(0) + "phases[0].slide.max_holding_force: must be > 0, got 0"},
      {"{finger: 3, u: 0.9, until: later}",
       at(0) + "phases[0].slide.until: must be end or event, got 'later'"},
      {"{finger: 3, u: 0.9, rolling_weight: -1}",
       at(0) + "phases[0].slide.rolling_weight: must be ≥ 0, got -1"},
      {"{finger: 3, u: 0.9, speed: 2}",
       at(0) +
           "phases[0].slide.speed: unknown key (expected one of: finger, u, duration, "
           "normal_force, mu_kinetic, rotation_deg, center, translation, rolling_weight, until, "
           "max_holding_force)"},
      {"{finger: 3, u: 4.0}",
       at(0) + "phases[0].slide.u: finger 3 cannot reach the contact at u = 4 where the "
               "slide ends (inverse kinematics has no solution)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.slide);
    EXPECT_EQ(error_of(with_slide(c.slide)), c.message);
  }
}

TEST(ScenarioSlide, SliderAndHoldersMustTouch) {
  // Finger 3 off the object: it cannot slide.
  std::string off = slide_text();
  off.replace(off.find("    - contact: {u: 1.2217304763960306}"),
              std::string("    - contact: {u: 1.2217304763960306}").size(),
              "    - joints_deg: [-60, 130, 80]");
  EXPECT_EQ(error_of(off), at(0) +
                               "phases[0].slide.finger: finger 3 is not in contact where the slide "
                               "starts");
  // Finger 2 lifted and parked first: one holder is left.
  std::string one = slide_text();
  one.replace(one.find("  - slide:"), 0,
              "  - gait: {finger: 2, u: null, joints_deg: [30, 120, 100]}\n");
  EXPECT_EQ(error_of(one),
            at(1) +
                "phases[1].slide.finger: needs at least two other fingers in contact "
                "to hold the object while finger 3 slides, has 1");
  // A slide and a roll in one entry.
  EXPECT_EQ(error_of(with_slide("{finger: 3, u: 0.9}\n    roll: {}")),
            at(0) + "phases[0]: has both roll and slide; give one per phase entry");
}

}  // namespace
}  // namespace fingergait::record
