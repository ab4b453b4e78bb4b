// Tests mjcf/src/model_xml.cpp on its own, with inputs built by hand: the header's comment
// (no "--" inside it), the options, the object's prism and inertia, each finger's nested
// bodies with a thin rod's inertia m l² / 12, the collision pairs counted (4 n body–object,
// 16 per pair of fingers, 3 n self pairs only with self_interference), the servos and the
// keyframe; and the polygon moment against the rectangle's closed form.
#include "model_xml.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/io.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/scenario.h"

namespace fingergait::mjcf {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t k = 0; (k = text.find(what, k)) != std::string::npos; k += what.size()) ++n;
  return n;
}

sim::Scenario two_fingers(bool self_interference) {
  sim::Scenario sc;
  sc.model.curve = make_circle(2.0);
  sc.model.mu = 0.25;
  for (int i = 0; i < 2; ++i) {
    sim::FingerModel f;
    f.X_WB = Pose2{Vec2(i == 0 ? -6.0 : 6.0, 0.5), i == 0 ? 0.0 : 3.0};
    f.links = {3.0, 2.0, 1.5};
    f.link_width = 0.5;
    f.tip_radius = i == 0 ? 0.5 : 0.75;
    sc.model.fingers.push_back(f);
  }
  sim::set_self_interference(sc.model, self_interference);  // and the fold limits
  return sc;
}

std::string model_of(const sim::Scenario& sc, const MujocoSettings& set, const std::string& note) {
  internal::ModelInputs in;
  in.scenario = &sc;
  in.settings = &set;
  in.outline = {Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)};
  in.mass = 2.0;
  in.izz = 3.0;
  in.gravity = Vec2(0.0, -9.81);
  in.qpos0 = {0.5, -0.25, 1.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  in.ctrl0 = {1, 2, 3, 4, 5, 6};
  in.key_time = 0.5;
  in.note = note;
  return internal::model_xml(in);
}

TEST(ModelXml, TheHeaderIsOneCommentAndNamesTheScene) {
  const MujocoSettings set;
  const std::string xml = model_of(two_fingers(true), set, "left out: a -- b --- c");
  EXPECT_EQ(xml.rfind("<!--\n", 0), 0u);
  EXPECT_NE(xml.find("circle:2, mu 0.25, 2 fingers\n"), std::string::npos);
  // "--" only in the comment's delimiters: the note's are broken up.
  EXPECT_EQ(count(xml, "--"), 2u);
  EXPECT_NE(xml.find("left out: a - - b - - - c\n-->\n"), std::string::npos) << xml;
  EXPECT_NE(xml.find("-->\n<mujoco model=\"fingergait\">\n"), std::string::npos);
  EXPECT_EQ(xml.substr(xml.size() - 10), "</mujoco>\n");
  // Without a note, no blank line before the comment's end.
  EXPECT_NE(model_of(two_fingers(true), set, "").find("the planned contact forces.\n-->\n"),
            std::string::npos);
}

TEST(ModelXml, OptionsObjectAndFingers) {
  MujocoSettings set;
  set.timestep = 1e-3;
  set.link_mass = 0.25;  // m l² / 12 exact in binary
  const std::string xml = model_of(two_fingers(false), set, "");
  EXPECT_NE(xml.find("<option timestep=\"0.001\" integrator=\"Euler\" cone=\"elliptic\" "
                     "impratio=\"100\" gravity=\"0 -9.81 0\" collision=\"predefined\"/>"),
            std::string::npos);
  EXPECT_NE(xml.find("friction=\"0.25 0 0\""), std::string::npos);
  // The prism: every outline vertex at z = ±0.75, the largest tip radius.
  EXPECT_NE(xml.find("vertex=\"-1 -1 -0.75 -1 -1 0.75 1 -1 -0.75 1 -1 0.75 1 1 -0.75 1 1 0.75 "
                     "-1 1 -0.75 -1 1 0.75\""),
            std::string::npos);
  EXPECT_NE(xml.find("<inertial pos=\"0 0 0\" mass=\"2\" diaginertia=\"3 3 3\"/>"),
            std::string::npos);
  // Finger 2's base pose and links; a link's inertia m l² / 12 about its centre.
  EXPECT_NE(xml.find("<body name=\"finger2_link1\" pos=\"6 0.5 0\" euler=\"0 0 3\">"),
            std::string::npos);
  EXPECT_NE(xml.find("<body name=\"finger2_link2\" pos=\"3 0 0\">"), std::string::npos);
  EXPECT_NE(xml.find("<body name=\"finger2_link3\" pos=\"2 0 0\">"), std::string::npos);
  EXPECT_NE(xml.find("<inertial pos=\"1.5 0 0\" mass=\"0.25\" diaginertia=\"0.1875 0.1875 "
                     "0.1875\"/>"),
            std::string::npos);  // 0.25 · 3² / 12
  EXPECT_NE(
      xml.find("<geom name=\"finger1_link2\" type=\"box\" pos=\"1 0 0\" size=\"1 0.25 0.25\""),
      std::string::npos);
  EXPECT_NE(xml.find("<geom name=\"finger2_tip\" type=\"sphere\" pos=\"1.5 0 0\" size=\"0.75\""),
            std::string::npos);
  // Joint ranges (sim/hand.h: joint_range): none without self-interference's fold limit
  // (two_fingers(false) lifts it) and without limits.
  EXPECT_EQ(count(xml, "range="), 0u);
  EXPECT_NE(xml.find("<joint name=\"finger1_q2\"/>"), std::string::npos);
  // Bodies nested and closed: the object and three links a finger.
  EXPECT_EQ(count(xml, "<body "), 7u);
  EXPECT_EQ(count(xml, "</body>"), 7u);
}

// Each hinge with a range is limited to it: joints 2 and 3 to the fold limit, joint 1 free, a
// limit of the user's intersected with the fold.
TEST(ModelXml, JointsAreLimitedToTheirRanges) {
  sim::Scenario sc = two_fingers(true);
  sc.model.fingers[1].limits[0] = sim::JointLimits{-1.0, 2.0};
  sc.model.fingers[1].limits[2] = sim::JointLimits{-0.5, 3.0};
  const std::string xml = model_of(sc, MujocoSettings{}, "");
  const std::string fold = format_double(sim::kFoldLimit);
  EXPECT_NE(xml.find("<joint name=\"finger1_q1\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<joint name=\"finger1_q2\" limited=\"true\" range=\"" +
                     format_double(-sim::kFoldLimit) + " " + fold + "\"/>"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<joint name=\"finger2_q1\" limited=\"true\" range=\"-1 2\"/>"),
            std::string::npos);
  EXPECT_NE(xml.find("<joint name=\"finger2_q3\" limited=\"true\" range=\"-0.5 " + fold + "\"/>"),
            std::string::npos);
  EXPECT_EQ(count(xml, "limited=\"true\""), 5u);
}

TEST(ModelXml, ThePairsTheServosAndTheKeyframe) {
  const MujocoSettings set;
  for (const bool self : {false, true}) {
    SCOPED_TRACE(self);
    const std::string xml = model_of(two_fingers(self), set, "");
    const std::size_t n = 2;
    EXPECT_EQ(count(xml, "<pair "), 4 * n + 16 * (n * (n - 1) / 2) + (self ? 3 * n : 0));
    EXPECT_EQ(count(xml, "friction=\"0.25 0.25 0 0 0\" solref=\"0.01 1\""), count(xml, "<pair "));
    EXPECT_EQ(count(xml, "<pair geom1=\"finger1_tip\" geom2=\"finger1_link1\""), self ? 1u : 0u);
  }
  const std::string xml = model_of(two_fingers(true), set, "");
  EXPECT_EQ(count(xml, "<position name=\"finger"), 6u);
  EXPECT_NE(xml.find("<position name=\"finger2_q3\" joint=\"finger2_q3\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<key name=\"start\" time=\"0.5\" qpos=\"0.5 -0.25 1 0.1 0.2 0.3 0.4 0.5 "
                     "0.6\" ctrl=\"1 2 3 4 5 6\"/>"),
            std::string::npos);
}

TEST(ModelXml, ThePolarMomentOfARectangle) {
  // A 2 × 1 rectangle centred on the origin: (a² + b²) / 12 = 5 / 12.
  EXPECT_NEAR(
      internal::polar_moment_per_area({Vec2(-1, -0.5), Vec2(1, -0.5), Vec2(1, 0.5), Vec2(-1, 0.5)}),
      5.0 / 12.0, 1e-15);
  // The unit square with a corner at the origin: (1 + 1) / 12 + |(½, ½)|² = 2 / 3 (parallel
  // axes), the same taken clockwise.
  EXPECT_NEAR(internal::polar_moment_per_area({Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)}),
              2.0 / 3.0, 1e-15);
  EXPECT_NEAR(internal::polar_moment_per_area({Vec2(0, 0), Vec2(0, 1), Vec2(1, 1), Vec2(1, 0)}),
              2.0 / 3.0, 1e-15);
}

}  // namespace
}  // namespace fingergait::mjcf
