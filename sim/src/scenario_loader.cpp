// Scenario files: YAML read into a Model, the initial state and the phases, validated
// field by field with the line of every field (the writer is scenario_writer.cpp).
#include "scenario_loader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "fingergait/core/error.h"
#include "fingergait/core/grasp_modes.h"
#include "fingergait/core/io.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/placement.h"
#include "fingergait/sim/rolling.h"
#include "fingergait/sim/scenario.h"
#include "scenario_fields.h"

namespace fingergait::sim {
namespace internal {

std::shared_ptr<const Curve> Loader::object(const Field& f) const {
  std::string spec = text(f);
  // A relative points file is found beside the scenario, and named absolutely so that the
  // spec means the same wherever the resolved scenario is written.
  constexpr std::string_view kPoints = "points:";
  if (spec.starts_with(kPoints) && spec.size() > kPoints.size()) {
    const std::filesystem::path file(spec.substr(kPoints.size()));
    if (file.is_relative()) {
      std::error_code ec;
      const std::filesystem::path resolved =
          std::filesystem::absolute(std::filesystem::path(source_).parent_path() / file, ec);
      if (ec)
        fail(f, "cannot resolve the points file " + shown(file.string()) + ": " + ec.message());
      spec = std::string(kPoints) + resolved.lexically_normal().string();
    }
  }
  try {
    return parse_object_spec(spec);
  } catch (const InputError& e) {
    fail(f, e.what());
  }
}

FingerModel Loader::finger(const Field& f, const FingerModel& defaults) const {
  FingerModel finger = defaults;
  read_fields(*this, MapView(*this, f, keys_of(kFingerFields)), kFingerFields, finger);
  return finger;
}

void Loader::hand(const Field& f, Model& model) const {
  const MapView m(*this, f, {"tip_radius", "link_width", "self_interference", "fingers"});
  FingerModel defaults;
  if (const auto r = m.get("tip_radius")) defaults.tip_radius = real(*r, Sign::size);
  if (const auto w = m.get("link_width")) defaults.link_width = real(*w, Sign::size);
  if (const auto si = m.get("self_interference")) model.self_interference = boolean(*si);
  const Field fingers = m.require("fingers");
  const std::vector<Field> items = list(fingers);
  if (items.empty()) fail(fingers, "needs at least one finger");
  if (items.size() > static_cast<std::size_t>(kMaxContacts)) {
    fail(fingers, "has " + std::to_string(items.size()) + " fingers; at most " +
                      std::to_string(kMaxContacts) + " (the contact modes' bit masks)");
  }
  for (const Field& item : items) model.fingers.push_back(finger(item, defaults));
}

void Loader::integrator(const Field& f, IntegratorSettings& settings) const {
  const MapView m(*this, f, keys_of(kIntegratorFields));
  read_fields(*this, m, kIntegratorFields, settings);
  if (settings.max_step > 0.0 && settings.min_step > settings.max_step) {
    fail(*m.get("min_step"), "must not exceed max_step (" + format_double(settings.max_step) +
                                 "), got " + format_double(settings.min_step));
  }
}

// One entry of initial.fingers; u_field is set to the contact's u when there is one.
FingerPlacement Loader::initial_finger(const Field& f, std::optional<Field>& u_field) const {
  const MapView m(*this, f, {"contact", "joints_deg"});
  FingerPlacement placement;
  const auto contact = m.get("contact");
  const auto joints = m.get("joints_deg");
  if (contact && joints) fail(f, "give either contact or joints_deg, not both");
  if (!contact && !joints) {
    fail(f, "needs contact: {u, phi3_deg, elbow} or joints_deg: [q1, q2, q3]");
  }
  if (joints) {
    placement.joints = angles<3>(*joints);
    return placement;
  }
  const MapView c(*this, *contact, {"u", "phi3_deg", "elbow"});
  u_field = c.require("u");
  placement.u = contact_u(*u_field);
  if (const auto phi3 = c.get("phi3_deg"))
    placement.phi3 = degrees(*phi3);
  else
    placement.choose_phi3 = true;
  if (const auto e = c.get("elbow"))
    placement.elbow = elbow(*e);
  else
    placement.choose_elbow = placement.choose_phi3;
  return placement;
}

std::vector<std::optional<Field>> Loader::initial(const Field& f, Scenario& s,
                                                  bool fingers_optional) const {
  const MapView m(*this, f, {"pose", "fingers"});
  const std::array<double, 3> pose = reals<3>(m.require("pose"));
  s.initial_pose = Pose2{Vec2(pose[0], pose[1]), pose[2] * kDegToRad};
  if (fingers_optional && !m.has("fingers")) return {};
  const Field fingers = m.require("fingers");
  const std::vector<Field> items = list(fingers);
  if (items.size() != s.model.fingers.size()) {
    fail(fingers, "has " + std::to_string(items.size()) +
                      (items.size() == 1 ? " entry" : " entries") + " but hand.fingers has " +
                      std::to_string(s.model.fingers.size()) + "; give one per finger");
  }
  std::vector<std::optional<Field>> u_fields(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    s.initial.push_back(initial_finger(items[i], u_fields[i]));
  }

  // No two initial contacts at the same place on the object.
  for (std::size_t j = 0; j < s.initial.size(); ++j) {
    if (!s.initial[j].u) continue;
    for (std::size_t i = 0; i < j; ++i) {
      if (!s.initial[i].u) continue;
      const double d = std::abs(wrap_parameter(*s.initial[j].u) - wrap_parameter(*s.initial[i].u));
      if (std::min(d, kTwoPi - d) < kCoincidentU) {
        fail(*u_fields[j], "coincides with the contact of finger " + std::to_string(i + 1));
      }
    }
  }
  return u_fields;
}

RollPhase Loader::roll(const Field& f) const {
  RollPhase roll;
  read_fields(*this, MapView(*this, f, keys_of(kRollFields)), kRollFields, roll);
  return roll;
}

GaitPhase Loader::gait(const Field& f, std::size_t finger_count) const {
  const MapView m(*this, f,
                  {"finger", "u", "phi3_deg", "elbow", "joints_deg", "duration", "lift", "samples",
                   "via", "via_joints_deg", "seed"});
  GaitPhase gait;
  const Field finger = m.require("finger");
  gait.finger = static_cast<int>(integer(finger, 1, static_cast<long long>(finger_count))) - 1;

  // The target: in contact at u, or parked at joints_deg (with u absent or null).
  const auto u = m.get("u");
  const bool to_contact = u && u->node->kind != YNode::Kind::null;
  const auto joints = m.get("joints_deg");
  if (to_contact && joints) fail(*joints, "give either u or joints_deg, not both");
  if (to_contact) {
    gait.target.u = contact_u(*u);
    if (const auto phi3 = m.get("phi3_deg"))
      gait.target.phi3 = degrees(*phi3);
    else
      gait.target.choose_phi3 = true;
    if (const auto e = m.get("elbow"))
      gait.target.elbow = elbow(*e);
    else
      gait.target.choose_elbow = gait.target.choose_phi3;
  } else {
    if (!joints) {
      fail(f.line, join(f.path, "u"),
           "missing: give u (the new contact) or u: null with joints_deg (to park the finger)");
    }
    for (const char* contact_only : {"phi3_deg", "elbow"}) {
      if (const auto extra = m.get(contact_only))
        fail(*extra, "only with a contact u, not with joints_deg");
    }
    gait.target.joints = angles<3>(*joints);
  }
  if (const auto d = m.get("duration")) gait.duration = real(*d, Sign::size);
  if (const auto l = m.get("lift")) gait.lift = real(*l, Sign::non_negative);
  if (const auto n = m.get("samples")) gait.samples = static_cast<int>(integer(*n, 1, kMaxSamples));

  // The waypoints of the transfer: tip-centre positions in O, or joint postures.
  const auto via = m.get("via");
  const auto via_joints = m.get("via_joints_deg");
  if (via && via_joints) fail(*via_joints, "give either via or via_joints_deg, not both");
  if (via) {
    for (const Field& item : list(*via)) {
      const std::array<double, 2> p = reals<2>(item);
      gait.via.emplace_back(p[0], p[1]);
    }
  }
  if (via_joints) {
    for (const Field& item : list(*via_joints)) gait.via_joints.push_back(angles<3>(item));
  }
  if (const auto seed = m.get("seed")) {
    gait.seed = static_cast<std::uint32_t>(integer(*seed, 0, kMaxSeed));
  }
  return gait;
}

SlidePhase Loader::slide(const Field& f, std::size_t finger_count, double mu) const {
  const MapView m(*this, f, keys_of(kSlideFields));
  // The finger within the hand first (the table knows only the largest hand).
  if (const auto finger = m.get("finger"))
    integer(*finger, 1, static_cast<long long>(finger_count));
  SlidePhase slide;
  slide.mu_kinetic = mu;
  read_fields(*this, m, kSlideFields, slide);
  return slide;
}

Phase Loader::phase(const Field& f, std::size_t finger_count, double mu) const {
  const MapView m(*this, f, {"roll", "gait", "slide"});
  if (m.size() == 0) fail(f, "must be one of roll: {...}, gait: {...} or slide: {...}");
  if (m.size() > 1) {
    std::vector<std::string> given;
    for (const char* kind : {"roll", "gait", "slide"})
      if (m.has(kind)) given.emplace_back(kind);
    fail(f, "has both " + given[0] + " and " + given[1] + "; give one per phase entry");
  }
  if (const auto r = m.get("roll")) return roll(*r);
  if (const auto s = m.get("slide")) return slide(*s, finger_count, mu);
  return gait(m.require("gait"), finger_count);
}

std::vector<std::optional<Field>> Loader::common(const MapView& m, Scenario& s,
                                                 bool fingers_optional) const {
  s.source = source_;
  s.model.curve = object(m.require("object"));
  const Field mu = m.require("mu");
  s.model.mu = real(mu, Sign::positive);
  if (s.model.mu > kMaxMu) {
    fail(mu, "above 10 is not a friction coefficient (a percent? write 0.3 for 30 %), got " +
                 mu.node->value);
  }
  hand(m.require("hand"), s.model);
  std::vector<std::optional<Field>> initial_u = initial(m.require("initial"), s, fingers_optional);
  if (const auto i = m.get("integrator")) integrator(*i, s.model.integrator);
  if (const auto c = m.get("clearance_threshold")) {
    s.model.clearance_threshold = real(*c, Sign::non_negative);
  }
  if (const auto c = m.get("curve_tolerance")) s.model.curve_tolerance = real(*c, Sign::positive);
  if (const auto fr = m.get("frames")) s.frames = static_cast<int>(integer(*fr, 1, kMaxFrames));
  return initial_u;
}

// The object as the interference checker's convex pieces, within curve_tolerance: a
// tolerance too fine for the curve (more than its piece budget) is refused here, named,
// rather than when a run starts.
void Loader::check_curve(const MapView& m, const Scenario& s) const {
  try {
    const InterferenceChecker checker(s.model);
  } catch (const std::invalid_argument& e) {
    const auto tolerance = m.get("curve_tolerance");
    fail(tolerance ? *tolerance : m.require("object"),
         "cannot be met by the interference checker's pieces of " + s.model.curve->spec() +
             " with curve_tolerance " + format_double(s.model.curve_tolerance) + " (" + e.what() +
             ")");
  }
}

Scenario Loader::read(const YNode& root) const {
  const Field top{&root, root.line, ""};
  const MapView m(*this, top,
                  {"object", "mu", "hand", "initial", "integrator", "clearance_threshold",
                   "curve_tolerance", "frames", "phases"});
  Scenario s;
  const std::vector<std::optional<Field>> initial_u = common(m, s, false);
  const Field phases = m.require("phases");
  const std::vector<Field> items = list(phases);
  if (items.empty()) fail(phases, "is empty; give at least one roll or gait");
  for (const Field& item : items)
    s.phases.push_back(phase(item, s.model.fingers.size(), s.model.mu));
  check_curve(m, s);
  check_reach(s, initial_u, items);
  check_initial_interference(s, m.require("initial"));
  return s;
}

Goal Loader::goal(const Field& f) const {
  const MapView m(*this, f, {"rotation_deg", "translation", "tolerance_deg"});
  Goal g;
  g.rotation = degrees(m.require("rotation_deg"));
  if (const auto t = m.get("translation")) {
    const std::array<double, 2> v = reals<2>(*t);
    g.translation = Vec2(v[0], v[1]);
  }
  if (const auto t = m.get("tolerance_deg")) g.tolerance = degrees(*t);
  if (!(g.tolerance > 0.0)) {
    fail(*m.get("tolerance_deg"), "must be > 0, got " + m.get("tolerance_deg")->node->value);
  }
  return g;
}

PlannerSettings Loader::planner(const Field& f) const {
  const MapView m(*this, f, {"max_stages", "min_epsilon", "seed", "budget"});
  PlannerSettings p;
  if (const auto k = m.get("max_stages")) p.max_stages = static_cast<int>(integer(*k, 1, 1000));
  if (const auto e = m.get("min_epsilon")) p.min_epsilon = real(*e, Sign::non_negative);
  if (const auto k = m.get("seed")) p.seed = static_cast<std::uint32_t>(integer(*k, 0, kMaxSeed));
  if (const auto k = m.get("budget")) p.budget = static_cast<long>(integer(*k, 1, kMaxSteps));
  return p;
}

Task Loader::read_task(const YNode& root) const {
  const Field top{&root, root.line, ""};
  const MapView m(*this, top,
                  {"object", "mu", "hand", "initial", "integrator", "clearance_threshold",
                   "curve_tolerance", "frames", "goal", "planner", "phases"});
  if (m.has("phases")) fail(*m.get("phases"), "a task has no phases: the planner finds them");
  Task t;
  const std::vector<std::optional<Field>> initial_u = common(m, t.scenario, true);
  t.initial_given = !t.scenario.initial.empty();
  t.goal = goal(m.require("goal"));
  if (const auto p = m.get("planner")) t.planner = planner(*p);
  check_curve(m, t.scenario);
  if (t.initial_given) {
    check_reach(t.scenario, initial_u, {});
    check_initial_interference(t.scenario, m.require("initial"));
  }
  return t;
}

// The entry `key` of a map that has been read already (so it is there), at its key's line.
Field entry(const Field& map, std::string_view key) {
  const std::vector<YNode>& items = map.node->items;
  for (std::size_t i = 0; i + 1 < items.size(); i += 2) {
    if (items[i].value == key) return Field{&items[i + 1], items[i].line, join(map.path, key)};
  }
  return map;
}

}  // namespace internal

namespace {

using internal::Loader;

// The YAML tree of a scenario or task file, its refusals reported as the loader's.
internal::YNode tree(const Loader& loader, const std::string& yaml_text) {
  try {
    return internal::parse_tree(yaml_text);
  } catch (const internal::TreeRefusal& r) {
    loader.fail(r.line, r.path, r.what);
  }
}

// The text of a scenario or task file (at most internal::kMaxBytes), or an InputError naming it.
std::string read_text(const std::string& path, const char* what) {
  std::string text;
  switch (read_bounded(path, internal::kMaxBytes, text)) {
    case ReadStatus::ok:
      break;
    case ReadStatus::is_directory:
      throw InputError(escape_control(path + ": is a directory, not a " + what + " file"));
    case ReadStatus::cannot_open:
      throw InputError(escape_control(path + ": cannot open the " + what + " file"));
    case ReadStatus::read_error:
      throw InputError(escape_control(path + ": cannot read the " + what + " file"));
  }
  return text;
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& source) {
  const Loader loader(source);
  return loader.read(tree(loader, yaml_text));
}

Task parse_task(const std::string& yaml_text, const std::string& source) {
  const Loader loader(source);
  return loader.read_task(tree(loader, yaml_text));
}

Task load_task(const std::string& path) { return parse_task(read_text(path, "task"), path); }

std::vector<double> placement_phi3_candidates(const FingerPlacement& p, double normal) {
  if (!p.choose_phi3) return {p.phi3};
  constexpr int kSteps = 12;  // 5° steps up to ±60°
  std::vector<double> out;
  out.reserve(2 * kSteps + 1);
  for (int k = -kSteps; k <= kSteps; ++k) out.push_back(normal + k * (kTwoPi / 72.0));
  return out;
}

Scenario load_scenario(const std::string& path) {
  return parse_scenario(read_text(path, "scenario"), path);
}

}  // namespace fingergait::sim
