// The resolved scenario written back as YAML (scenario_to_yaml), every default written out.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <variant>

#include "fingergait/core/io.h"
#include "fingergait/core/types.h"
#include "fingergait/sim/scenario.h"
#include "scenario_fields.h"

namespace fingergait::sim {
namespace internal {

// The shortest degree value d with d · kDeg == rad: the candidates are the doubles
// next to rad / kDeg (a degree value read from a file is among them). When none
// converts back exactly the nearest is taken.
std::string format_degrees(double rad) {
  if (rad == 0.0 || !std::isfinite(rad)) return format_double(rad);
  constexpr int kReach = 4;
  double d = rad / kDeg;
  for (int i = 0; i < kReach; ++i) d = std::nextafter(d, -std::numeric_limits<double>::infinity());
  std::string best;
  double best_error = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 2 * kReach; ++i) {
    const double error = std::abs(d * kDeg - rad);
    std::string text = format_double(d);
    if (error < best_error || (error == best_error && text.size() < best.size())) {
      best = std::move(text);
      best_error = error;
    }
    d = std::nextafter(d, std::numeric_limits<double>::infinity());
  }
  return best;
}

// A string as a YAML scalar: plain when it is made of characters that cannot mean
// anything else, double-quoted with escapes otherwise.
std::string yaml_string(const std::string& text) {
  const bool plain = !text.empty() &&
                     (std::isalnum(static_cast<unsigned char>(text[0])) || text[0] == '/') &&
                     std::all_of(text.begin(), text.end(), [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) ||
                              std::string_view("._,:/+-").find(c) != std::string_view::npos;
                     });
  if (plain) return text;
  return "\"" + escape_control(text, true) + "\"";
}

std::string list_of(std::initializer_list<std::string> items) {
  std::string out = "[";
  for (const std::string& item : items) {
    if (out.size() > 1) out += ", ";
    out += item;
  }
  return out + "]";
}

std::string fmt(double x) { return format_double(x); }

std::string degrees3(const std::array<double, 3>& q) {
  return list_of({format_degrees(q[0]), format_degrees(q[1]), format_degrees(q[2])});
}

std::string vec2(const Vec2& v) { return list_of({fmt(v.x()), fmt(v.y())}); }

std::string pose(const Pose2& X) {
  return list_of({fmt(X.p.x()), fmt(X.p.y()), format_degrees(X.theta)});
}

// ", phi3_deg: …, elbow: …" of a contact placement, leaving out what the engine chooses.
std::string posture(const FingerPlacement& p) {
  std::string out;
  if (!p.choose_phi3) out += ", phi3_deg: " + format_degrees(p.phi3);
  if (!p.choose_elbow) out += ", elbow: " + std::to_string(p.elbow);
  return out;
}

}  // namespace internal

using internal::block_item;
using internal::degrees3;
using internal::flow_map;
using internal::fmt;
using internal::kFingerFields;
using internal::kIntegratorFields;
using internal::kRollFields;
using internal::kSlideFields;
using internal::pose;
using internal::posture;
using internal::vec2;
using internal::yaml_string;

std::string scenario_to_yaml(const Scenario& s) {
  const Model& model = s.model;
  std::string out;
  out += "# fingergait scenario, fully resolved: every default written out.\n";
  out += "object: " + yaml_string(model.curve ? model.curve->spec() : std::string()) + "\n";
  out += "mu: " + fmt(model.mu) + "\n";

  out += std::string("hand:\n  self_interference: ") +
         (model.self_interference ? "true" : "false") + "\n  fingers:\n";
  for (const FingerModel& f : model.fingers) out += block_item(kFingerFields, f, "    ");

  out += "initial:\n  pose: " + pose(s.initial_pose) + "\n  fingers:\n";
  for (const FingerPlacement& p : s.initial) {
    if (p.u) {
      out += "    - contact: {u: " + fmt(*p.u) + posture(p) + "}\n";
    } else {
      out += "    - joints_deg: " + degrees3(p.joints.value_or(std::array<double, 3>{})) + "\n";
    }
  }

  out += "integrator: " + flow_map(kIntegratorFields, model.integrator) + "\n";
  out += "clearance_threshold: " + fmt(model.clearance_threshold) + "\n";
  out += "curve_tolerance: " + fmt(model.curve_tolerance) + "\n";
  out += "frames: " + std::to_string(s.frames) + "\n";

  out += "phases:\n";
  for (const Phase& phase : s.phases) {
    if (const auto* roll = std::get_if<RollPhase>(&phase)) {
      out += "  - roll: " + flow_map(kRollFields, *roll) + "\n";
    } else if (const auto* slide = std::get_if<SlidePhase>(&phase)) {
      out += "  - slide: " + flow_map(kSlideFields, *slide) + "\n";
    } else {
      const GaitPhase& gait = std::get<GaitPhase>(phase);
      out += "  - gait: {finger: " + std::to_string(gait.finger + 1);
      if (gait.target.u) {
        out += ", u: " + fmt(*gait.target.u) + posture(gait.target);
      } else {
        out += ", u: null, joints_deg: " +
               degrees3(gait.target.joints.value_or(std::array<double, 3>{}));
      }
      out += ", duration: " + fmt(gait.duration) + ", lift: " + fmt(gait.lift) +
             ", samples: " + std::to_string(gait.samples) + ", seed: " + std::to_string(gait.seed);
      if (!gait.via.empty()) {
        out += ", via: [";
        for (std::size_t i = 0; i < gait.via.size(); ++i)
          out += (i > 0 ? ", " : "") + vec2(gait.via[i]);
        out += "]";
      }
      if (!gait.via_joints.empty()) {
        out += ", via_joints_deg: [";
        for (std::size_t i = 0; i < gait.via_joints.size(); ++i)
          out += (i > 0 ? ", " : "") + degrees3(gait.via_joints[i]);
        out += "]";
      }
      out += "}\n";
    }
  }
  return out;
}

}  // namespace fingergait::sim
