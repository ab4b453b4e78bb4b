#include "scenario_fields.h"

#include <string>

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

}  // namespace fingergait::sim::internal
