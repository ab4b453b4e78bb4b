// Tests the scenario loader: values and units, defaults, the write-back round trip, and
// the one-line refusal (file, line, field) of every kind of bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <string>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/hand.h"
#include "support/minimal_scenario.h"
#include "support/test_paths.h"

namespace fingergait::record {
namespace {

using namespace fingergait::sim;  // the scenarios and trajectories the files hold

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// Every field of the scenario format, none left to its default.
const char* const kComplete = R"(# a complete scenario
object: ellipse:4,2.5
mu: 0.3
hand:
  tip_radius: 0.6
  link_width: 0.25
  self_interference: true
  fingers:
    - base: [-6, 0, 90]
      links: [3, 2.5, 1.5]
    - base: [6, 0.5, 180]
      links: [3, 2.5, 1.5]
      tip_radius: 0.7
      joint_limits_deg: [[-180, 90], null, [-45, 135]]
    - base: [3, -3, 45]
      links: [2, 2, 1]
      link_width: 0.1
initial:
  pose: [0.5, -0.25, 30]
  fingers:
    - contact: {u: 3.14159, phi3_deg: -40, elbow: -1}
    - contact: {u: 0, phi3_deg: 180}
    - joints_deg: [-90, 20, -30]
integrator: {method: bdf, rtol: 1e-8, atol: 1e-11, max_steps: 5000}
clearance_threshold: 0.02
curve_tolerance: 0.0005
frames: 12
phases:
  - roll: {rotation_deg: 24, center: [0.5, -0.25], translation: [1, 2], duration: 2.5,
           rolling_weight: 0.1}
  - gait: {finger: 3, u: 4.5, phi3_deg: -80, elbow: -1, duration: 0.75, lift: 0.4,
           samples: 12, seed: 4294967295, via: [[0.5, 4], [-1.25, 3.5]]}
  - gait:
      finger: 1
      u: null
      joints_deg: [0, 90, -90]
      via_joints_deg: [[10, 80, -45], [5, 85, -60]]
      seed: 0
  - roll: {until: event}
)";

// The smallest valid scenario (tests/support/minimal_scenario.h); the bad inputs below are
// edits of it, so its line numbers matter.
const std::string& kMinimal = test_support::kMinimalScenario;

// The message of the InputError that parsing `text` throws ("" if none).
std::string error_of(const std::string& text, const std::string& source = "s.yaml") {
  try {
    parse_scenario(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// kMinimal with the first occurrence of `from` replaced by `to`.
std::string edit(const std::string& from, const std::string& to) {
  std::string text = kMinimal;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// A scratch directory for files, emptied first.
std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("fingergait_scenario_test_" + std::to_string(::getpid())) /
                                    name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// The points of a circle of radius r, counter-clockwise, as a points file.
std::string circle_points(int n, double r) {
  std::string text = "# a circle\n";
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * kPi * i / n;
    text += format_double(r * std::cos(t)) + " " + format_double(r * std::sin(t)) + "\n";
  }
  return text;
}

void expect_same_pose(const Pose2& a, const Pose2& b) {
  EXPECT_EQ(a.p.x(), b.p.x());
  EXPECT_EQ(a.p.y(), b.p.y());
  EXPECT_EQ(a.theta, b.theta);
}

void expect_same_placement(const FingerPlacement& a, const FingerPlacement& b) {
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.phi3, b.phi3);
  EXPECT_EQ(a.elbow, b.elbow);
  EXPECT_EQ(a.choose_phi3, b.choose_phi3);
  EXPECT_EQ(a.choose_elbow, b.choose_elbow);
  EXPECT_EQ(a.joints, b.joints);
}

// Every field equal, bit for bit (doubles compared with ==).
void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.source, b.source);
  ASSERT_TRUE(a.model.curve && b.model.curve);
  EXPECT_EQ(a.model.curve->spec(), b.model.curve->spec());
  EXPECT_EQ(a.model.mu, b.model.mu);
  EXPECT_EQ(a.model.self_interference, b.model.self_interference);
  ASSERT_EQ(a.model.fingers.size(), b.model.fingers.size());
  for (std::size_t i = 0; i < a.model.fingers.size(); ++i) {
    const FingerModel& fa = a.model.fingers[i];
    const FingerModel& fb = b.model.fingers[i];
    expect_same_pose(fa.X_WB, fb.X_WB);
    EXPECT_EQ(fa.links, fb.links);
    EXPECT_EQ(fa.link_width, fb.link_width);
    EXPECT_EQ(fa.tip_radius, fb.tip_radius);
    for (std::size_t j = 0; j < 3; ++j) {
      ASSERT_EQ(fa.limits[j].has_value(), fb.limits[j].has_value());
      if (fa.limits[j]) {
        EXPECT_EQ(fa.limits[j]->lower, fb.limits[j]->lower);
        EXPECT_EQ(fa.limits[j]->upper, fb.limits[j]->upper);
      }
    }
  }
  EXPECT_EQ(a.model.integrator.method, b.model.integrator.method);
  EXPECT_EQ(a.model.integrator.rtol, b.model.integrator.rtol);
  EXPECT_EQ(a.model.integrator.atol, b.model.integrator.atol);
  EXPECT_EQ(a.model.integrator.max_steps, b.model.integrator.max_steps);
  EXPECT_EQ(a.model.clearance_threshold, b.model.clearance_threshold);
  EXPECT_EQ(a.model.curve_tolerance, b.model.curve_tolerance);
  expect_same_pose(a.initial_pose, b.initial_pose);
  ASSERT_EQ(a.initial.size(), b.initial.size());
  for (std::size_t i = 0; i < a.initial.size(); ++i)
    expect_same_placement(a.initial[i], b.initial[i]);
  EXPECT_EQ(a.frames, b.frames);
  ASSERT_EQ(a.phases.size(), b.phases.size());
  for (std::size_t k = 0; k < a.phases.size(); ++k) {
    ASSERT_EQ(a.phases[k].index(), b.phases[k].index()) << "phase " << k;
    if (const auto* ra = std::get_if<RollPhase>(&a.phases[k])) {
      const RollPhase& rb = std::get<RollPhase>(b.phases[k]);
      EXPECT_EQ(ra->rotation, rb.rotation) << "phase " << k;
      EXPECT_EQ(ra->center, rb.center);
      EXPECT_EQ(ra->translation, rb.translation);
      EXPECT_EQ(ra->duration, rb.duration);
      EXPECT_EQ(ra->rolling_weight, rb.rolling_weight);
      EXPECT_EQ(ra->until, rb.until);
    } else {
      const GaitPhase& ga = std::get<GaitPhase>(a.phases[k]);
      const GaitPhase& gb = std::get<GaitPhase>(b.phases[k]);
      EXPECT_EQ(ga.finger, gb.finger);
      expect_same_placement(ga.target, gb.target);
      EXPECT_EQ(ga.duration, gb.duration);
      EXPECT_EQ(ga.lift, gb.lift);
      EXPECT_EQ(ga.samples, gb.samples);
      EXPECT_EQ(ga.via, gb.via);
      EXPECT_EQ(ga.via_joints, gb.via_joints);
      EXPECT_EQ(ga.seed, gb.seed);
    }
  }
}

// Writes s back, reads it again, and checks that nothing changed (and that writing is
// idempotent).
void expect_round_trip(const Scenario& s) {
  const std::string yaml = scenario_to_yaml(s);
  const Scenario again = parse_scenario(yaml, s.source);
  expect_same(s, again);
  EXPECT_EQ(scenario_to_yaml(again), yaml);
}

// hand.self_interference sets every finger's fold limit (model.h): on, ±150° at joints 2 and 3
// within their limits; off, none, so limits past the fold are then accepted.
TEST(Scenario, SelfInterferenceSetsTheFoldLimits) {
  const auto complete = [](const std::string& from, const std::string& to) {
    std::string text = kComplete;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  const Scenario on = parse_scenario(kComplete, "on.yaml");
  for (const FingerModel& f : on.model.fingers) {
    ASSERT_TRUE(f.fold_limit);
    EXPECT_EQ(*f.fold_limit, kFoldLimit);
  }
  // Finger 2's joint 3 limits [−45°, 135°] are within the fold; its joint 2 turns within it.
  EXPECT_EQ(joint_range(on.model.fingers[1], 2)->upper, 135.0 * kDeg);
  EXPECT_EQ(joint_range(on.model.fingers[1], 1)->upper, kFoldLimit);
  const std::string limits = "joint_limits_deg: [[-180, 90], null, [-45, 135]]";
  const std::string folded =
      complete(limits, "joint_limits_deg: [[-180, 90], [160, 200], [-45, 135]]");
  EXPECT_EQ(error_of(folded).rfind("s.yaml line 11: hand.fingers[1]: joint 2's limits [160°, 200°] "
                                   "lie wholly past its fold limit of ±150°",
                                   0),
            0u)
      << error_of(folded);
  const std::string on_text = "self_interference: true";
  const Scenario off = parse_scenario(complete(on_text, "self_interference: false"), "off.yaml");
  for (const FingerModel& f : off.model.fingers) EXPECT_FALSE(f.fold_limit);
  // Limits across the fold, and touching it at a point, are refused too.
  EXPECT_NE(error_of(complete(limits, "joint_limits_deg: [[-180, 90], [120, 260], [-45, 135]]"))
                .find("joint 2's limits [120°, 260°] span its fold at ±180°"),
            std::string::npos);
  EXPECT_NE(error_of(complete(limits, "joint_limits_deg: [[-180, 90], [150, 200], [-45, 135]]"))
                .find("joint 2's limits [150°, 200°] lie wholly past its fold limit"),
            std::string::npos);
  // self_interference is read before the fingers whatever the file's order (the table's):
  // given after them, it still lifts their fold limits.
  std::string after = complete("  self_interference: true\n", "");
  const std::string last = "      link_width: 0.1\n";
  after.insert(after.find(last) + last.size(), "  self_interference: false\n");
  const Scenario late = parse_scenario(after, "after.yaml");
  EXPECT_FALSE(late.model.self_interference);
  for (const FingerModel& f : late.model.fingers) EXPECT_FALSE(f.fold_limit);
  // Limits wider than the fold: cut to it, or not without self-interference.
  std::string wide = complete(limits, "joint_limits_deg: [[-180, 90], [-200, 200], [-45, 135]]");
  EXPECT_EQ(joint_range(parse_scenario(wide, "wide.yaml").model.fingers[1], 1)->lower, -kFoldLimit);
  wide.replace(wide.find(on_text), on_text.size(), "self_interference: false");
  const Scenario free = parse_scenario(wide, "free.yaml");
  EXPECT_EQ(joint_range(free.model.fingers[1], 1)->lower, -200.0 * kDeg);
  expect_round_trip(free);
}

TEST(Scenario, CompleteScenarioIsReadWithAnglesInRadians) {
  const Scenario s = parse_scenario(kComplete, "complete.yaml");
  EXPECT_EQ(s.source, "complete.yaml");
  EXPECT_EQ(s.model.curve->spec(), "ellipse:4,2.5");
  EXPECT_NEAR(s.model.curve->point(0.0).x(), 4.0, 1e-15);
  EXPECT_EQ(s.model.mu, 0.3);
  EXPECT_TRUE(s.model.self_interference);

  ASSERT_EQ(s.model.fingers.size(), 3u);
  const FingerModel& f1 = s.model.fingers[0];
  EXPECT_EQ(f1.X_WB.p, Vec2(-6, 0));
  EXPECT_DOUBLE_EQ(f1.X_WB.theta, kPi / 2);
  EXPECT_EQ(f1.X_WB.theta, 90 * kDeg);
  EXPECT_EQ(f1.links, (std::array<double, 3>{3, 2.5, 1.5}));
  EXPECT_EQ(f1.tip_radius, 0.6);  // hand-level values
  EXPECT_EQ(f1.link_width, 0.25);
  for (const auto& limit : f1.limits) EXPECT_FALSE(limit);

  const FingerModel& f2 = s.model.fingers[1];
  EXPECT_EQ(f2.X_WB.p, Vec2(6, 0.5));
  EXPECT_DOUBLE_EQ(f2.X_WB.theta, kPi);
  EXPECT_EQ(f2.tip_radius, 0.7);  // its own
  EXPECT_EQ(f2.link_width, 0.25);
  ASSERT_TRUE(f2.limits[0] && !f2.limits[1] && f2.limits[2]);
  EXPECT_DOUBLE_EQ(f2.limits[0]->lower, -kPi);
  EXPECT_DOUBLE_EQ(f2.limits[0]->upper, kPi / 2);
  EXPECT_DOUBLE_EQ(f2.limits[2]->lower, -kPi / 4);
  EXPECT_DOUBLE_EQ(f2.limits[2]->upper, 3 * kPi / 4);

  const FingerModel& f3 = s.model.fingers[2];
  EXPECT_DOUBLE_EQ(f3.X_WB.theta, kPi / 4);
  EXPECT_EQ(f3.links, (std::array<double, 3>{2, 2, 1}));
  EXPECT_EQ(f3.tip_radius, 0.6);
  EXPECT_EQ(f3.link_width, 0.1);

  EXPECT_EQ(s.initial_pose.p, Vec2(0.5, -0.25));
  EXPECT_DOUBLE_EQ(s.initial_pose.theta, kPi / 6);
  ASSERT_EQ(s.initial.size(), 3u);
  EXPECT_EQ(s.initial[0].u, 3.14159);  // u stays in radians
  EXPECT_EQ(s.initial[0].phi3, -40 * kDeg);
  EXPECT_EQ(s.initial[0].elbow, -1);
  EXPECT_FALSE(s.initial[0].joints);
  EXPECT_EQ(s.initial[1].u, 0.0);
  EXPECT_DOUBLE_EQ(s.initial[1].phi3, kPi);
  EXPECT_EQ(s.initial[1].elbow, 1);
  EXPECT_FALSE(s.initial[2].u);
  ASSERT_TRUE(s.initial[2].joints);
  EXPECT_DOUBLE_EQ((*s.initial[2].joints)[0], -kPi / 2);
  EXPECT_DOUBLE_EQ((*s.initial[2].joints)[1], kPi / 9);
  EXPECT_DOUBLE_EQ((*s.initial[2].joints)[2], -kPi / 6);

  EXPECT_EQ(s.model.integrator.method, IntegratorSettings::Method::bdf);
  EXPECT_EQ(s.model.integrator.rtol, 1e-8);
  EXPECT_EQ(s.model.integrator.atol, 1e-11);
  EXPECT_EQ(s.model.integrator.max_steps, 5000);
  EXPECT_EQ(s.model.clearance_threshold, 0.02);
  EXPECT_EQ(s.model.curve_tolerance, 0.0005);
  EXPECT_EQ(s.frames, 12);

  ASSERT_EQ(s.phases.size(), 4u);
  const auto& roll = std::get<RollPhase>(s.phases[0]);
  EXPECT_DOUBLE_EQ(roll.rotation, 24 * kPi / 180);
  EXPECT_EQ(roll.center, Vec2(0.5, -0.25));
  EXPECT_EQ(roll.translation, Vec2(1, 2));
  EXPECT_EQ(roll.duration, 2.5);
  EXPECT_EQ(roll.rolling_weight, 0.1);
  EXPECT_EQ(roll.until, RollPhase::Until::end);
  const auto& gait = std::get<GaitPhase>(s.phases[1]);
  EXPECT_EQ(gait.finger, 2);  // 1-based in the file
  EXPECT_EQ(gait.target.u, 4.5);
  EXPECT_DOUBLE_EQ(gait.target.phi3, -80 * kPi / 180);
  EXPECT_EQ(gait.target.elbow, -1);
  EXPECT_FALSE(gait.target.joints);
  EXPECT_EQ(gait.duration, 0.75);
  EXPECT_EQ(gait.lift, 0.4);
  EXPECT_EQ(gait.samples, 12);
  EXPECT_EQ(gait.seed, 4294967295u);
  EXPECT_EQ(gait.via, (std::vector<Vec2>{Vec2(0.5, 4), Vec2(-1.25, 3.5)}));  // in O, as given
  EXPECT_TRUE(gait.via_joints.empty());
  const auto& park = std::get<GaitPhase>(s.phases[2]);
  EXPECT_EQ(park.finger, 0);
  EXPECT_FALSE(park.target.u);
  ASSERT_TRUE(park.target.joints);
  EXPECT_EQ((*park.target.joints)[0], 0.0);
  EXPECT_DOUBLE_EQ((*park.target.joints)[1], kPi / 2);
  EXPECT_DOUBLE_EQ((*park.target.joints)[2], -kPi / 2);
  EXPECT_EQ(park.seed, 0u);
  EXPECT_TRUE(park.via.empty());  // waypoints are allowed for parking too
  ASSERT_EQ(park.via_joints.size(), 2u);
  EXPECT_EQ(park.via_joints[0], (std::array<double, 3>{10 * kDeg, 80 * kDeg, -45 * kDeg}));
  EXPECT_EQ(park.via_joints[1], (std::array<double, 3>{5 * kDeg, 85 * kDeg, -60 * kDeg}));
  const auto& still = std::get<RollPhase>(s.phases[3]);
  EXPECT_EQ(still.rotation, RollPhase{}.rotation);
  EXPECT_EQ(still.duration, RollPhase{}.duration);
  EXPECT_EQ(still.until, RollPhase::Until::event);
}

TEST(Scenario, OmittedFieldsTakeTheStructDefaults) {
  const Scenario s = parse_scenario(kMinimal, "minimal.yaml");
  const Model model_defaults;
  const FingerModel finger_defaults;
  const IntegratorSettings integrator_defaults;
  for (const FingerModel& f : s.model.fingers) {
    EXPECT_EQ(f.tip_radius, finger_defaults.tip_radius);
    EXPECT_EQ(f.link_width, finger_defaults.link_width);
    for (const auto& limit : f.limits) EXPECT_FALSE(limit);
  }
  EXPECT_EQ(s.model.integrator.method, integrator_defaults.method);
  EXPECT_EQ(s.model.integrator.rtol, integrator_defaults.rtol);
  EXPECT_EQ(s.model.integrator.atol, integrator_defaults.atol);
  EXPECT_EQ(s.model.integrator.max_steps, integrator_defaults.max_steps);
  EXPECT_EQ(s.model.integrator.min_step, integrator_defaults.min_step);
  EXPECT_EQ(s.model.integrator.max_step, integrator_defaults.max_step);
  EXPECT_EQ(s.model.integrator.max_error_test_failures,
            integrator_defaults.max_error_test_failures);
  EXPECT_EQ(s.model.integrator.max_convergence_failures,
            integrator_defaults.max_convergence_failures);
  EXPECT_EQ(s.model.integrator.max_nonlinear_iterations,
            integrator_defaults.max_nonlinear_iterations);
  EXPECT_EQ(s.model.clearance_threshold, model_defaults.clearance_threshold);
  EXPECT_EQ(s.model.curve_tolerance, model_defaults.curve_tolerance);
  EXPECT_EQ(s.frames, Scenario{}.frames);
  EXPECT_EQ(s.initial[0].elbow, FingerPlacement{}.elbow);
  const auto& roll = std::get<RollPhase>(s.phases[0]);
  EXPECT_EQ(roll.center, RollPhase{}.center);
  EXPECT_EQ(roll.translation, RollPhase{}.translation);
  EXPECT_EQ(roll.duration, RollPhase{}.duration);
  EXPECT_EQ(roll.rolling_weight, RollPhase{}.rolling_weight);
  EXPECT_EQ(roll.until, RollPhase{}.until);
  EXPECT_EQ(s.model.self_interference, model_defaults.self_interference);
  const auto& gait = std::get<GaitPhase>(s.phases[1]);
  EXPECT_EQ(gait.target.elbow, FingerPlacement{}.elbow);
  EXPECT_EQ(gait.duration, GaitPhase{}.duration);
  EXPECT_EQ(gait.lift, GaitPhase{}.lift);
  EXPECT_EQ(gait.samples, GaitPhase{}.samples);
  EXPECT_EQ(gait.seed, GaitPhase{}.seed);
  EXPECT_TRUE(gait.via.empty());
  EXPECT_TRUE(gait.via_joints.empty());

  // Written back in full: the defaults are explicit in the output.
  const std::string yaml = scenario_to_yaml(s);
  EXPECT_NE(yaml.find("integrator: {method: adams, rtol: 1e-10, atol: 1e-12, max_steps: 200000, "
                      "min_step: 0, max_step: 0, max_error_test_failures: 7, "
                      "max_convergence_failures: 10, max_nonlinear_iterations: 3}"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("clearance_threshold: 0.05\n"), std::string::npos);
  EXPECT_NE(yaml.find("frames: 40\n"), std::string::npos);
  EXPECT_NE(yaml.find("tip_radius: 0.7\n"), std::string::npos);
  EXPECT_NE(yaml.find("samples: 30, seed: 1}"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("rolling_weight: 0, until: end}"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("hand:\n  self_interference: true\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("lift: 0.3, settle: 0, samples: 30"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("via"), std::string::npos) << yaml;  // only when there are waypoints
}

TEST(Scenario, WrittenBackScenarioReadsBackTheSame) {
  expect_round_trip(parse_scenario(kComplete, "complete.yaml"));
  expect_round_trip(parse_scenario(kMinimal, "minimal.yaml"));
  // Degrees come back as written.
  const std::string yaml = scenario_to_yaml(parse_scenario(kComplete, "complete.yaml"));
  EXPECT_NE(yaml.find("base: [-6, 0, 90]"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("joint_limits_deg: [[-180, 90], null, [-45, 135]]"), std::string::npos);
  EXPECT_NE(yaml.find("rotation_deg: 24,"), std::string::npos);
  EXPECT_NE(yaml.find("u: null, joints_deg: [0, 90, -90]"), std::string::npos);
  // The new keys: written on every roll and gait, waypoints only where there are some.
  EXPECT_NE(yaml.find("  self_interference: true\n"), std::string::npos);
  EXPECT_NE(yaml.find("samples: 12, seed: 4294967295, via: [[0.5, 4], [-1.25, 3.5]]}"),
            std::string::npos);
  EXPECT_NE(yaml.find("seed: 0, via_joints_deg: [[10, 80, -45], [5, 85, -60]]}"),
            std::string::npos);
  EXPECT_NE(yaml.find("until: event}"), std::string::npos);
  EXPECT_NE(yaml.find("until: end}"), std::string::npos);
}

// The writer's whole text of the complete scenario, byte for byte: the keys in their order,
// block maps and lists, flow maps, and numbers and angles in their shortest forms.
TEST(Scenario, WrittenScenarioIsExactlyTheResolvedText) {
  const char* const kWritten = R"(# fingergait scenario, fully resolved: every default written out.
object: ellipse:4,2.5
mu: 0.3
hand:
  self_interference: true
  fingers:
    - base: [-6, 0, 90]
      links: [3, 2.5, 1.5]
      tip_radius: 0.6
      link_width: 0.25
      joint_limits_deg: [null, null, null]
    - base: [6, 0.5, 180]
      links: [3, 2.5, 1.5]
      tip_radius: 0.7
      link_width: 0.25
      joint_limits_deg: [[-180, 90], null, [-45, 135]]
    - base: [3, -3, 45]
      links: [2, 2, 1]
      tip_radius: 0.6
      link_width: 0.1
      joint_limits_deg: [null, null, null]
initial:
  pose: [0.5, -0.25, 30]
  fingers:
    - contact: {u: 3.14159, phi3_deg: -40, elbow: -1}
    - contact: {u: 0, phi3_deg: 180, elbow: 1}
    - joints_deg: [-90, 20, -30]
integrator: {method: bdf, rtol: 1e-08, atol: 1e-11, max_steps: 5000, min_step: 0, max_step: 0, max_error_test_failures: 7, max_convergence_failures: 10, max_nonlinear_iterations: 3}
clearance_threshold: 0.02
curve_tolerance: 5e-04
frames: 12
phases:
  - roll: {rotation_deg: 24, center: [0.5, -0.25], translation: [1, 2], duration: 2.5, rolling_weight: 0.1, until: end}
  - gait: {finger: 3, u: 4.5, phi3_deg: -80, elbow: -1, duration: 0.75, lift: 0.4, settle: 0, samples: 12, seed: 4294967295, via: [[0.5, 4], [-1.25, 3.5]]}
  - gait: {finger: 1, u: null, joints_deg: [0, 90, -90], duration: 0.5, lift: 0.3, settle: 0, samples: 30, seed: 0, via_joints_deg: [[10, 80, -45], [5, 85, -60]]}
  - roll: {rotation_deg: 0, center: [0, 0], translation: [0, 0], duration: 1, rolling_weight: 0, until: event}
)";
  EXPECT_EQ(scenario_to_yaml(parse_scenario(kComplete, "complete.yaml")), kWritten);
}

TEST(Scenario, WaypointsAndSeedsRoundTripExactly) {
  // Waypoints that are not short decimals, and degree postures that are not whole.
  const std::string text =
      edit("{finger: 2, u: 0.5, phi3_deg: 170}",
           "{finger: 2, u: 0.5, phi3_deg: 170, seed: 123456789,\n"
           "           via: [[0.1, 0.2], [3.3333333333333335, -1e-6], [-1e6, 1e6]]}\n"
           "  - gait: {finger: 2, u: null, joints_deg: [1, 2, 3],\n"
           "           via_joints_deg: [[33.333333333333336, -0.1, 149.99999999999997]]}\n"
           "  - roll: {until: event, rotation_deg: -5}");
  const Scenario s = parse_scenario(text, "via.yaml");
  const auto& gait = std::get<GaitPhase>(s.phases[1]);
  ASSERT_EQ(gait.via.size(), 3u);
  EXPECT_EQ(gait.via[1], Vec2(3.3333333333333335, -1e-6));
  EXPECT_EQ(gait.seed, 123456789u);
  const auto& park = std::get<GaitPhase>(s.phases[2]);
  ASSERT_EQ(park.via_joints.size(), 1u);
  EXPECT_EQ(park.via_joints[0][0], 33.333333333333336 * kDeg);
  expect_round_trip(s);
  // Empty lists are no waypoints.
  const Scenario none = parse_scenario(
      edit("{finger: 2, u: 0.5, phi3_deg: 170}", "{finger: 2, u: 0.5, phi3_deg: 170, via: []}"),
      "none.yaml");
  EXPECT_TRUE(std::get<GaitPhase>(none.phases[1]).via.empty());
  expect_round_trip(none);
}

TEST(Scenario, PostureLeftToTheEngineWhenPhi3IsAbsent) {
  std::string text = kComplete;
  const std::string with = "{u: 3.14159, phi3_deg: -40, elbow: -1}";
  ASSERT_NE(text.find(with), std::string::npos);
  text.replace(text.find(with), with.size(), "{u: 3.14159}");
  const Scenario s = parse_scenario(text, "auto.yaml");
  EXPECT_TRUE(s.initial[0].choose_phi3);
  EXPECT_TRUE(s.initial[0].choose_elbow);
  EXPECT_FALSE(s.initial[1].choose_phi3);
  const std::string yaml = scenario_to_yaml(s);
  EXPECT_NE(yaml.find("- contact: {u: 3.14159}"), std::string::npos) << yaml;
  expect_round_trip(s);
}

TEST(Scenario, AnyDegreeValueRoundTripsExactly) {
  // Deterministic pseudo-random degree values over many magnitudes, as roll rotations.
  std::uint64_t state = 12345;
  auto next = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;  // [0, 1)
  };
  std::string text = kMinimal;
  text.resize(text.find("phases:"));
  text += "phases:\n";
  for (int i = 0; i < 3000; ++i) {
    const double magnitude = std::pow(10.0, -6.0 + 11.0 * next());  // 1e-6 .. 1e5
    const double deg = (next() < 0.5 ? -1.0 : 1.0) * magnitude;
    text += "  - roll: {rotation_deg: " + format_double(deg) + "}\n";
  }
  for (const char* deg : {"0.1", "33.333333333333336", "-0", "359.99999999999994", "1e-300",
                          "1000000", "-1000000", "179.99999999999997"}) {
    text += std::string("  - roll: {rotation_deg: ") + deg + "}\n";
  }
  const Scenario s = parse_scenario(text, "angles.yaml");
  expect_round_trip(s);
  // Short degree values are written back as they were read.
  const std::string yaml = scenario_to_yaml(s);
  for (const char* deg : {"0.1", "-0", "1e-300", "1e+06", "-1e+06"}) {
    EXPECT_NE(yaml.find(std::string("rotation_deg: ") + deg + ","), std::string::npos) << deg;
  }
}

TEST(Scenario, PointsFileIsFoundBesideTheScenario) {
  const std::filesystem::path dir = scratch("points");
  std::filesystem::create_directories(dir / "shapes");
  write(dir / "shapes" / "circle.txt", circle_points(24, 3.0));
  // (Without the gait, whose target on the ellipse finger 2 cannot reach on these circles.)
  std::string text = edit("ellipse:4,2.5", "points:shapes/circle.txt");
  text.erase(text.find("  - gait:"));
  write(dir / "scene.yaml", text);

  const Scenario s = load_scenario((dir / "scene.yaml").string());
  const std::string expected =
      "points:" +
      std::filesystem::absolute(dir / "shapes" / "circle.txt").lexically_normal().string();
  EXPECT_EQ(s.model.curve->spec(), expected);
  EXPECT_NEAR(s.model.curve->point(0.0).norm(), 3.0, 1e-12);
  expect_round_trip(s);

  // A path with characters YAML would misread is quoted on the way out.
  std::filesystem::create_directories(dir / "odd #dir");
  write(dir / "odd #dir" / "c 1.txt", circle_points(24, 2.0));
  std::string odd_text = edit("ellipse:4,2.5", "\"points:odd #dir/c 1.txt\"");
  odd_text.erase(odd_text.find("  - gait:"));
  const Scenario odd = parse_scenario(odd_text, (dir / "scene.yaml").string());
  EXPECT_NEAR(odd.model.curve->point(0.0).norm(), 2.0, 1e-12);
  expect_round_trip(odd);

  // A bad points file is reported with the scenario's line and the file's own.
  write(dir / "shapes" / "clockwise.txt", "0 0\n0 1\n1 1\n1 0\n");
  write(dir / "bad.yaml", edit("ellipse:4,2.5", "points:shapes/clockwise.txt"));
  const std::string bad = (dir / "bad.yaml").string();
  try {
    load_scenario(bad);
    ADD_FAILURE() << "a clockwise points file was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(bad + " line 1: object: ", 0), 0u) << message;
    EXPECT_NE(message.find("clockwise.txt"), std::string::npos) << message;
  }
  std::filesystem::remove_all(dir.parent_path());
}

TEST(Scenario, UnreadableFilesAreRefused) {
  const std::filesystem::path dir = scratch("files");
  const std::string missing = (dir / "missing.yaml").string();
  try {
    load_scenario(missing);
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open the scenario file");
  }
  try {
    load_scenario(dir.string());
    ADD_FAILURE() << "a directory was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos);
  }
  write(dir / "empty.yaml", "");
  try {
    load_scenario((dir / "empty.yaml").string());
    ADD_FAILURE() << "an empty file was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "empty.yaml").string() +
                  " line 1: (document): the file is empty (no YAML document)");
  }
  std::filesystem::remove_all(dir.parent_path());
}

struct BadInput {
  std::string name;
  std::string text;
  int line;
  std::string fragment;  // follows "s.yaml line L: " in the message
};

std::vector<BadInput> bad_inputs() {
  const std::string pose = "  pose: [0, 0, 0]\n";
  const std::string contact1 = "{u: 3.14159, phi3_deg: 0}";
  const std::string contact2 = "    - contact: {u: 0, phi3_deg: 180}";
  const std::string links = "      links: [3, 2.5, 1.5]";
  const std::string gait = "{finger: 2, u: 0.5, phi3_deg: 170}";
  std::string deep = "mu: ";
  for (int i = 0; i < 100; ++i) deep += "[";
  for (int i = 0; i < 100; ++i) deep += "]";
  std::string phases_removed = kMinimal;
  phases_removed.resize(phases_removed.find("phases:"));
  const std::string all_fingers =
      "  fingers:\n    - base: [-9, 0, 0]\n      links: [3, 2.5, 1.5]\n"
      "    - base: [9, 0, 180]\n      links: [3, 2.5, 1.5]\n";
  const std::string no_fingers = edit(all_fingers, "  fingers: []\n");

  return {
      // Files that are not scenarios at all.
      {"empty", "", 1, "(document): the file is empty"},
      {"only comments", "# nothing here\n\n", 1, "(document): the file is empty"},
      {"binary",
       std::string("\x7f"
                   "ELF\x02\x01\x01\0\0\0",
                   10),
       1, "(document): binary data (byte 1)"},
      {"binary later", std::string(kMinimal) + "\xff\xfe\x00", 17, "binary data"},
      {"NUL byte", edit("mu: 0.3", std::string("mu: 0.3\0", 8)), 2, "binary data"},
      {"top-level list", "- 1\n- 2\n", 1, "(document): must be a map, got a list"},
      {"top-level scalar", "hello\n", 1, "(document): must be a map, got 'hello'"},
      {"second document", std::string(kMinimal) + "---\nmu: 1\n", 17,
       "(document): a second YAML document is not allowed"},
      // YAML syntax, anchors, aliases, tags.
      {"unclosed flow list", edit("pose: [0, 0, 0]", "pose: [0, 0, 0"), 11,
       "YAML syntax error: end of sequence flow not found"},
      {"bad indentation", edit("  pose: [0, 0, 0]", " pose: [0, 0, 0]"), 11,
       "initial: YAML syntax error: end of map not found"},
      {"anchor", edit("mu: 0.3", "mu: &m 0.3"), 2, "mu: YAML anchors (&name) are not allowed"},
      {"alias", edit("mu: 0.3", "mu: 0.3\nfrictions: *m"), 3,
       "YAML syntax error: the referenced anchor"},
      {"billion laughs", "a: &a [lol, lol, lol]\nb: &b [*a, *a, *a]\nc: [*b, *b, *b]\n", 1,
       "a: YAML anchors (&name) are not allowed"},
      {"tag", edit("mu: 0.3", "mu: !!float 0.3"), 2, "mu: YAML tags are not allowed"},
      {"deep nesting", edit("mu: 0.3", deep), 2, "nested deeper than 16 levels"},
      {"key not a name", edit("mu: 0.3", "mu: 0.3\n? [a]\n: 1"), 3,
       "(document): keys must be names"},
      // Top level and object.
      {"unknown key", edit("mu: 0.3", "mu: 0.3\nmuu: 1"), 3,
       "muu: unknown key (expected one of: object, mu,"},
      {"duplicated key", edit("mu: 0.3", "mu: 0.3\nmu: 0.4"), 3,
       "mu: duplicated key (first given at line 2)"},
      {"missing mu", edit("mu: 0.3\n", ""), 1, "mu: missing (required)"},
      {"missing object", edit("object: ellipse:4,2.5\n", ""), 1, "object: missing (required)"},
      {"missing phases", phases_removed, 1, "phases: missing (required)"},
      {"mu negative", edit("mu: 0.3", "mu: -1"), 2, "mu: must be > 0, got -1"},
      {"mu zero", edit("mu: 0.3", "mu: 0"), 2, "mu: must be > 0, got 0"},
      {"mu text", edit("mu: 0.3", "mu: abc"), 2, "mu: must be a number, got 'abc'"},
      {"mu quoted", edit("mu: 0.3", "mu: \"0.3\""), 2,
       "mu: must be a number, got the string '0.3'"},
      {"mu empty", edit("mu: 0.3", "mu:"), 2, "mu: must be a number, got nothing (null)"},
      {"mu list", edit("mu: 0.3", "mu: [0.3]"), 2, "mu: must be a number, got a list"},
      {"mu NaN", edit("mu: 0.3", "mu: .nan"), 2, "mu: must be finite"},
      {"mu nan", edit("mu: 0.3", "mu: nan"), 2, "mu: must be finite"},
      {"mu infinity", edit("mu: 0.3", "mu: -.inf"), 2, "mu: must be finite"},
      {"mu overflow", edit("mu: 0.3", "mu: 1e400"), 2, "mu: magnitude above 1e6 is absurd"},
      {"mu absurd", edit("mu: 0.3", "mu: 2e6"), 2, "mu: magnitude above 1e6 is absurd"},
      {"object malformed", edit("ellipse:4,2.5", "ellipse:4"), 1,
       "object: object 'ellipse:4': ellipse needs two numbers"},
      {"object unknown shape", edit("ellipse:4,2.5", "square:1"), 1,
       "object: object 'square:1': unknown shape"},
      {"object negative", edit("ellipse:4,2.5", "circle:-1"), 1,
       "object: object 'circle:-1': R = '-1' must be > 0"},
      {"object map", edit("ellipse:4,2.5", "{ellipse: [4, 2.5]}"), 1,
       "object: must be text, got a map"},
      {"object points missing", edit("ellipse:4,2.5", "points:no_such_shape.txt"), 1,
       "no_such_shape.txt"},
      // Hand.
      {"no fingers", no_fingers, 4, "hand.fingers: needs at least one finger"},
      {"fingers a map", edit(all_fingers, "  fingers: {a: 1}\n"), 4,
       "hand.fingers: must be a list, got a map"},
      {"hand link width", edit("hand:\n", "hand:\n  link_width: -0.1\n"), 4,
       "hand.link_width: must be > 0"},
      {"finger unknown key", edit(links, links + "\n      linkz: 1"), 7,
       "hand.fingers[0].linkz: unknown key"},
      {"finger missing base", edit("    - base: [-9, 0, 0]\n      links", "    - links"), 5,
       "hand.fingers[0].base: missing (required)"},
      {"link negative", edit("[3, 2.5, 1.5]", "[3, -2.5, 1.5]"), 6,
       "hand.fingers[0].links[1]: must be > 0"},
      {"link null", edit("[3, 2.5, 1.5]", "[3, ~, 1.5]"), 6,
       "hand.fingers[0].links[1]: must be a number, got nothing (null)"},
      {"links too few", edit("[3, 2.5, 1.5]", "[3, 2.5]"), 6,
       "hand.fingers[0].links: must be a list of 3 numbers, got 2"},
      {"links a map", edit("[3, 2.5, 1.5]", "{a: 1}"), 6,
       "hand.fingers[0].links: must be a list, got a map"},
      {"base absurd", edit("[-9, 0, 0]", "[-6e7, 0, 0]"), 5,
       "hand.fingers[0].base[0]: magnitude above 1e6"},
      {"tip radius zero", edit(links, links + "\n      tip_radius: 0"), 7,
       "hand.fingers[0].tip_radius: must be > 0"},
      {"joint limits reversed",
       edit(links, links + "\n      joint_limits_deg: [null, [30, 30], null]"), 7,
       "hand.fingers[0].joint_limits_deg[1]: lower limit must be < upper limit, got [30, 30]"},
      {"joint limits count", edit(links, links + "\n      joint_limits_deg: [null, null]"), 7,
       "hand.fingers[0].joint_limits_deg: must be a list of 3 entries"},
      {"second finger duplicated key",
       edit("    - base: [9, 0, 180]", "    - base: [9, 0, 180]\n      base: [1, 1, 1]"), 8,
       "hand.fingers[1].base: duplicated key (first given at line 7)"},
      // Initial state.
      {"missing pose", edit(pose, ""), 9, "initial.pose: missing (required)"},
      {"pose a string", edit("pose: [0, 0, 0]", "pose: origin"), 10,
       "initial.pose: must be a list, got 'origin'"},
      {"too few initial fingers", edit(contact2 + "\n", ""), 11,
       "initial.fingers: has 1 entry but hand.fingers has 2; give one per finger"},
      {"too many initial fingers", edit(contact2, contact2 + "\n    - joints_deg: [0, 0, 0]"), 11,
       "initial.fingers: has 3 entries but hand.fingers has 2"},
      {"contact and joints",
       edit(contact2, "    - {contact: {u: 0, phi3_deg: 180}, joints_deg: [0, 0, 0]}"), 13,
       "initial.fingers[1]: give either contact or joints_deg, not both"},
      {"neither contact nor joints", edit(contact2, "    - {}"), 13,
       "initial.fingers[1]: needs contact"},
      {"elbow zero", edit(contact1, "{u: 3.14159, phi3_deg: 0, elbow: 0}"), 12,
       "initial.fingers[0].contact.elbow: must be 1 or -1, got 0"},
      {"elbow two", edit(contact1, "{u: 3.14159, phi3_deg: 0, elbow: 2}"), 12,
       "initial.fingers[0].contact.elbow: must be 1 or -1, got 2"},
      {"elbow not whole", edit(contact1, "{u: 3.14159, phi3_deg: 0, elbow: 1.0}"), 12,
       "initial.fingers[0].contact.elbow: must be a whole number, got '1.0'"},
      {"contact missing u", edit(contact1, "{phi3_deg: 0}"), 12,
       "initial.fingers[0].contact.u: missing"},
      {"contact duplicated u", edit(contact1, "{u: 3.14159, phi3_deg: 0, u: 1}"), 12,
       "initial.fingers[0].contact.u: duplicated key"},
      {"coinciding contacts", edit("{u: 0, phi3_deg: 180}", "{u: 3.14159, phi3_deg: 180}"), 13,
       "initial.fingers[1].contact.u: coincides with the contact of finger 1"},
      {"joints a string", edit(contact2, "    - joints_deg: [0, zero, 0]"), 13,
       "initial.fingers[1].joints_deg[1]: must be a number, got 'zero'"},
      // Integrator and other settings.
      {"rtol too large", edit("mu: 0.3", "mu: 0.3\nintegrator: {rtol: 0.5}"), 3,
       "integrator.rtol: must be in (0, 0.1], got 0.5"},
      {"atol zero", edit("mu: 0.3", "mu: 0.3\nintegrator: {atol: 0}"), 3,
       "integrator.atol: must be > 0"},
      {"method unknown", edit("mu: 0.3", "mu: 0.3\nintegrator: {method: rk4}"), 3,
       "integrator.method: must be adams or bdf, got 'rk4'"},
      {"max steps zero", edit("mu: 0.3", "mu: 0.3\nintegrator:\n  max_steps: 0"), 4,
       "integrator.max_steps: must be from 1 to 1000000000, got 0"},
      {"integrator a list", edit("mu: 0.3", "mu: 0.3\nintegrator: [adams]"), 3,
       "integrator: must be a map, got a list"},
      {"frames zero", edit("mu: 0.3", "mu: 0.3\nframes: 0"), 3,
       "frames: must be from 1 to 10000, got 0"},
      {"frames too many", edit("mu: 0.3", "mu: 0.3\nframes: 10001"), 3,
       "frames: must be from 1 to 10000"},
      {"frames huge", edit("mu: 0.3", "mu: 0.3\nframes: 99999999999999999999"), 3,
       "frames: must be from 1 to 10000, got 99999999999999999999"},
      {"curve tolerance zero", edit("mu: 0.3", "mu: 0.3\ncurve_tolerance: 0"), 3,
       "curve_tolerance: must be > 0"},
      {"clearance negative", edit("mu: 0.3", "mu: 0.3\nclearance_threshold: -0.01"), 3,
       "clearance_threshold: must be ≥ 0"},
      // Phases.
      {"phases empty",
       edit("phases:\n  - roll: {rotation_deg: 24}\n  - gait: " + gait, "phases: []"), 14,
       "phases: is empty"},
      {"phases a map",
       edit("phases:\n  - roll: {rotation_deg: 24}\n  - gait: " + gait, "phases: {roll: {}}"), 14,
       "phases: must be a list, got a map"},
      {"phase both kinds",
       edit("  - roll: {rotation_deg: 24}", "  - {roll: {}, gait: {finger: 1, u: 1, phi3_deg: 0}}"),
       15, "phases[0]: has both roll and gait"},
      {"phase neither", edit("  - roll: {rotation_deg: 24}", "  - {}"), 15,
       "phases[0]: must be one of roll"},
      {"phase unknown kind", edit("  - roll: {rotation_deg: 24}", "  - hold: {}"), 15,
       "phases[0].hold: unknown key (expected one of: roll, gait, slide)"},
      {"phase a scalar", edit("  - roll: {rotation_deg: 24}", "  - roll"), 15,
       "phases[0]: must be a map, got 'roll'"},
      {"roll duration zero", edit("{rotation_deg: 24}", "{rotation_deg: 24, duration: 0}"), 15,
       "phases[0].roll.duration: must be > 0, got 0"},
      {"roll rotation in radians", edit("{rotation_deg: 24}", "{rotation: 0.4}"), 15,
       "phases[0].roll.rotation: unknown key"},
      {"roll center short", edit("{rotation_deg: 24}", "{center: [1]}"), 15,
       "phases[0].roll.center: must be a list of 2 numbers, got 1"},
      {"roll weight negative", edit("{rotation_deg: 24}", "{rolling_weight: -1}"), 15,
       "phases[0].roll.rolling_weight: must be ≥ 0"},
      {"roll empty value", edit("  - roll: {rotation_deg: 24}", "  - roll:"), 15,
       "phases[0].roll: must be a map, got nothing (null)"},
      {"gait finger too big", edit(gait, "{finger: 3, u: 0.5, phi3_deg: 170}"), 16,
       "phases[1].gait.finger: must be from 1 to 2, got 3"},
      {"gait finger zero", edit(gait, "{finger: 0, u: 0.5, phi3_deg: 170}"), 16,
       "phases[1].gait.finger: must be from 1 to 2, got 0"},
      {"gait finger missing", edit(gait, "{u: 0.5, phi3_deg: 170}"), 16,
       "phases[1].gait.finger: missing"},
      {"gait finger text", edit(gait, "{finger: two, u: 0.5, phi3_deg: 170}"), 16,
       "phases[1].gait.finger: must be a whole number, got 'two'"},
      {"gait lift negative", edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, lift: -0.1}"), 16,
       "phases[1].gait.lift: must be ≥ 0"},
      {"gait samples zero", edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, samples: 0}"), 16,
       "phases[1].gait.samples: must be from 1 to 10000, got 0"},
      {"gait samples too many", edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, samples: 10001}"),
       16, "phases[1].gait.samples: must be from 1 to 10000"},
      {"gait duration negative", edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, duration: -1}"), 16,
       "phases[1].gait.duration: must be > 0"},
      {"gait u and joints", edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, joints_deg: [0, 0, 0]}"),
       16, "phases[1].gait.joints_deg: give either u or joints_deg, not both"},
      {"gait without target", edit(gait, "{finger: 2}"), 16, "phases[1].gait.u: missing"},
      {"gait park with phi3",
       edit(gait, "{finger: 2, u: null, phi3_deg: 3, joints_deg: [0, 0, 0]}"), 16,
       "phases[1].gait.phi3_deg: only with a contact u"},
      {"gait park with elbow", edit(gait, "{finger: 2, u: null, elbow: 1, joints_deg: [0, 0, 0]}"),
       16, "phases[1].gait.elbow: only with a contact u"},
      {"gait u infinite", edit(gait, "{finger: 2, u: .inf, phi3_deg: 170}"), 16,
       "phases[1].gait.u: must be finite"},
      {"gait block map line",
       edit("  - gait: " + gait,
            "  - gait:\n      finger: 2\n      u: 0.5\n      phi3_deg: 1\n      elbow: -2"),
       20, "phases[1].gait.elbow: must be 1 or -1, got -2"},
      // Unit slips: u in degrees, μ in percent.
      {"initial u in degrees", edit(contact1, "{u: 90, phi3_deg: 0}"), 12,
       "initial.fingers[0].contact.u: must be within [-2π, 2π]: u is in radians (the object "
       "parameter), got 90"},
      {"initial u below -2π", edit(contact1, "{u: -6.3, phi3_deg: 0}"), 12,
       "initial.fingers[0].contact.u: must be within [-2π, 2π]: u is in radians (the object "
       "parameter), got -6.3"},
      {"gait u in degrees", edit(gait, "{finger: 2, u: 28.6, phi3_deg: 170}"), 16,
       "phases[1].gait.u: must be within [-2π, 2π]: u is in radians (the object parameter), got "
       "28.6"},
      {"mu a percent", edit("mu: 0.3", "mu: 30"), 2,
       "mu: above 10 is not a friction coefficient (a percent? write 0.3 for 30 %), got 30"},
      {"mu just above 10", edit("mu: 0.3", "mu: 10.000001"), 2,
       "mu: above 10 is not a friction coefficient"},
      // The new keys.
      {"roll until unknown", edit("{rotation_deg: 24}", "{rotation_deg: 24, until: bogus}"), 15,
       "phases[0].roll.until: must be end or event, got 'bogus'"},
      {"roll until a list", edit("{rotation_deg: 24}", "{until: [end]}"), 15,
       "phases[0].roll.until: must be text, got a list"},
      {"roll key list", edit("{rotation_deg: 24}", "{untill: end}"), 15,
       "phases[0].roll.untill: unknown key (expected one of: rotation_deg, center, translation, "
       "duration, rolling_weight, until)"},
      {"gait key list", edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, waypoints: []}"), 16,
       "phases[1].gait.waypoints: unknown key (expected one of: finger, u, phi3_deg, elbow, "
       "joints_deg, duration, lift, settle, samples, via, via_joints_deg, seed)"},
      {"hand key list", edit("hand:\n", "hand:\n  self_interfere: true\n"), 4,
       "hand.self_interfere: unknown key (expected one of: tip_radius, link_width, "
       "max_normal_force, max_joint_torque, self_interference, fingers)"},
      {"via and via joints",
       edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, via: [[1, 2]], via_joints_deg: [[0, 0, 0]]}"),
       16, "phases[1].gait.via_joints_deg: give either via or via_joints_deg, not both"},
      {"via item of three", edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, via: [[1, 2, 3]]}"), 16,
       "phases[1].gait.via[0]: must be a list of 2 numbers, got 3"},
      {"via not a list of lists", edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, via: [1, 2]}"), 16,
       "phases[1].gait.via[0]: must be a list, got '1'"},
      {"via a map", edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, via: {x: 1}}"), 16,
       "phases[1].gait.via: must be a list, got a map"},
      {"via not finite", edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, via: [[1, .nan]]}"), 16,
       "phases[1].gait.via[0][1]: must be finite, got '.nan'"},
      {"via absurd", edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, via: [[2e6, 0]]}"), 16,
       "phases[1].gait.via[0][0]: magnitude above 1e6 is absurd, got '2e6'"},
      {"via block item line",
       edit("  - gait: " + gait,
            "  - gait:\n      finger: 2\n      u: 0.5\n      via:\n        - [1, 2]\n"
            "        - [1, x]"),
       21, "phases[1].gait.via[1][1]: must be a number, got 'x'"},
      {"via joints of two",
       edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, via_joints_deg: [[0, 0]]}"), 16,
       "phases[1].gait.via_joints_deg[0]: must be a list of 3 numbers, got 2"},
      {"seed negative", edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, seed: -1}"), 16,
       "phases[1].gait.seed: must be from 0 to 4294967295, got -1"},
      {"seed 2^32", edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, seed: 4294967296}"), 16,
       "phases[1].gait.seed: must be from 0 to 4294967295, got 4294967296"},
      {"seed not whole", edit(gait, "{finger: 2, u: 0.5, phi3_deg: 170, seed: 1.5}"), 16,
       "phases[1].gait.seed: must be a whole number, got '1.5'"},
      {"self interference yes", edit("hand:\n", "hand:\n  self_interference: yes\n"), 4,
       "hand.self_interference: must be true or false, got 'yes'"},
      {"self interference quoted", edit("hand:\n", "hand:\n  self_interference: \"true\"\n"), 4,
       "hand.self_interference: must be true or false, got the string 'true'"},
      {"self interference one", edit("hand:\n", "hand:\n  self_interference: 1\n"), 4,
       "hand.self_interference: must be true or false, got '1'"},
  };
}

TEST(Scenario, BadInputsAreRefusedWithFileLineAndField) {
  const std::vector<BadInput> cases = bad_inputs();
  EXPECT_GE(cases.size(), 30u);
  for (const BadInput& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string message = error_of(c.text);
    const std::string prefix = "s.yaml line " + std::to_string(c.line) + ": ";
    EXPECT_EQ(message.rfind(prefix, 0), 0u) << "message: " << message;
    EXPECT_NE(message.find(c.fragment), std::string::npos) << "message: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "message: " << message;
  }
}

// The message of parsing `text` as made from a mapping ("" if none).
std::string mapping_error_of(const std::string& text) {
  try {
    parse_scenario(text, "s.yaml", TextOrigin::mapping);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, TextFromAMappingIsPlacedByKeyPathAlone) {
  // Every bad input's message as the file's, its lines left out: "s.yaml line L: " becomes
  // "s.yaml: ", and the lines a message names beside its field go.
  const std::regex source_line(R"(^s\.yaml line \d+:)");
  const std::regex other_lines(R"( \((first given at )?line \d+\))");
  for (const BadInput& c : bad_inputs()) {
    SCOPED_TRACE(c.name);
    const std::string in_file = error_of(c.text);
    const std::string from_mapping = mapping_error_of(c.text);
    EXPECT_EQ(from_mapping, std::regex_replace(std::regex_replace(in_file, source_line, "s.yaml:"),
                                               other_lines, ""));
    EXPECT_EQ(from_mapping.find(" line "), std::string::npos) << from_mapping;
  }
  // The paths those lines stood beside stay.
  EXPECT_EQ(mapping_error_of(edit("mu: 0.3", "mu: 0.3\nmu: 0.4")), "s.yaml: mu: duplicated key");
  EXPECT_EQ(mapping_error_of(edit("mu: 0.3", "mu: 0.3\nmuu: 1\nfriction: 2")),
            "s.yaml: muu: unknown key; also unknown: friction (expected one of: object, mu, hand, "
            "load, initial, integrator, clearance_threshold, curve_tolerance, frames, phases)");
}

TEST(Scenario, MutatedScenariosAreReadOrRefusedCleanly) {
  // Deterministic mutations of the complete scenario (bytes changed, deleted, repeated):
  // each one parses, or is refused with one line naming the source and a line.
  std::uint64_t state = 2024;
  auto next = [&state](std::size_t n) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<std::size_t>((state >> 33) % n);
  };
  const std::string base = kComplete;
  const std::string alphabet = "-:[]{},#&*!|>'\"?. \n\t0123456789eu";
  int refused = 0;
  for (int trial = 0; trial < 600; ++trial) {
    std::string text = base;
    for (int k = 1 + static_cast<int>(next(3)); k > 0; --k) {
      const std::size_t at = next(text.size());
      switch (next(3)) {
        case 0:
          text[at] = alphabet[next(alphabet.size())];
          break;
        case 1:
          text.erase(at, 1 + next(8));
          break;
        default:
          text.insert(at, text.substr(at, 1 + next(40)));
          break;
      }
    }
    const std::string message = error_of(text);
    if (message.empty()) continue;
    ++refused;
    EXPECT_EQ(message.rfind("s.yaml line ", 0), 0u) << message << "\n--- input:\n" << text;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  EXPECT_GT(refused, 100);
}

TEST(Scenario, MessagesStayOnOneLine) {
  // A key with a newline in it (quoted) is named with the newline escaped.
  const std::string message = error_of(std::string(kMinimal) + "\"bad\\nkey\": 1\n");
  EXPECT_EQ(message,
            "s.yaml line 17: bad\\x0akey: unknown key (expected one of: object, mu, hand, load, "
            "initial, integrator, clearance_threshold, curve_tolerance, frames, phases)");
}

TEST(Scenario, ContactsOutOfReachAreRefusedBeforeSimulating) {
  // An initial contact the finger cannot touch: finger 1 (base at x = -9, reach 7) and the
  // ellipse's right vertex.
  EXPECT_EQ(error_of(edit("{u: 3.14159, phi3_deg: 0}", "{u: 0.25, phi3_deg: 0}")),
            "s.yaml line 12: initial.fingers[0].contact.u: finger 1 cannot reach the contact "
            "at u = 0.25 with link 3 at 0° and elbow 1 (inverse kinematics has no solution)");
  // Nor in any posture the engine would try.
  EXPECT_NE(error_of(edit("{u: 3.14159, phi3_deg: 0}", "{u: 0.25}"))
                .find("line 12: initial.fingers[0].contact.u: finger 1 cannot reach the contact "
                      "at u = 0.25 in any posture the engine tries"),
            std::string::npos);
  // A gait to the far side: named by the gait's line and the object's pose after the
  // roll before it (24°).
  const std::string far = error_of(edit("u: 0.5, phi3_deg: 170", "u: 3.5"));
  EXPECT_EQ(far.rfind("s.yaml line 16: phases[1].gait: finger 2 cannot reach its target "
                      "u = 3.5 in any posture the engine tries",
                      0),
            0u)
      << far;
  EXPECT_NE(far.find("theta = 24°"), std::string::npos) << far;
  // The pose is carried through the rolls: the target that finger 2 reaches after 24° is
  // out of its reach after 120°.
  const std::string turned = error_of(edit("{rotation_deg: 24}", "{rotation_deg: 120}"));
  EXPECT_NE(turned.find("line 16: phases[1].gait: finger 2 cannot reach its target u = 0.5"),
            std::string::npos)
      << turned;
  EXPECT_NE(turned.find("theta = 120°"), std::string::npos) << turned;
  // A posture given in full is checked as given, including the approach point above.
  EXPECT_NE(error_of(edit("u: 0.5, phi3_deg: 170", "u: 0.5, phi3_deg: 170, elbow: 1, lift: 9"))
                .find("phases[1].gait: finger 2 cannot reach its target u = 0.5 with link 3 at "
                      "170° and elbow 1, or the approach point 9 above it"),
            std::string::npos);
  // Parking needs no reach.
  EXPECT_EQ(error_of(edit("u: 0.5, phi3_deg: 170", "u: null, joints_deg: [0, 0, 0]")), "");
}

TEST(Scenario, GaitTargetsOnAKnownContactAreRefused) {
  // Finger 2 put down where finger 1 touches, before any roll has moved finger 1 ...
  const std::string initial =
      edit("  - roll: {rotation_deg: 24}\n  - gait: {finger: 2, u: 0.5, phi3_deg: 170}",
           "  - gait: {finger: 2, u: 3.14159}");
  EXPECT_EQ(
      error_of(initial),
      "s.yaml line 15: phases[0].gait.u: coincides with the contact of finger 1 (u = 3.14159)");
  // ... or where an earlier gait put it, modulo 2π.
  const std::string placed = edit(
      "  - roll: {rotation_deg: 24}\n  - gait: {finger: 2, u: 0.5, phi3_deg: 170}",
      "  - gait: {finger: 1, u: 3.5}\n  - gait:\n      finger: 2\n      u: -2.7831853071795862");
  EXPECT_EQ(error_of(placed),
            "s.yaml line 18: phases[1].gait.u: coincides with the contact of finger 1 (u = 3.5)");
  // After a roll the contacts have moved: judged by the simulator, not here.
  EXPECT_EQ(error_of(edit("u: 0.5, phi3_deg: 170", "u: 3.14159")).find("coincides"),
            std::string::npos);
}

// `text` with the first occurrence of `from` replaced by `to`.
TEST(Scenario, GaitsAfterARollUntilAnEventAreLeftToTheSimulator) {
  // Finger 2 cannot reach u = 3.5 where the 24° roll takes the object ...
  const std::string far = edit("u: 0.5, phi3_deg: 170", "u: 3.5");
  EXPECT_NE(error_of(far).find("phases[1].gait: finger 2 cannot reach its target u = 3.5"),
            std::string::npos);
  // ... but a roll that stops at its first event leaves the object's pose unknown.
  EXPECT_EQ(
      error_of(test_support::edited(far, "{rotation_deg: 24}", "{rotation_deg: 24, until: event}")),
      "");
  // Gaits before such a roll are still checked.
  const std::string before = edit(
      "  - roll: {rotation_deg: 24}\n  - gait: {finger: 2, u: 0.5, phi3_deg: 170}",
      "  - gait: {finger: 2, u: 3.5}\n  - roll: {until: event}\n  - gait: {finger: 2, u: 3.5}");
  EXPECT_EQ(error_of(before).rfind("s.yaml line 15: phases[0].gait: finger 2 cannot reach its "
                                   "target u = 3.5 in any posture the engine tries",
                                   0),
            0u)
      << error_of(before);
}

TEST(Scenario, InterferenceInTheInitialStateIsRefusedAtLoad) {
  // Finger 1 off the object, with link 1 through the top of the ellipse (y = 2.45 at
  // x ∈ [-1.5, 1.5]; the ellipse reaches y = 2.5) and links 2, 3 pointing up.
  const std::string through = test_support::edited(
      edit("    - base: [-9, 0, 0]", "    - base: [-1.5, 2.45, 0]"),
      "    - contact: {u: 3.14159, phi3_deg: 0}", "    - joints_deg: [0, 90, 0]");
  EXPECT_EQ(error_of(through),
            "s.yaml line 9: initial: finger 1 link 1 / object overlap (distance 0) in the "
            "initial state");
  // Link 1 just above the ellipse (its lower edge at y = 2.53): clear, but within
  // clearance_threshold 0.05 where the first phase, a roll, would start.
  const std::string near = test_support::edited(
      edit("    - base: [-9, 0, 0]", "    - base: [-1.5, 2.63, 0]"),
      "    - contact: {u: 3.14159, phi3_deg: 0}", "    - joints_deg: [0, 90, 0]");
  const std::string message = error_of(near);
  EXPECT_EQ(message.rfind("s.yaml line 9: initial: finger 1 link 1 / object are 0.0", 0), 0u)
      << message;
  EXPECT_NE(message.find(" apart, at or below clearance_threshold 0.05 where the first roll "
                         "starts"),
            std::string::npos)
      << message;
  // With a smaller threshold, or a gait first, it is fine.
  EXPECT_EQ(
      error_of(test_support::edited(near, "mu: 0.3\n", "mu: 0.3\nclearance_threshold: 0.01\n")),
      "");
  EXPECT_EQ(
      error_of(test_support::edited(near,
                                    "  - roll: {rotation_deg: 24}\n  - gait: {finger: 2, u: 0.5, "
                                    "phi3_deg: 170}",
                                    "  - gait: {finger: 1, u: null, joints_deg: [0, 90, 10]}\n"
                                    "  - roll: {}")),
      "");
  // But an overlap is refused whatever comes first.
  EXPECT_NE(
      error_of(test_support::edited(through, "  - roll: {rotation_deg: 24}",
                                    "  - gait: {finger: 1, u: null, joints_deg: [0, 90, 10]}"))
          .find("initial: finger 1 link 1 / object overlap"),
      std::string::npos);

  // Two fingers whose tips overlap, away from the object: tip centres at (-5.5, 4) and
  // (-4.5, 4), radius 0.7.
  std::string tips = edit("    - base: [-9, 0, 0]", "    - base: [-9.5, 1, 0]");
  tips = test_support::edited(tips, "    - base: [9, 0, 180]", "    - base: [-0.5, 7, 180]");
  tips = test_support::edited(tips, "    - contact: {u: 3.14159, phi3_deg: 0}",
                              "    - joints_deg: [90, -90, 0]");
  tips = test_support::edited(tips, "    - contact: {u: 0, phi3_deg: 180}",
                              "    - joints_deg: [90, -90, 0]");
  tips = test_support::edited(tips, "  - gait: {finger: 2, u: 0.5, phi3_deg: 170}\n", "");
  EXPECT_EQ(error_of(tips),
            "s.yaml line 9: initial: finger 1 tip / finger 2 tip overlap (distance 0) in the "
            "initial state");
  // Tip 2 at (-3.5, 4) instead: 0.6 apart, more than the threshold: accepted.
  EXPECT_EQ(error_of(test_support::edited(tips, "[-0.5, 7, 180]", "[0.5, 7, 180]")), "");
}

TEST(Scenario, ACurveToleranceTooFineForTheObjectIsRefused) {
  // The interference checker's piece budget, named at the key (it once ended a run with
  // an internal error).
  const std::string message = error_of(edit("mu: 0.3\n", "mu: 0.3\ncurve_tolerance: 1e-12\n"));
  EXPECT_EQ(message.rfind("s.yaml line 3: curve_tolerance: cannot be met by the interference "
                          "checker's pieces of ellipse:4,2.5 with curve_tolerance 1e-12 (",
                          0),
            0u)
      << message;
}

TEST(Scenario, AHandOfMoreThan64FingersIsRefused) {
  std::string hand = "hand:\n  fingers:\n";
  std::string initial = "initial:\n  pose: [0, 0, 0]\n  fingers:\n";
  for (int i = 0; i < 65; ++i) {
    hand += "    - {base: [9, 0, 180], links: [3, 2.5, 1.5]}\n";
    initial += "    - joints_deg: [0, 0, 0]\n";
  }
  EXPECT_EQ(
      error_of("object: circle:1\nmu: 0.3\n" + hand + initial + "phases:\n  - roll: {}\n"),
      "s.yaml line 4: hand.fingers: has 65 fingers; at most 64 (the contact modes' bit masks)");
}

TEST(Scenario, ShippedScenariosPassThePreFlight) {
  const std::filesystem::path dir = std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    EXPECT_NO_THROW(load_scenario(entry.path().string())) << entry.path();
  }
  EXPECT_GE(count, 3);
}

TEST(Scenario, EditsOfTheMinimalScenarioAreValidWhenUnchanged) {
  // The base of the bad inputs parses: every refusal above is due to its edit.
  EXPECT_EQ(error_of(kMinimal), "");
  EXPECT_EQ(error_of(kComplete), "");
}

}  // namespace
}  // namespace fingergait::record
