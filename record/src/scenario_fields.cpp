// The tables of a scenario's maps but the phases (scenario_fields.h): the top level (the
// fields a document extending a scenario shares, yaml_fields.h: scenario_top_fields, and
// phases), hand, hand.fingers[i], initial, initial.fingers[i] and its contact, integrator and
// load.
#include "scenario_fields.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/grasp_modes.h"
#include "fingergait/core/io.h"
#include "fingergait/sim/hand.h"

namespace fingergait::record::internal {
namespace {

// ---- integrator: the CVODE settings (model.h: IntegratorSettings) ----

constexpr std::array<FieldSpec<IntegratorSettings>, 9> kIntegratorFields{{
    {.key = "method",
     .read =
         [](const Loader& l, const Field& f, IntegratorSettings& s) {
           const std::string name = l.text(f);
           if (name == "adams") {
             s.method = IntegratorSettings::Method::adams;
           } else if (name == "bdf") {
             s.method = IntegratorSettings::Method::bdf;
           } else {
             l.fail(f, "must be adams or bdf, got " + shown(name));
           }
         },
     .write = [](const IntegratorSettings& s) -> std::string {
       return s.method == IntegratorSettings::Method::bdf ? "bdf" : "adams";
     }},
    {.key = "rtol",
     .read =
         [](const Loader& l, const Field& f, IntegratorSettings& s) {
           s.rtol = l.real(f, Sign::positive);
           if (s.rtol > kMaxRtol) l.fail(f, "must be in (0, 0.1], got " + f.node->value);
         },
     .write = [](const IntegratorSettings& s) { return fmt(s.rtol); }},
    {.key = "atol",
     .read =
         [](const Loader& l, const Field& f, IntegratorSettings& s) {
           s.atol = l.real(f, Sign::positive);
           if (s.atol < kMinAtol)
             l.fail(f,
                    "below 1e-30 is absurd for an absolute tolerance, got '" + f.node->value + "'");
         },
     .write = [](const IntegratorSettings& s) { return fmt(s.atol); }},
    {.key = "max_steps",
     .read =
         [](const Loader& l, const Field& f, IntegratorSettings& s) {
           s.max_steps = static_cast<long>(l.integer(f, 1, kMaxSteps));
         },
     .write = [](const IntegratorSettings& s) { return std::to_string(s.max_steps); }},
    // CVODE's step bounds (0: none) and per-step limits.
    {.key = "min_step",
     .read = [](const Loader& l, const Field& f,
                IntegratorSettings& s) { s.min_step = l.real(f, Sign::non_negative); },
     .write = [](const IntegratorSettings& s) { return fmt(s.min_step); }},
    {.key = "max_step",
     .read = [](const Loader& l, const Field& f,
                IntegratorSettings& s) { s.max_step = l.real(f, Sign::non_negative); },
     .write = [](const IntegratorSettings& s) { return fmt(s.max_step); }},
    {.key = "max_error_test_failures",
     .read =
         [](const Loader& l, const Field& f, IntegratorSettings& s) {
           s.max_error_test_failures = static_cast<int>(l.integer(f, 1, 1000));
         },
     .write =
         [](const IntegratorSettings& s) { return std::to_string(s.max_error_test_failures); }},
    {.key = "max_convergence_failures",
     .read =
         [](const Loader& l, const Field& f, IntegratorSettings& s) {
           s.max_convergence_failures = static_cast<int>(l.integer(f, 1, 1000));
         },
     .write =
         [](const IntegratorSettings& s) { return std::to_string(s.max_convergence_failures); }},
    {.key = "max_nonlinear_iterations",
     .read =
         [](const Loader& l, const Field& f, IntegratorSettings& s) {
           s.max_nonlinear_iterations = static_cast<int>(l.integer(f, 1, 1000));
         },
     .write =
         [](const IntegratorSettings& s) { return std::to_string(s.max_nonlinear_iterations); }},
}};

constexpr std::array<MapRule<IntegratorSettings>, 1> kIntegratorRules{{
    {.before = {},
     .check =
         [](const Loader& l, const MapView& m, IntegratorSettings& s) {
           if (s.max_step > 0.0 && s.min_step > s.max_step) {
             l.fail(*m.get("min_step"), "must not exceed max_step (" + format_double(s.max_step) +
                                            "), got " + format_double(s.min_step));
           }
         }},
}};

constexpr MapSpec<IntegratorSettings> kIntegratorMap{kIntegratorFields, kIntegratorRules};

// ---- hand.fingers[i] (model.h: FingerModel; tip_radius and link_width default to the hand's) ----

constexpr std::array<FieldSpec<FingerModel>, 7> kFingerFields{{
    {.key = "base",
     .read =
         [](const Loader& l, const Field& f, FingerModel& m) {
           const std::array<double, 3> base = l.reals<3>(f);
           m.X_WB = Pose2{Vec2(base[0], base[1]), base[2] * kDegToRad};
         },
     .write = [](const FingerModel& m) { return pose(m.X_WB); },
     .required = true},
    {.key = "links",
     .read = [](const Loader& l, const Field& f,
                FingerModel& m) { m.links = l.reals<3>(f, Sign::size); },
     .write =
         [](const FingerModel& m) {
           return list_of({fmt(m.links[0]), fmt(m.links[1]), fmt(m.links[2])});
         },
     .required = true},
    {.key = "tip_radius",
     .read = [](const Loader& l, const Field& f,
                FingerModel& m) { m.tip_radius = l.real(f, Sign::size); },
     .write = [](const FingerModel& m) { return fmt(m.tip_radius); }},
    {.key = "link_width",
     .read = [](const Loader& l, const Field& f,
                FingerModel& m) { m.link_width = l.real(f, Sign::size); },
     .write = [](const FingerModel& m) { return fmt(m.link_width); }},
    {.key = "joint_limits_deg",
     .read =
         [](const Loader& l, const Field& f, FingerModel& m) {
           const std::vector<Field> joints = l.list(f);
           if (joints.size() != 3) {
             l.fail(f, "must be a list of 3 entries, [lo, hi] or null per joint, got " +
                           std::to_string(joints.size()));
           }
           for (std::size_t j = 0; j < 3; ++j) {
             if (joints[j].node->kind == YNode::Kind::null) continue;
             const std::array<double, 2> lo_hi = l.angles<2>(joints[j]);
             if (!(lo_hi[0] < lo_hi[1])) {
               l.fail(joints[j], "lower limit must be < upper limit, got [" +
                                     joints[j].node->items[0].value + ", " +
                                     joints[j].node->items[1].value + "]");
             }
             m.limits[j] = JointLimits{lo_hi[0], lo_hi[1]};
           }
         },
     .write =
         [](const FingerModel& m) {
           std::string limits[3];
           for (std::size_t j = 0; j < 3; ++j) {
             limits[j] = m.limits[j] ? list_of({format_degrees(m.limits[j]->lower),
                                                format_degrees(m.limits[j]->upper)})
                                     : "null";
           }
           return list_of({limits[0], limits[1], limits[2]});
         }},
    // The hand's limits against a load (model.h); written only where set.
    {.key = "max_normal_force",
     .read = [](const Loader& l, const Field& f,
                FingerModel& m) { m.max_normal_force = l.real(f, Sign::positive); },
     .write = [](const FingerModel& m) { return fmt(*m.max_normal_force); },
     .written = [](const FingerModel& m) { return m.max_normal_force.has_value(); }},
    {.key = "max_joint_torque",
     .read = [](const Loader& l, const Field& f,
                FingerModel& m) { m.max_joint_torque = l.real(f, Sign::positive); },
     .write = [](const FingerModel& m) { return fmt(*m.max_joint_torque); },
     .written = [](const FingerModel& m) { return m.max_joint_torque.has_value(); }},
}};

constexpr MapSpec<FingerModel> kFingerMap{kFingerFields};

// ---- hand: the fingers and the defaults of their tip_radius and link_width ----

// What hand is read into: the model, and the finger defaults its fingers start from.
struct HandRead {
  Model& model;
  FingerModel defaults;
};

constexpr std::array<FieldSpec<HandRead, Model>, 6> kHandFields{{
    // Defaults of every finger's own keys: written out per finger, not here.
    {.key = "tip_radius",
     .read = [](const Loader& l, const Field& f,
                HandRead& h) { h.defaults.tip_radius = l.real(f, Sign::size); }},
    {.key = "link_width",
     .read = [](const Loader& l, const Field& f,
                HandRead& h) { h.defaults.link_width = l.real(f, Sign::size); }},
    {.key = "max_normal_force",
     .read = [](const Loader& l, const Field& f,
                HandRead& h) { h.defaults.max_normal_force = l.real(f, Sign::positive); }},
    {.key = "max_joint_torque",
     .read = [](const Loader& l, const Field& f,
                HandRead& h) { h.defaults.max_joint_torque = l.real(f, Sign::positive); }},
    {.key = "self_interference",
     .read = [](const Loader& l, const Field& f,
                HandRead& h) { h.model.self_interference = l.boolean(f); },
     .write = [](const Model& m) -> std::string { return m.self_interference ? "true" : "false"; }},
    {.key = "fingers",
     .read =
         [](const Loader& l, const Field& f, HandRead& h) {
           const std::vector<Field> items = l.list(f);
           if (items.empty()) l.fail(f, "needs at least one finger");
           if (items.size() > static_cast<std::size_t>(kMaxContacts)) {
             l.fail(f, "has " + std::to_string(items.size()) + " fingers; at most " +
                           std::to_string(kMaxContacts) + " (the contact modes' bit masks)");
           }
           // self_interference is read before fingers (the table's order): it sets the fold
           // limit of every finger (model.h).
           for (const Field& item : items) {
             FingerModel finger = h.defaults;
             read_map(l, item, kFingerMap, finger);
             if (!h.model.self_interference) finger.fold_limit.reset();
             for (std::size_t j = 1; j < 3; ++j) {
               if (!finger.fold_limit || !finger.limits[j]) continue;
               const int sides = fold_sides(*finger.limits[j], *finger.fold_limit);
               if (sides == 1) continue;
               l.fail(item,
                      "joint " + std::to_string(j + 1) + "'s limits [" +
                          format_degrees(finger.limits[j]->lower) + "°, " +
                          format_degrees(finger.limits[j]->upper) + "°] " +
                          (sides == 0 ? "lie wholly past its fold limit of ±"
                                      : "span its fold at ±180°, beyond the fold limit of ±") +
                          format_degrees(sim::kFoldLimit) +
                          "° (the links would fold through each other; "
                          "hand.self_interference: false lifts it)");
             }
             h.model.fingers.push_back(finger);
           }
         },
     .write = [](const Model& m) { return block_list_of(kFingerMap, m.fingers); },
     .required = true,
     .block = true},
}};

constexpr MapSpec<HandRead, Model> kHandMap{kHandFields};

// ---- initial.fingers[i] and its contact (scenario.h: FingerPlacement) ----

// What an initial finger is read into: its placement and, in contact, where u was given.
struct InitialFinger {
  FingerPlacement placement;
  std::optional<Field> u;
};

constexpr std::array<FieldSpec<InitialFinger, FingerPlacement>, 3> kContactFields{{
    {.key = "u",
     .read =
         [](const Loader& l, const Field& f, InitialFinger& i) {
           i.u = f;
           i.placement.u = l.contact_u(f);
         },
     .write = [](const FingerPlacement& p) { return fmt(*p.u); },
     .required = true},
    // Link 3's angle and the elbow; left out, the engine chooses them (FingerPlacement).
    {.key = "phi3_deg",
     .read = [](const Loader& l, const Field& f,
                InitialFinger& i) { i.placement.phi3 = l.degrees(f); },
     .write = [](const FingerPlacement& p) { return format_degrees(p.phi3); },
     .absent = [](const Loader&, const MapView&,
                  InitialFinger& i) { i.placement.choose_phi3 = true; },
     .written = [](const FingerPlacement& p) { return !p.choose_phi3; }},
    {.key = "elbow",
     .read = [](const Loader& l, const Field& f,
                InitialFinger& i) { i.placement.elbow = l.elbow(f); },
     .write = [](const FingerPlacement& p) { return std::to_string(p.elbow); },
     .absent = [](const Loader&, const MapView&,
                  InitialFinger& i) { i.placement.choose_elbow = i.placement.choose_phi3; },
     .written = [](const FingerPlacement& p) { return !p.choose_elbow; }},
}};

constexpr MapSpec<InitialFinger, FingerPlacement> kContactMap{kContactFields};

constexpr std::array<FieldSpec<InitialFinger, FingerPlacement>, 2> kInitialFingerFields{{
    {.key = "contact",
     .read = [](const Loader& l, const Field& f,
                InitialFinger& i) { read_map(l, f, kContactMap, i); },
     .write = [](const FingerPlacement& p) { return flow_map(kContactMap, p); },
     .written = [](const FingerPlacement& p) { return p.u.has_value(); }},
    {.key = "joints_deg",
     .read = [](const Loader& l, const Field& f,
                InitialFinger& i) { i.placement.joints = l.angles<3>(f); },
     .write =
         [](const FingerPlacement& p) {
           return degrees3(p.joints.value_or(std::array<double, 3>{}));
         },
     .written = [](const FingerPlacement& p) { return !p.u; }},
}};

// Exactly one of contact and joints_deg.
constexpr std::array<MapRule<InitialFinger>, 1> kInitialFingerRules{{
    {.before = "contact",
     .check =
         [](const Loader& l, const MapView& m, InitialFinger&) {
           const bool contact = m.has("contact");
           const bool joints = m.has("joints_deg");
           if (contact && joints) l.fail(m.field(), "give either contact or joints_deg, not both");
           if (!contact && !joints) {
             l.fail(m.field(), "needs contact: {u, phi3_deg, elbow} or joints_deg: [q1, q2, q3]");
           }
         }},
}};

constexpr MapSpec<InitialFinger, FingerPlacement> kInitialFingerMap{kInitialFingerFields,
                                                                    kInitialFingerRules};

// ---- initial: the object's pose and each finger's placement ----

constexpr std::array<FieldSpec<ScenarioRead, Scenario>, 2> kInitialFields{{
    {.key = "pose",
     .read =
         [](const Loader& l, const Field& f, ScenarioRead& d) {
           const std::array<double, 3> X = l.reals<3>(f);
           d.scenario.initial_pose = Pose2{Vec2(X[0], X[1]), X[2] * kDegToRad};
         },
     .write = [](const Scenario& s) { return pose(s.initial_pose); },
     .required = true},
    // Required but where the document lets it be left out (a planning task: the planner may
    // choose the initial grasp).
    {.key = "fingers",
     .read =
         [](const Loader& l, const Field& f, ScenarioRead& d) {
           Scenario& s = d.scenario;
           const std::vector<Field> items = l.list(f);
           if (items.size() != s.model.fingers.size()) {
             l.fail(f, "has " + std::to_string(items.size()) +
                           (items.size() == 1 ? " entry" : " entries") + " but hand.fingers has " +
                           std::to_string(s.model.fingers.size()) + "; give one per finger");
           }
           for (const Field& item : items) {
             InitialFinger finger;
             read_map(l, item, kInitialFingerMap, finger);
             s.initial.push_back(finger.placement);
             d.initial_u.push_back(finger.u);
           }
           // No two initial contacts at the same place on the object.
           for (std::size_t j = 0; j < s.initial.size(); ++j) {
             if (!s.initial[j].u) continue;
             for (std::size_t i = 0; i < j; ++i) {
               if (!s.initial[i].u) continue;
               const double du =
                   std::abs(wrap_parameter(*s.initial[j].u) - wrap_parameter(*s.initial[i].u));
               if (std::min(du, kTwoPi - du) < kCoincidentU) {
                 l.fail(*d.initial_u[j],
                        "coincides with the contact of finger " + std::to_string(i + 1));
               }
             }
           }
         },
     .write = [](const Scenario& s) { return block_list_of(kInitialFingerMap, s.initial); },
     .absent =
         [](const Loader&, const MapView& m, ScenarioRead& d) {
           if (!d.fingers_optional) m.require("fingers");
         },
     .block = true},
}};

constexpr MapSpec<ScenarioRead, Scenario> kInitialMap{kInitialFields};

// ---- load: the external wrenches (model.h: Load) ----

// What a load entry is read into: the load, and which keys it gave.
struct LoadRead {
  Load load;
  bool force = false, torque = false, gravity = false, mass = false;
};

constexpr std::array<FieldSpec<LoadRead, Load>, 4> kLoadFields{{
    {.key = "force",
     .read =
         [](const Loader& l, const Field& f, LoadRead& r) {
           const std::array<double, 2> v = l.reals<2>(f);
           r.load.force = Vec2(v[0], v[1]);
           r.force = true;
         },
     .write = [](const Load& load) { return vec2(load.force); },
     .written = [](const Load& load) { return !load.gravity; }},
    {.key = "torque",
     .read =
         [](const Loader& l, const Field& f, LoadRead& r) {
           r.load.torque = l.real(f);
           r.torque = true;
         },
     .write = [](const Load& load) { return fmt(load.torque); },
     .written = [](const Load& load) { return !load.gravity; }},
    {.key = "gravity",
     .read =
         [](const Loader& l, const Field& f, LoadRead& r) {
           const std::array<double, 2> v = l.reals<2>(f);
           r.load.gravity = Vec2(v[0], v[1]);
           r.gravity = true;
         },
     .write = [](const Load& load) { return vec2(*load.gravity); },
     .written = [](const Load& load) { return load.gravity.has_value(); }},
    {.key = "mass",
     .read =
         [](const Loader& l, const Field& f, LoadRead& r) {
           r.load.mass = l.real(f, Sign::positive);
           r.mass = true;
         },
     .write = [](const Load& load) { return fmt(load.mass); },
     .written = [](const Load& load) { return load.gravity.has_value(); }},
}};

constexpr MapSpec<LoadRead, Load> kLoadMap{kLoadFields};

void read_loads(const Loader& l, const Field& f, Model& model) {
  for (const Field& item : l.list(f)) {
    LoadRead r;
    read_map(l, item, kLoadMap, r);
    if ((r.force || r.torque) == (r.gravity || r.mass))
      l.fail(item, "must be {force: [fx, fy], torque: t} or {gravity: [gx, gy], mass: m}");
    if (r.gravity != r.mass) l.fail(item, "a gravity entry needs both gravity and mass");
    model.loads.push_back(r.load);
  }
}

std::string loads_written(const std::vector<Load>& loads) {
  std::vector<std::string> items;
  for (const Load& load : loads) items.push_back(flow_map(kLoadMap, load));
  return list_of(items);
}

// ---- the top level ----

using TopField = FieldSpec<ScenarioRead, Scenario>;

// The fields a scenario and a document extending it share, in both files' order.
constexpr std::array<TopField, 9> kSharedTopFields{{
    {.key = "object",
     .read = [](const Loader& l, const Field& f,
                ScenarioRead& d) { d.scenario.model.curve = l.object(f); },
     .write =
         [](const Scenario& s) {
           return yaml_string(s.model.curve ? s.model.curve->spec() : std::string());
         },
     .required = true},
    {.key = "mu",
     .read =
         [](const Loader& l, const Field& f, ScenarioRead& d) {
           double& mu = d.scenario.model.mu;
           mu = l.real(f, Sign::positive);
           if (mu > kMaxMu) {
             l.fail(f,
                    "above 10 is not a friction coefficient (a percent? write 0.3 for 30 %), got " +
                        f.node->value);
           }
         },
     .write = [](const Scenario& s) { return fmt(s.model.mu); },
     .required = true},
    {.key = "hand",
     .read =
         [](const Loader& l, const Field& f, ScenarioRead& d) {
           HandRead hand{d.scenario.model, FingerModel{}};
           read_map(l, f, kHandMap, hand);
         },
     .write = [](const Scenario& s) { return block_map(kHandMap, s.model); },
     .required = true,
     .block = true},
    {.key = "load",
     .read = [](const Loader& l, const Field& f,
                ScenarioRead& d) { read_loads(l, f, d.scenario.model); },
     .write = [](const Scenario& s) { return loads_written(s.model.loads); },
     .written = [](const Scenario& s) { return !s.model.loads.empty(); }},
    {.key = "initial",
     .read = [](const Loader& l, const Field& f,
                ScenarioRead& d) { read_map(l, f, kInitialMap, d); },
     .write = [](const Scenario& s) { return block_map(kInitialMap, s); },
     .required = true,
     .block = true},
    {.key = "integrator",
     .read = [](const Loader& l, const Field& f,
                ScenarioRead& d) { read_map(l, f, kIntegratorMap, d.scenario.model.integrator); },
     .write = [](const Scenario& s) { return flow_map(kIntegratorMap, s.model.integrator); }},
    {.key = "clearance_threshold",
     .read =
         [](const Loader& l, const Field& f, ScenarioRead& d) {
           d.scenario.model.clearance_threshold = l.real(f, Sign::non_negative);
         },
     .write = [](const Scenario& s) { return fmt(s.model.clearance_threshold); }},
    {.key = "curve_tolerance",
     .read = [](const Loader& l, const Field& f,
                ScenarioRead& d) { d.scenario.model.curve_tolerance = l.real(f, Sign::positive); },
     .write = [](const Scenario& s) { return fmt(s.model.curve_tolerance); }},
    {.key = "frames",
     .read =
         [](const Loader& l, const Field& f, ScenarioRead& d) {
           d.scenario.frames = static_cast<int>(l.integer(f, 1, kMaxFrames));
         },
     .write = [](const Scenario& s) { return std::to_string(s.frames); }},
}};

template <std::size_t N, std::size_t M>
constexpr std::array<TopField, N + M> concat(const std::array<TopField, N>& a,
                                             const std::array<TopField, M>& b) {
  std::array<TopField, N + M> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = a[i];
  for (std::size_t i = 0; i < M; ++i) out[N + i] = b[i];
  return out;
}

// A scenario: the shared fields and its phases.
constexpr TopField kPhasesField{
    .key = "phases",
    .read =
        [](const Loader& l, const Field& f, ScenarioRead& d) {
          Scenario& s = d.scenario;
          const std::vector<Field> items = l.list(f);
          if (items.empty()) l.fail(f, "is empty; give at least one roll or gait");
          for (const Field& item : items) {
            PhaseRead<Phase> phase{.finger_count = s.model.fingers.size(), .mu = s.model.mu};
            read_map(l, item, kPhaseMap, phase);
            s.phases.push_back(phase.phase);
          }
        },
    .write = [](const Scenario& s) { return block_list_of(kPhaseMap, s.phases); },
    .required = true,
    .block = true};

constexpr std::array<TopField, 10> kScenarioTopFields =
    concat(kSharedTopFields, std::array<TopField, 1>{kPhasesField});

}  // namespace

const MapSpec<ScenarioRead, Scenario> kScenarioMap{kScenarioTopFields};

}  // namespace fingergait::record::internal

namespace fingergait::record::yaml {

static_assert(internal::kSharedTopFields.size() == kScenarioTopFieldCount);
std::span<const FieldSpec<ScenarioRead, sim::Scenario>> scenario_top_fields() {
  return internal::kSharedTopFields;
}

}  // namespace fingergait::record::yaml
