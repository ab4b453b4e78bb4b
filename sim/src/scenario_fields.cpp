#include "scenario_fields.h"

#include <string>
#include <vector>

#include "fingergait/core/grasp_modes.h"
#include "fingergait/core/io.h"

namespace fingergait::sim::internal {

const std::array<FieldSpec<IntegratorSettings>, 9> kIntegratorFields{{
    {"method",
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
     [](const IntegratorSettings& s) -> std::string {
       return s.method == IntegratorSettings::Method::bdf ? "bdf" : "adams";
     }},
    {"rtol",
     [](const Loader& l, const Field& f, IntegratorSettings& s) {
       s.rtol = l.real(f, Sign::positive);
       if (s.rtol > kMaxRtol) l.fail(f, "must be in (0, 0.1], got " + f.node->value);
     },
     [](const IntegratorSettings& s) { return fmt(s.rtol); }},
    {"atol",
     [](const Loader& l, const Field& f, IntegratorSettings& s) {
       s.atol = l.real(f, Sign::positive);
     },
     [](const IntegratorSettings& s) { return fmt(s.atol); }},
    {"max_steps",
     [](const Loader& l, const Field& f, IntegratorSettings& s) {
       s.max_steps = static_cast<long>(l.integer(f, 1, kMaxSteps));
     },
     [](const IntegratorSettings& s) { return std::to_string(s.max_steps); }},
    // CVODE's step bounds (0: none) and per-step limits (model.h: IntegratorSettings).
    {"min_step",
     [](const Loader& l, const Field& f, IntegratorSettings& s) {
       s.min_step = l.real(f, Sign::non_negative);
     },
     [](const IntegratorSettings& s) { return fmt(s.min_step); }},
    {"max_step",
     [](const Loader& l, const Field& f, IntegratorSettings& s) {
       s.max_step = l.real(f, Sign::non_negative);
     },
     [](const IntegratorSettings& s) { return fmt(s.max_step); }},
    {"max_error_test_failures",
     [](const Loader& l, const Field& f, IntegratorSettings& s) {
       s.max_error_test_failures = static_cast<int>(l.integer(f, 1, 1000));
     },
     [](const IntegratorSettings& s) { return std::to_string(s.max_error_test_failures); }},
    {"max_convergence_failures",
     [](const Loader& l, const Field& f, IntegratorSettings& s) {
       s.max_convergence_failures = static_cast<int>(l.integer(f, 1, 1000));
     },
     [](const IntegratorSettings& s) { return std::to_string(s.max_convergence_failures); }},
    {"max_nonlinear_iterations",
     [](const Loader& l, const Field& f, IntegratorSettings& s) {
       s.max_nonlinear_iterations = static_cast<int>(l.integer(f, 1, 1000));
     },
     [](const IntegratorSettings& s) { return std::to_string(s.max_nonlinear_iterations); }},
}};

const std::array<FieldSpec<RollPhase>, 6> kRollFields{{
    {"rotation_deg",
     [](const Loader& l, const Field& f, RollPhase& r) { r.rotation = l.degrees(f); },
     [](const RollPhase& r) { return format_degrees(r.rotation); }},
    {"center",
     [](const Loader& l, const Field& f, RollPhase& r) {
       const std::array<double, 2> v = l.reals<2>(f);
       r.center = Vec2(v[0], v[1]);
     },
     [](const RollPhase& r) { return vec2(r.center); }},
    {"translation",
     [](const Loader& l, const Field& f, RollPhase& r) {
       const std::array<double, 2> v = l.reals<2>(f);
       r.translation = Vec2(v[0], v[1]);
     },
     [](const RollPhase& r) { return vec2(r.translation); }},
    {"duration",
     [](const Loader& l, const Field& f, RollPhase& r) { r.duration = l.real(f, Sign::size); },
     [](const RollPhase& r) { return fmt(r.duration); }},
    {"rolling_weight",
     [](const Loader& l, const Field& f, RollPhase& r) {
       r.rolling_weight = l.real(f, Sign::non_negative);
     },
     [](const RollPhase& r) { return fmt(r.rolling_weight); }},
    {"until",
     [](const Loader& l, const Field& f, RollPhase& r) {
       const std::string name = l.text(f);
       if (name == "end") {
         r.until = RollPhase::Until::end;
       } else if (name == "event") {
         r.until = RollPhase::Until::event;
       } else {
         l.fail(f, "must be end or event, got " + shown(name));
       }
     },
     [](const RollPhase& r) -> std::string {
       return r.until == RollPhase::Until::event ? "event" : "end";
     }},
}};

const std::array<FieldSpec<SlidePhase>, 11> kSlideFields{{
    {"finger",
     [](const Loader& l, const Field& f, SlidePhase& p) {
       p.finger = static_cast<int>(l.integer(f, 1, kMaxContacts)) - 1;
     },
     [](const SlidePhase& p) { return std::to_string(p.finger + 1); }, true},
    {"u", [](const Loader& l, const Field& f, SlidePhase& p) { p.u = l.contact_u(f); },
     [](const SlidePhase& p) { return fmt(p.u); }, true},
    {"duration",
     [](const Loader& l, const Field& f, SlidePhase& p) { p.duration = l.real(f, Sign::size); },
     [](const SlidePhase& p) { return fmt(p.duration); }},
    {"normal_force",
     [](const Loader& l, const Field& f, SlidePhase& p) {
       p.normal_force = l.real(f, Sign::non_negative);
     },
     [](const SlidePhase& p) { return fmt(p.normal_force); }},
    {"mu_kinetic",
     [](const Loader& l, const Field& f, SlidePhase& p) {
       p.mu_kinetic = l.real(f, Sign::non_negative);
       if (p.mu_kinetic > kMaxMu) {
         l.fail(f, "above 10 is not a friction coefficient (a percent? write 0.3 for 30 %), got " +
                       f.node->value);
       }
     },
     [](const SlidePhase& p) { return fmt(p.mu_kinetic); }},
    {"rotation_deg",
     [](const Loader& l, const Field& f, SlidePhase& p) { p.rotation = l.degrees(f); },
     [](const SlidePhase& p) { return format_degrees(p.rotation); }},
    {"center",
     [](const Loader& l, const Field& f, SlidePhase& p) {
       const std::array<double, 2> v = l.reals<2>(f);
       p.center = Vec2(v[0], v[1]);
     },
     [](const SlidePhase& p) { return vec2(p.center); }},
    {"translation",
     [](const Loader& l, const Field& f, SlidePhase& p) {
       const std::array<double, 2> v = l.reals<2>(f);
       p.translation = Vec2(v[0], v[1]);
     },
     [](const SlidePhase& p) { return vec2(p.translation); }},
    {"rolling_weight",
     [](const Loader& l, const Field& f, SlidePhase& p) {
       p.rolling_weight = l.real(f, Sign::non_negative);
     },
     [](const SlidePhase& p) { return fmt(p.rolling_weight); }},
    {"until",
     [](const Loader& l, const Field& f, SlidePhase& p) {
       const std::string name = l.text(f);
       if (name == "end") {
         p.until = RollPhase::Until::end;
       } else if (name == "event") {
         p.until = RollPhase::Until::event;
       } else {
         l.fail(f, "must be end or event, got " + shown(name));
       }
     },
     [](const SlidePhase& p) -> std::string {
       return p.until == RollPhase::Until::event ? "event" : "end";
     }},
    {"max_holding_force",
     [](const Loader& l, const Field& f, SlidePhase& p) {
       if (f.node->kind == YNode::Kind::null) {
         p.max_holding_force.reset();
       } else {
         p.max_holding_force = l.real(f, Sign::positive);
       }
     },
     [](const SlidePhase& p) -> std::string {
       return p.max_holding_force ? fmt(*p.max_holding_force) : "null";
     }},
}};

const std::array<FieldSpec<FingerModel>, 5> kFingerFields{{
    {"base",
     [](const Loader& l, const Field& f, FingerModel& m) {
       const std::array<double, 3> base = l.reals<3>(f);
       m.X_WB = Pose2{Vec2(base[0], base[1]), base[2] * kDegToRad};
     },
     [](const FingerModel& m) { return pose(m.X_WB); }, true},
    {"links",
     [](const Loader& l, const Field& f, FingerModel& m) { m.links = l.reals<3>(f, Sign::size); },
     [](const FingerModel& m) {
       return list_of({fmt(m.links[0]), fmt(m.links[1]), fmt(m.links[2])});
     },
     true},
    {"tip_radius",
     [](const Loader& l, const Field& f, FingerModel& m) { m.tip_radius = l.real(f, Sign::size); },
     [](const FingerModel& m) { return fmt(m.tip_radius); }},
    {"link_width",
     [](const Loader& l, const Field& f, FingerModel& m) { m.link_width = l.real(f, Sign::size); },
     [](const FingerModel& m) { return fmt(m.link_width); }},
    {"joint_limits_deg",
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
     [](const FingerModel& m) {
       std::string limits[3];
       for (std::size_t j = 0; j < 3; ++j) {
         limits[j] =
             m.limits[j]
                 ? list_of({format_degrees(m.limits[j]->lower), format_degrees(m.limits[j]->upper)})
                 : "null";
       }
       return list_of({limits[0], limits[1], limits[2]});
     }},
}};

}  // namespace fingergait::sim::internal
