// Tests record/src/scenario_writer.cpp on its own: degrees_written's choice (the degree value
// that converts back to the stored radians, the shortest of equals), the quoting of strings
// (read back by the YAML parser as the same text), the block and flow layouts byte for byte,
// and the round trip load(to_yaml(s)) == s of scenarios whose values were set in code rather
// than read: loads, the hand's force and torque limits, every integrator setting, numbers with
// 17 significant digits and a slide.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/io.h"
#include "fingergait/record/scenario_yaml.h"
#include "scenario_fields.h"
#include "support/minimal_scenario.h"
#include "support/three_fingers_on_ellipse.h"
#include "yaml_tree.h"

namespace fingergait::record {
namespace {

using namespace fingergait::sim;  // the scenarios the files hold

constexpr double kRad = std::numbers::pi / 180.0;  // the loader's conversion, d · (π/180)

TEST(DegreesWritten, ShortDegreeValuesComeBackAsWritten) {
  for (const double d : {24.0, 0.1, -90.0, 33.3, 1e-6, 359.99, 1e5}) {
    SCOPED_TRACE(d);
    EXPECT_EQ(degrees_written(d * kRad), d);
  }
}

TEST(DegreesWritten, EveryFileAngleConvertsBackExactly) {
  // A file angle is d · (π/180) for some double d; its written value converts back to it
  // bit for bit, and is never longer than d itself.
  std::uint64_t state = 99;
  const auto next = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int k = 0; k < 2000; ++k) {
    const double d = (next() - 0.5) * std::pow(10.0, 8.0 * next() - 3.0);
    const double rad = d * kRad;
    const double w = degrees_written(rad);
    ASSERT_EQ(w * kRad, rad) << format_double(d);
    EXPECT_LE(format_double(w).size(), format_double(d).size()) << format_double(d);
  }
}

TEST(DegreesWritten, AnAngleNoDegreeValueGivesIsWrittenAsTheNearest) {
  // 1 rad, 0.1 rad: the result's conversion is at least as near as its neighbours'.
  for (const double rad : {1.0, 0.1, -2.5, 1e-7}) {
    SCOPED_TRACE(rad);
    const double w = degrees_written(rad);
    const double error = std::abs(w * kRad - rad);
    EXPECT_LE(error, std::abs(std::nextafter(w, 1e300) * kRad - rad));
    EXPECT_LE(error, std::abs(std::nextafter(w, -1e300) * kRad - rad));
    EXPECT_LE(error, 1e-15 * std::abs(rad) * 2.0);
  }
}

TEST(DegreesWritten, ZeroAndNonFiniteValuesPassThrough) {
  EXPECT_EQ(degrees_written(0.0), 0.0);
  EXPECT_TRUE(std::signbit(degrees_written(-0.0)));
  EXPECT_EQ(degrees_written(std::numeric_limits<double>::infinity()),
            std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(degrees_written(std::numeric_limits<double>::quiet_NaN())));
}

TEST(ScenarioWriter, StringsArePlainOnlyWhenYamlReadsThemAsTheSameText) {
  EXPECT_EQ(internal::yaml_string("ellipse:4,2.5"), "ellipse:4,2.5");
  EXPECT_EQ(internal::yaml_string("points:/a/b-c_d.txt"), "points:/a/b-c_d.txt");
  EXPECT_EQ(internal::yaml_string("a b"), "\"a b\"");
  EXPECT_EQ(internal::yaml_string(""), "\"\"");
  EXPECT_EQ(internal::yaml_string("-x"), "\"-x\"");
  EXPECT_EQ(internal::yaml_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
  // Every one read back by the YAML parser as the text it was made from.
  for (const std::string text :
       {"ellipse:4,2.5", "a b", "", "-x", "a\"b\\c", "x: y", "# not a comment", "[1, 2]", "true",
        "~", "t\tab", "points:/odd #dir/c 1.txt", "&anchor", "*alias", "!tag", "'q'",
        "caf\xc3\xa9"}) {
    SCOPED_TRACE(text);
    const yaml::YNode root = internal::parse_tree("k: " + internal::yaml_string(text) + "\n");
    ASSERT_EQ(root.items.size(), 2u);
    EXPECT_EQ(root.items[1].kind, yaml::YNode::Kind::scalar);
    EXPECT_EQ(root.items[1].value, text);
  }
}

TEST(ScenarioWriter, BlockAndFlowLayouts) {
  using internal::WrittenField;
  const std::vector<WrittenField> fields{{"a", "1", false}, {"b", "- x: 1\n  y: 2\n- z\n", true}};
  EXPECT_EQ(internal::block_map(fields), "a: 1\nb:\n  - x: 1\n    y: 2\n  - z\n");
  const std::vector<WrittenField> flow{{"a", "1", false}, {"b", "[2, 3]", false}};
  EXPECT_EQ(internal::flow_map(flow), "{a: 1, b: [2, 3]}");
  EXPECT_EQ(internal::flow_map(std::vector<WrittenField>{}), "{}");
  const std::vector<std::string> items{"a: 1\nb: 2\n", "c: 3\n"};
  EXPECT_EQ(internal::block_list(items), "- a: 1\n  b: 2\n- c: 3\n");
  EXPECT_EQ(internal::list_of({"1", "[2]"}), "[1, [2]]");
  EXPECT_EQ(internal::list_of(std::vector<std::string>{}), "[]");
  EXPECT_EQ(internal::pose(Pose2{Vec2(0.5, -1), 90 * kRad}), "[0.5, -1, 90]");
  EXPECT_EQ(internal::fmt(0.1 + 0.2), "0.30000000000000004");
}

// The minimal valid scenario (tests/support/minimal_scenario.h).
const std::string& kMinimal = test_support::kMinimalScenario;

void expect_same_model(const Model& a, const Model& b) {
  EXPECT_EQ(a.mu, b.mu);
  EXPECT_EQ(a.clearance_threshold, b.clearance_threshold);
  EXPECT_EQ(a.curve_tolerance, b.curve_tolerance);
  const IntegratorSettings &ia = a.integrator, &ib = b.integrator;
  EXPECT_EQ(ia.method, ib.method);
  EXPECT_EQ(ia.rtol, ib.rtol);
  EXPECT_EQ(ia.atol, ib.atol);
  EXPECT_EQ(ia.max_steps, ib.max_steps);
  EXPECT_EQ(ia.min_step, ib.min_step);
  EXPECT_EQ(ia.max_step, ib.max_step);
  EXPECT_EQ(ia.max_error_test_failures, ib.max_error_test_failures);
  EXPECT_EQ(ia.max_convergence_failures, ib.max_convergence_failures);
  EXPECT_EQ(ia.max_nonlinear_iterations, ib.max_nonlinear_iterations);
  ASSERT_EQ(a.loads.size(), b.loads.size());
  for (std::size_t k = 0; k < a.loads.size(); ++k) {
    EXPECT_EQ(a.loads[k].force, b.loads[k].force);
    EXPECT_EQ(a.loads[k].torque, b.loads[k].torque);
    EXPECT_EQ(a.loads[k].gravity, b.loads[k].gravity);
    EXPECT_EQ(a.loads[k].mass, b.loads[k].mass);
  }
  ASSERT_EQ(a.fingers.size(), b.fingers.size());
  for (std::size_t i = 0; i < a.fingers.size(); ++i) {
    EXPECT_EQ(a.fingers[i].X_WB.p, b.fingers[i].X_WB.p);
    EXPECT_EQ(a.fingers[i].X_WB.theta, b.fingers[i].X_WB.theta);
    EXPECT_EQ(a.fingers[i].links, b.fingers[i].links);
    EXPECT_EQ(a.fingers[i].tip_radius, b.fingers[i].tip_radius);
    EXPECT_EQ(a.fingers[i].link_width, b.fingers[i].link_width);
    EXPECT_EQ(a.fingers[i].max_normal_force, b.fingers[i].max_normal_force);
    EXPECT_EQ(a.fingers[i].max_joint_torque, b.fingers[i].max_joint_torque);
    for (std::size_t j = 0; j < 3; ++j) {
      ASSERT_EQ(a.fingers[i].limits[j].has_value(), b.fingers[i].limits[j].has_value());
      if (!a.fingers[i].limits[j]) continue;
      EXPECT_EQ(a.fingers[i].limits[j]->lower, b.fingers[i].limits[j]->lower);
      EXPECT_EQ(a.fingers[i].limits[j]->upper, b.fingers[i].limits[j]->upper);
    }
  }
}

TEST(ScenarioWriter, ValuesSetInCodeReadBackTheSame) {
  Scenario s = parse_scenario(kMinimal, "m.yaml");
  Model& m = s.model;
  m.mu = 0.1 + 0.2;
  m.clearance_threshold = 0.05 / 3.0;
  m.integrator.method = IntegratorSettings::Method::bdf;
  m.integrator.rtol = 1e-9 / 3.0;
  m.integrator.atol = 2e-12 / 7.0;
  m.integrator.max_steps = 123457;
  m.integrator.min_step = 1e-9;
  m.integrator.max_step = 0.125;
  m.integrator.max_error_test_failures = 11;
  m.integrator.max_convergence_failures = 1000;
  m.integrator.max_nonlinear_iterations = 1;
  Load push;
  push.force = Vec2(-5.0 / 3.0, 0.0);
  push.torque = 2.0;
  Load gravity;
  gravity.gravity = Vec2(0.0, -9.81);
  gravity.mass = 1.0 / 3.0;
  m.loads = {push, gravity};
  m.fingers[0].max_normal_force = 70.0;
  m.fingers[1].max_joint_torque = 50.0 / 7.0;
  m.fingers[1].limits[1] = JointLimits{-(1.0 / 3.0) * kRad, 135.0 * kRad};
  // A file angle one ulp of degrees past 24° (the gait after it stays within reach).
  const double degrees = std::nextafter(24.0, 25.0);
  std::get<RollPhase>(s.phases[0]).rotation = degrees * kRad;
  std::get<RollPhase>(s.phases[0]).duration = 1.0 / 3.0;

  const std::string yaml = scenario_to_yaml(s);
  // Only the loads' own keys: no force and torque on the gravity entry, nor gravity on the push.
  EXPECT_NE(yaml.find("load: [{force: [-1.6666666666666667, 0], torque: 2}, "
                      "{gravity: [0, -9.81], mass: 0.3333333333333333}]\n"),
            std::string::npos)
      << yaml;
  // A limit only on the finger that has one.
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t k = 0; (k = yaml.find(what, k)) != std::string::npos; ++k) ++n;
    return n;
  };
  EXPECT_EQ(count("max_normal_force:"), 1u) << yaml;
  EXPECT_EQ(count("max_normal_force: 70\n"), 1u) << yaml;
  EXPECT_EQ(count("max_joint_torque:"), 1u) << yaml;
  EXPECT_NE(yaml.find("max_joint_torque: 7.142857142857143\n"), std::string::npos) << yaml;

  const Scenario back = parse_scenario(yaml, s.source);
  expect_same_model(s.model, back.model);
  const RollPhase& r = std::get<RollPhase>(back.phases[0]);
  EXPECT_EQ(r.rotation, degrees * kRad);
  EXPECT_NE(yaml.find("rotation_deg: 24.000000000000004,"), std::string::npos) << yaml;
  EXPECT_EQ(r.duration, 1.0 / 3.0);
  EXPECT_EQ(scenario_to_yaml(back), yaml);
}

TEST(ScenarioWriter, ASlideReadsBackTheSameWithEveryValueSetInCode) {
  Scenario s = parse_scenario(
      test_support::three_fingers_on_ellipse("  - slide: {finger: 3, u: 0.9}\n"), "slide.yaml");
  SlidePhase& sl = std::get<SlidePhase>(s.phases[0]);
  sl.u = 0.9 + 1e-16 * 3;
  sl.normal_force = 4.0 / 3.0;
  sl.mu_kinetic = 0.2 / 3.0;
  sl.max_holding_force = 12.5;
  sl.motion.duration = 0.7;
  sl.motion.until = RollPhase::Until::event;
  const std::string yaml = scenario_to_yaml(s);
  const Scenario back = parse_scenario(yaml, s.source);
  const SlidePhase& b = std::get<SlidePhase>(back.phases[0]);
  EXPECT_EQ(b.u, sl.u);
  EXPECT_EQ(b.normal_force, sl.normal_force);
  EXPECT_EQ(b.mu_kinetic, sl.mu_kinetic);
  EXPECT_EQ(b.max_holding_force, sl.max_holding_force);
  EXPECT_EQ(b.motion.duration, 0.7);
  EXPECT_EQ(b.motion.until, RollPhase::Until::event);
  // No holding limit is written as null and reads back as none.
  sl.max_holding_force.reset();
  const std::string unlimited = scenario_to_yaml(s);
  EXPECT_NE(unlimited.find("max_holding_force: null}"), std::string::npos) << unlimited;
  EXPECT_FALSE(
      std::get<SlidePhase>(parse_scenario(unlimited, s.source).phases[0]).max_holding_force);
}

}  // namespace
}  // namespace fingergait::record
