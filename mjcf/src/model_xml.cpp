#include "model_xml.h"

#include <cmath>
#include <cstddef>
#include <sstream>

#include "fingergait/core/io.h"
#include "fingergait/sim/hand.h"

namespace fingergait::mjcf::internal {
namespace {

std::string num(double x) { return format_double(x); }

std::string finger_body(int i, int j) {
  return "finger" + std::to_string(i + 1) + "_link" + std::to_string(j + 1);
}
std::string joint_name(int i, int j) {
  return "finger" + std::to_string(i + 1) + "_q" + std::to_string(j + 1);
}
std::string tip_name(int i) { return "finger" + std::to_string(i + 1) + "_tip"; }

// `--` may not stand in an XML comment.
std::string comment_safe(std::string text) {
  for (std::size_t k; (k = text.find("--")) != std::string::npos;) text.replace(k, 2, "- -");
  return text;
}

}  // namespace

double polar_moment_per_area(const std::vector<Vec2>& poly) {
  double area2 = 0.0, j12 = 0.0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Vec2& a = poly[k];
    const Vec2& b = poly[(k + 1) % poly.size()];
    const double c = a.x() * b.y() - b.x() * a.y();
    area2 += c;
    j12 += c * (a.squaredNorm() + a.dot(b) + b.squaredNorm());
  }
  // J_O = (1/12) Σ c (|a|² + a·b + |b|²), A = ½ Σ c.
  return (j12 / 12.0) / (area2 / 2.0);
}

namespace {

// The comment that opens the file: what it is and the replay protocol.
void write_header(std::ostringstream& x, const ModelInputs& in) {
  const sim::Model& model = in.scenario->model;
  const std::string mu = num(model.mu);
  const int n = static_cast<int>(model.fingers.size());
  x << "<!--\n"
       "fingergait's MuJoCo export of a run: "
    << comment_safe(model.curve->spec()) << ", mu " << mu << ", " << n
    << " fingers\n"
       "(fingergait export; the README's \"MuJoCo\" section).\n\n"
       "Replay protocol: load this model, reset to the keyframe \"start\"\n"
       "(mj_resetDataKeyframe), then before every mj_step set ctrl to ctrl.csv linearly\n"
       "interpolated at data.time (held at its last row after the end; of rows at one time\n"
       "the last), with this model's own timestep and options; nothing else.\n\n"
       "The object's qpos (object_x, object_y, object_theta) is the pose (x, y, theta) of\n"
       "trajectory.csv; finger<i>_q<j> is its q<i>_<j>. Each joint's target is its planned\n"
       "angle plus the torque it must give over kp (the planned contact force through the\n"
       "Jacobian, the armature's and damping's share of the planned motion, the links'\n"
       "weight), so that the servos squeeze the object with the planned contact forces.\n";
  if (!in.note.empty()) x << "\n" << comment_safe(in.note) << "\n";
  x << "-->\n";
}

// The compiler, the options, the defaults and the object's mesh (a prism of half thickness
// half_z).
void write_options(std::ostringstream& x, const ModelInputs& in, double half_z) {
  const MujocoSettings& set = *in.settings;
  const std::string mu = num(in.scenario->model.mu);
  x << "<mujoco model=\"fingergait\">\n"
       "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
       "  <option timestep=\""
    << num(set.timestep) << "\" integrator=\"Euler\" cone=\"elliptic\" impratio=\""
    << num(set.impratio) << "\" gravity=\"" << num(in.gravity.x()) << " " << num(in.gravity.y())
    << " 0\" collision=\"predefined\"/>\n";
  x << "  <default>\n"
       "    <geom contype=\"0\" conaffinity=\"0\" condim=\"3\" friction=\""
    << mu << " 0 0\"/>\n"
    << "    <joint type=\"hinge\" axis=\"0 0 1\" armature=\"" << num(set.armature)
    << "\" damping=\"" << num(set.damping) << "\"/>\n"
    << "    <position kp=\"" << num(set.kp) << "\" ctrllimited=\"false\" forcelimited=\"false\"/>\n"
    << "  </default>\n";
  x << "  <asset>\n    <mesh name=\"object\" vertex=\"";
  for (std::size_t k = 0; k < in.outline.size(); ++k)
    for (const double z : {-half_z, half_z})
      x << (k == 0 && z < 0 ? "" : " ") << num(in.outline[k].x()) << " " << num(in.outline[k].y())
        << " " << num(z);
  x << "\"/>\n  </asset>\n";
}

// The object's body: its three joints, inertia and mesh geom.
void write_object(std::ostringstream& x, const ModelInputs& in) {
  x << "  <worldbody>\n"
       "    <body name=\"object\">\n"
       "      <joint name=\"object_x\" type=\"slide\" axis=\"1 0 0\" armature=\"0\" "
       "damping=\"0\"/>\n"
       "      <joint name=\"object_y\" type=\"slide\" axis=\"0 1 0\" armature=\"0\" "
       "damping=\"0\"/>\n"
       "      <joint name=\"object_theta\" type=\"hinge\" axis=\"0 0 1\" armature=\"0\" "
       "damping=\"0\"/>\n"
       "      <inertial pos=\"0 0 0\" mass=\""
    << num(in.mass) << "\" diaginertia=\"" << num(in.izz) << " " << num(in.izz) << " "
    << num(in.izz) << "\"/>\n"
    << "      <geom name=\"object\" type=\"mesh\" mesh=\"object\" rgba=\"0.85 0.75 0.45 1\"/>\n"
       "    </body>\n";
}

// Each finger: three nested link bodies with their joints, inertias and box geoms, the tip a
// sphere on the third.
void write_fingers(std::ostringstream& x, const ModelInputs& in) {
  const sim::Model& model = in.scenario->model;
  const MujocoSettings& set = *in.settings;
  const int n = static_cast<int>(model.fingers.size());
  for (int i = 0; i < n; ++i) {
    const sim::FingerModel& f = model.fingers[static_cast<std::size_t>(i)];
    const double hw = 0.5 * f.link_width;
    std::string indent = "    ";
    for (int j = 0; j < 3; ++j) {
      const double l = f.links[static_cast<std::size_t>(j)];
      x << indent << "<body name=\"" << finger_body(i, j) << "\"";
      if (j == 0)
        x << " pos=\"" << num(f.X_WB.p.x()) << " " << num(f.X_WB.p.y()) << " 0\" euler=\"0 0 "
          << num(f.X_WB.theta) << "\"";
      else
        x << " pos=\"" << num(f.links[static_cast<std::size_t>(j - 1)]) << " 0 0\"";
      x << ">\n";
      const std::string in2 = indent + "  ";
      // The joint's range (sim/hand.h: its limits and the fold limit), where it has one.
      x << in2 << "<joint name=\"" << joint_name(i, j) << "\"";
      if (const auto range = sim::joint_range(f, static_cast<std::size_t>(j)))
        x << " limited=\"true\" range=\"" << num(range->lower) << " " << num(range->upper) << "\"";
      x << "/>\n";
      // A thin rod's inertia about its centre, m l² / 12 (the box's width neglected).
      const double inertia = set.link_mass * l * l / 12.0;
      x << in2 << "<inertial pos=\"" << num(0.5 * l) << " 0 0\" mass=\"" << num(set.link_mass)
        << "\" diaginertia=\"" << num(inertia) << " " << num(inertia) << " " << num(inertia)
        << "\"/>\n";
      x << in2 << "<geom name=\"" << finger_body(i, j) << "\" type=\"box\" pos=\"" << num(0.5 * l)
        << " 0 0\" size=\"" << num(0.5 * l) << " " << num(hw) << " " << num(hw)
        << "\" rgba=\"0.35 0.45 0.7 1\"/>\n";
      if (j == 2)
        x << in2 << "<geom name=\"" << tip_name(i) << "\" type=\"sphere\" pos=\"" << num(l)
          << " 0 0\" size=\"" << num(f.tip_radius) << "\" rgba=\"0.25 0.3 0.55 1\"/>\n";
      indent = in2;
    }
    for (int j = 2; j >= 0; --j) {
      indent.resize(indent.size() - 2);
      x << indent << "  </body>\n";
    }
  }
}

void write_contacts(std::ostringstream& x, const ModelInputs& in) {
  const sim::Model& model = in.scenario->model;
  const MujocoSettings& set = *in.settings;
  const int n = static_cast<int>(model.fingers.size());
  const std::string mu = num(model.mu);
  // The pairs fingergait checks, each with the run's μ (so no geom's friction overrides it).
  const std::string pair_tail = "\" condim=\"3\" friction=\"" + mu + " " + mu +
                                " 0 0 0\" solref=\"" + num(set.solref_time) + " 1\"/>\n";
  const auto body = [](int i, int b) { return b < 3 ? finger_body(i, b) : tip_name(i); };
  x << "  <contact>\n";
  for (int i = 0; i < n; ++i)
    for (int b = 0; b < 4; ++b)
      x << "    <pair geom1=\"object\" geom2=\"" << body(i, b) << pair_tail;
  for (int i = 0; i < n; ++i)
    for (int k = i + 1; k < n; ++k)
      for (int b = 0; b < 4; ++b)
        for (int c = 0; c < 4; ++c)
          x << "    <pair geom1=\"" << body(i, b) << "\" geom2=\"" << body(k, c) << pair_tail;
  if (model.self_interference)
    for (int i = 0; i < n; ++i) {
      x << "    <pair geom1=\"" << tip_name(i) << "\" geom2=\"" << body(i, 0) << pair_tail;
      x << "    <pair geom1=\"" << tip_name(i) << "\" geom2=\"" << body(i, 1) << pair_tail;
      x << "    <pair geom1=\"" << body(i, 0) << "\" geom2=\"" << body(i, 2) << pair_tail;
    }
  x << "  </contact>\n";
}

// The position servos, one a joint, and the keyframe "start".
void write_actuators_and_key(std::ostringstream& x, const ModelInputs& in) {
  const int n = static_cast<int>(in.scenario->model.fingers.size());
  x << "  <actuator>\n";
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 3; ++j)
      x << "    <position name=\"" << joint_name(i, j) << "\" joint=\"" << joint_name(i, j)
        << "\"/>\n";
  x << "  </actuator>\n";

  x << "  <keyframe>\n    <key name=\"start\" time=\"" << num(in.key_time) << "\" qpos=\"";
  for (std::size_t k = 0; k < in.qpos0.size(); ++k) x << (k ? " " : "") << num(in.qpos0[k]);
  x << "\" ctrl=\"";
  for (std::size_t k = 0; k < in.ctrl0.size(); ++k) x << (k ? " " : "") << num(in.ctrl0[k]);
  x << "\"/>\n  </keyframe>\n</mujoco>\n";
}

}  // namespace

std::string model_xml(const ModelInputs& in) {
  double tip = 0.0;
  for (const auto& f : in.scenario->model.fingers) tip = std::max(tip, f.tip_radius);
  const double half_z = tip;  // the object's prism: half its thickness, ≥ every tip's radius
  std::ostringstream x;
  write_header(x, in);
  write_options(x, in, half_z);
  write_object(x, in);
  write_fingers(x, in);
  x << "  </worldbody>\n";
  write_contacts(x, in);
  write_actuators_and_key(x, in);
  return x.str();
}

}  // namespace fingergait::mjcf::internal
