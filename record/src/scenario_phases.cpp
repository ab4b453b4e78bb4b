// The tables of a phase entry and of each kind of phase (scenario_fields.h; scenario.h:
// RollPhase, GaitPhase, SlidePhase). A phase entry is a map with one key, the kind, whose value is
// a flow map of that kind's fields: "- roll: {rotation_deg: 24, ...}".
//
// A new kind of phase: its struct in scenario.h's Phase variant; its fields as a table here,
// FieldSpec<PhaseRead<P>, P> (PhaseRead carries the finger count, for a finger index, and
// the scenario's mu); and its entry phase_kind<P, kPMap>("name") in kPhaseKinds. The loader
// and the writer then read and write it, and the entry's message when no kind is given
// names it.
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/io.h"
#include "scenario_fields.h"

namespace fingergait::record::internal {
namespace {

// A point [x, y]; a roll's or a slide's `until` (end or event), read and written.
Vec2 point2(const Loader& l, const Field& f) {
  const std::array<double, 2> v = l.reals<2>(f);
  return Vec2(v[0], v[1]);
}
RollPhase::Until until_of(const Loader& l, const Field& f) {
  const std::string name = l.text(f);
  if (name == "event") return RollPhase::Until::event;
  if (name != "end") l.fail(f, "must be end or event, got " + shown(name));
  return RollPhase::Until::end;
}
std::string until_text(RollPhase::Until until) {
  return until == RollPhase::Until::event ? "event" : "end";
}

// ---- the object's motion: a roll's, and a slide's (SlidePhase::motion) ----

RollPhase& motion_of(RollPhase& p) { return p; }
const RollPhase& motion_of(const RollPhase& p) { return p; }
RollPhase& motion_of(SlidePhase& p) { return p.motion; }
const RollPhase& motion_of(const SlidePhase& p) { return p.motion; }

// Each field of the motion once, for the tables of both kinds.
template <class P>
constexpr FieldSpec<PhaseRead<P>, P> kRotationField{
    .key = "rotation_deg",
    .read = [](const Loader& l, const Field& f,
               PhaseRead<P>& r) { motion_of(r.phase).rotation = l.degrees(f); },
    .write = [](const P& p) { return format_degrees(motion_of(p).rotation); }};
template <class P>
constexpr FieldSpec<PhaseRead<P>, P> kCenterField{
    .key = "center",
    .read = [](const Loader& l, const Field& f,
               PhaseRead<P>& r) { motion_of(r.phase).center = point2(l, f); },
    .write = [](const P& p) { return vec2(motion_of(p).center); }};
template <class P>
constexpr FieldSpec<PhaseRead<P>, P> kTranslationField{
    .key = "translation",
    .read = [](const Loader& l, const Field& f,
               PhaseRead<P>& r) { motion_of(r.phase).translation = point2(l, f); },
    .write = [](const P& p) { return vec2(motion_of(p).translation); }};
template <class P>
constexpr FieldSpec<PhaseRead<P>, P> kDurationField{
    .key = "duration",
    .read = [](const Loader& l, const Field& f,
               PhaseRead<P>& r) { motion_of(r.phase).duration = l.real(f, Sign::size); },
    .write = [](const P& p) { return fmt(motion_of(p).duration); }};
template <class P>
constexpr FieldSpec<PhaseRead<P>, P> kRollingWeightField{
    .key = "rolling_weight",
    .read =
        [](const Loader& l, const Field& f, PhaseRead<P>& r) {
          motion_of(r.phase).rolling_weight = l.real(f, Sign::non_negative);
        },
    .write = [](const P& p) { return fmt(motion_of(p).rolling_weight); }};
template <class P>
constexpr FieldSpec<PhaseRead<P>, P> kUntilField{
    .key = "until",
    .read = [](const Loader& l, const Field& f,
               PhaseRead<P>& r) { motion_of(r.phase).until = until_of(l, f); },
    .write = [](const P& p) { return until_text(motion_of(p).until); }};

// ---- roll ----

using RollRead = PhaseRead<RollPhase>;

constexpr std::array<FieldSpec<RollRead, RollPhase>, 6> kRollFields{{
    kRotationField<RollPhase>,
    kCenterField<RollPhase>,
    kTranslationField<RollPhase>,
    kDurationField<RollPhase>,
    kRollingWeightField<RollPhase>,
    kUntilField<RollPhase>,
}};

constexpr MapSpec<RollRead, RollPhase> kRollMap{kRollFields};

// ---- gait ----

using GaitRead = PhaseRead<GaitPhase>;

// A list of the texts of `items`, each written by `write`.
template <class T, class Write>
std::string list_written(const std::vector<T>& items, Write write) {
  std::vector<std::string> texts;
  for (const T& item : items) texts.push_back(write(item));
  return list_of(texts);
}

constexpr std::array<FieldSpec<GaitRead, GaitPhase>, 12> kGaitFields{{
    {.key = "finger",
     .read =
         [](const Loader& l, const Field& f, GaitRead& g) {
           g.phase.finger =
               static_cast<int>(l.integer(f, 1, static_cast<long long>(g.finger_count))) - 1;
         },
     .write = [](const GaitPhase& g) { return std::to_string(g.finger + 1); },
     .required = true},
    // The target: in contact at u (phi3_deg and elbow as for an initial contact), or, with
    // u null, parked at joints_deg.
    {.key = "u",
     .read =
         [](const Loader& l, const Field& f, GaitRead& g) {
           if (f.node->kind != YNode::Kind::null) g.phase.target.u = l.contact_u(f);
         },
     .write = [](const GaitPhase& g) { return g.target.u ? fmt(*g.target.u) : "null"; }},
    {.key = "phi3_deg",
     .read = [](const Loader& l, const Field& f,
                GaitRead& g) { g.phase.target.phi3 = l.degrees(f); },
     .write = [](const GaitPhase& g) { return format_degrees(g.target.phi3); },
     .absent =
         [](const Loader&, const MapView&, GaitRead& g) {
           if (g.phase.target.u) g.phase.target.choose_phi3 = true;
         },
     .written = [](const GaitPhase& g) { return g.target.u && !g.target.choose_phi3; }},
    {.key = "elbow",
     .read = [](const Loader& l, const Field& f,
                GaitRead& g) { g.phase.target.elbow = l.elbow(f); },
     .write = [](const GaitPhase& g) { return std::to_string(g.target.elbow); },
     .absent =
         [](const Loader&, const MapView&, GaitRead& g) {
           if (g.phase.target.u) g.phase.target.choose_elbow = g.phase.target.choose_phi3;
         },
     .written = [](const GaitPhase& g) { return g.target.u && !g.target.choose_elbow; }},
    {.key = "joints_deg",
     .read = [](const Loader& l, const Field& f,
                GaitRead& g) { g.phase.target.joints = l.angles<3>(f); },
     .write =
         [](const GaitPhase& g) {
           return degrees3(g.target.joints.value_or(std::array<double, 3>{}));
         },
     .written = [](const GaitPhase& g) { return !g.target.u; }},
    {.key = "duration",
     .read = [](const Loader& l, const Field& f,
                GaitRead& g) { g.phase.duration = l.real(f, Sign::size); },
     .write = [](const GaitPhase& g) { return fmt(g.duration); }},
    {.key = "lift",
     .read = [](const Loader& l, const Field& f,
                GaitRead& g) { g.phase.lift = l.real(f, Sign::non_negative); },
     .write = [](const GaitPhase& g) { return fmt(g.lift); }},
    {.key = "settle",
     .read = [](const Loader& l, const Field& f,
                GaitRead& g) { g.phase.settle = l.real(f, Sign::non_negative); },
     .write = [](const GaitPhase& g) { return fmt(g.settle); }},
    {.key = "samples",
     .read = [](const Loader& l, const Field& f,
                GaitRead& g) { g.phase.samples = static_cast<int>(l.integer(f, 1, kMaxSamples)); },
     .write = [](const GaitPhase& g) { return std::to_string(g.samples); }},
    // The waypoints of the transfer: tip-centre positions in O, or joint postures; each
    // list written only when it has points, after the other fields.
    {.key = "via",
     .read =
         [](const Loader& l, const Field& f, GaitRead& g) {
           for (const Field& item : l.list(f)) {
             const std::array<double, 2> p = l.reals<2>(item);
             g.phase.via.emplace_back(p[0], p[1]);
           }
         },
     .write = [](const GaitPhase& g) { return list_written(g.via, vec2); },
     .written = [](const GaitPhase& g) { return !g.via.empty(); },
     .write_last = true},
    {.key = "via_joints_deg",
     .read =
         [](const Loader& l, const Field& f, GaitRead& g) {
           for (const Field& item : l.list(f)) g.phase.via_joints.push_back(l.angles<3>(item));
         },
     .write = [](const GaitPhase& g) { return list_written(g.via_joints, degrees3); },
     .written = [](const GaitPhase& g) { return !g.via_joints.empty(); },
     .write_last = true},
    {.key = "seed",
     .read =
         [](const Loader& l, const Field& f, GaitRead& g) {
           g.phase.seed = static_cast<std::uint32_t>(l.integer(f, 0, kMaxSeed));
         },
     .write = [](const GaitPhase& g) { return std::to_string(g.seed); }},
}};

constexpr std::array<MapRule<GaitRead>, 2> kGaitRules{{
    // Exactly one target: a contact u (u given, not null) or joints_deg; phi3_deg and elbow
    // only with a contact.
    {.before = "u",
     .check =
         [](const Loader& l, const MapView& m, GaitRead&) {
           const auto u = m.get("u");
           const bool to_contact = u && u->node->kind != YNode::Kind::null;
           const auto joints = m.get("joints_deg");
           if (to_contact && joints) l.fail(*joints, "give either u or joints_deg, not both");
           if (to_contact) return;
           if (!joints) {
             l.fail(m.field().line, join(m.field().path, "u"),
                    "missing: give u (the new contact) or u: null with joints_deg (to park the "
                    "finger)");
           }
           for (const char* contact_only : {"phi3_deg", "elbow"}) {
             if (const auto extra = m.get(contact_only))
               l.fail(*extra, "only with a contact u, not with joints_deg");
           }
         }},
    // At most one of via and via_joints_deg.
    {.before = "via",
     .check =
         [](const Loader& l, const MapView& m, GaitRead&) {
           if (m.has("via")) {
             if (const auto via_joints = m.get("via_joints_deg"))
               l.fail(*via_joints, "give either via or via_joints_deg, not both");
           }
         }},
}};

constexpr MapSpec<GaitRead, GaitPhase> kGaitMap{kGaitFields, kGaitRules};

// ---- slide ----

using SlideRead = PhaseRead<SlidePhase>;

constexpr std::array<FieldSpec<SlideRead, SlidePhase>, 11> kSlideFields{{
    {.key = "finger",
     .read =
         [](const Loader& l, const Field& f, SlideRead& r) {
           r.phase.finger =
               static_cast<int>(l.integer(f, 1, static_cast<long long>(r.finger_count))) - 1;
         },
     .write = [](const SlidePhase& p) { return std::to_string(p.finger + 1); },
     .required = true},
    {.key = "u",
     .read = [](const Loader& l, const Field& f, SlideRead& r) { r.phase.u = l.contact_u(f); },
     .write = [](const SlidePhase& p) { return fmt(p.u); },
     .required = true},
    kDurationField<SlidePhase>,
    {.key = "normal_force",
     .read = [](const Loader& l, const Field& f,
                SlideRead& r) { r.phase.normal_force = l.real(f, Sign::non_negative); },
     .write = [](const SlidePhase& p) { return fmt(p.normal_force); }},
    {.key = "mu_kinetic",
     .read =
         [](const Loader& l, const Field& f, SlideRead& r) {
           r.phase.mu_kinetic = l.real(f, Sign::non_negative);
           if (r.phase.mu_kinetic > kMaxMu) {
             l.fail(f,
                    "above 10 is not a friction coefficient (a percent? write 0.3 for 30 %), "
                    "got " +
                        f.node->value);
           }
         },
     .write = [](const SlidePhase& p) { return fmt(p.mu_kinetic); },
     .absent = [](const Loader&, const MapView&, SlideRead& r) { r.phase.mu_kinetic = r.mu; }},
    kRotationField<SlidePhase>,
    kCenterField<SlidePhase>,
    kTranslationField<SlidePhase>,
    kRollingWeightField<SlidePhase>,
    kUntilField<SlidePhase>,
    {.key = "max_holding_force",
     .read =
         [](const Loader& l, const Field& f, SlideRead& r) {
           if (f.node->kind == YNode::Kind::null) {
             r.phase.max_holding_force.reset();
           } else {
             r.phase.max_holding_force = l.real(f, Sign::positive);
           }
         },
     .write = [](const SlidePhase& p) -> std::string {
       return p.max_holding_force ? fmt(*p.max_holding_force) : "null";
     }},
}};

constexpr MapSpec<SlideRead, SlidePhase> kSlideMap{kSlideFields};

// ---- a phase entry: one key, the kind ----

// The entry of kind P, keyed `key`, its value a flow map of kSpec.
template <class P, const MapSpec<PhaseRead<P>, P>& kSpec>
constexpr FieldSpec<PhaseRead<Phase>, Phase> phase_kind(std::string_view key) {
  return {.key = key,
          .read =
              [](const Loader& l, const Field& f, PhaseRead<Phase>& into) {
                PhaseRead<P> phase{.finger_count = into.finger_count, .mu = into.mu};
                read_map(l, f, kSpec, phase);
                into.phase = phase.phase;
              },
          .write = [](const Phase& from) { return flow_map(kSpec, std::get<P>(from)); },
          .written = [](const Phase& from) { return std::holds_alternative<P>(from); }};
}

constexpr std::array<FieldSpec<PhaseRead<Phase>, Phase>, 3> kPhaseKinds{{
    phase_kind<RollPhase, kRollMap>("roll"),
    phase_kind<GaitPhase, kGaitMap>("gait"),
    phase_kind<SlidePhase, kSlideMap>("slide"),
}};

// Exactly one kind: "must be one of roll: {...} or gait: {...}", "has both roll and gait".
constexpr std::array<MapRule<PhaseRead<Phase>>, 1> kPhaseRules{{
    {.before = kPhaseKinds.front().key,
     .check =
         [](const Loader& l, const MapView& m, PhaseRead<Phase>&) {
           if (m.size() == 1) return;
           std::vector<std::string> given;
           std::string kinds;
           for (std::size_t i = 0; i < kPhaseKinds.size(); ++i) {
             const std::string key(kPhaseKinds[i].key);
             if (m.has(key)) given.push_back(key);
             if (i > 0) kinds += i + 1 == kPhaseKinds.size() ? " or " : ", ";
             kinds += key + ": {...}";
           }
           if (given.empty()) l.fail(m.field(), "must be one of " + kinds);
           l.fail(m.field(),
                  "has both " + given[0] + " and " + given[1] + "; give one per phase entry");
         }},
}};

}  // namespace

const MapSpec<PhaseRead<Phase>, Phase> kPhaseMap{kPhaseKinds, kPhaseRules};

}  // namespace fingergait::record::internal
