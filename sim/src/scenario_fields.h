// Private to sim. The fields of the scenario's flat maps, each listed once: its key, how the
// loader reads it (scenario_loader.cpp) and how the writer writes it back
// (scenario_writer.cpp), so that the two cannot disagree on a name, an order or a unit:
// integrator, a roll phase, a slide phase and a finger. The top level, hand, initial and a gait
// phase, whose fields depend on each other (either u or joints_deg, either via or via_joints_deg),
// are still read and written by hand.
#pragma once

#include <array>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>

#include "fingergait/core/types.h"
#include "fingergait/sim/model.h"
#include "fingergait/sim/scenario.h"
#include "scenario_loader.h"

namespace fingergait::sim::internal {

// One field of a map that reads into a T: its key, its reader (the value given in the
// file, into `into`, refused through the loader) and its writer (the value of `from` as
// YAML text).
template <class T>
struct FieldSpec {
  std::string_view key;
  void (*read)(const Loader& loader, const Field& value, T& into);
  std::string (*write)(const T& from);
  bool required = false;  // refused when missing ("missing (required)")
};

// The writer's number formats (scenario_writer.cpp): shortest round-trip, and the shortest
// degree value that converts back to the same radians.
std::string fmt(double x);
std::string format_degrees(double rad);
std::string vec2(const Vec2& v);
std::string list_of(std::initializer_list<std::string> items);
std::string yaml_string(const std::string& text);
std::string degrees3(const std::array<double, 3>& q);
std::string pose(const Pose2& X);
std::string posture(const FingerPlacement& p);

// integrator: the CVODE settings (model.h: IntegratorSettings). The loader checks
// min_step <= max_step once both are read.
extern const std::array<FieldSpec<IntegratorSettings>, 9> kIntegratorFields;
// phases[i].roll (scenario.h: RollPhase).
extern const std::array<FieldSpec<RollPhase>, 6> kRollFields;
// phases[i].slide (scenario.h: SlidePhase). The loader sets mu_kinetic to the scenario's mu
// before reading, and checks finger against the hand's size and that finger and u are given.
extern const std::array<FieldSpec<SlidePhase>, 11> kSlideFields;
// hand.fingers[i] (model.h: FingerModel; tip_radius and link_width default to the hand's).
extern const std::array<FieldSpec<FingerModel>, 5> kFingerFields;

// The keys of a table, in its order, for the loader's MapView.
template <class T, std::size_t N>
std::array<std::string_view, N> keys_of(const std::array<FieldSpec<T>, N>& fields) {
  std::array<std::string_view, N> keys;
  for (std::size_t i = 0; i < N; ++i) keys[i] = fields[i].key;
  return keys;
}

// Reads the fields of `m` that are given into `into`, in the table's order; a required one
// that is missing is refused.
template <class T, std::size_t N>
void read_fields(const Loader& loader, const Loader::MapView& m,
                 const std::array<FieldSpec<T>, N>& fields, T& into) {
  for (const FieldSpec<T>& f : fields) {
    if (const auto value = m.get(f.key))
      f.read(loader, *value, into);
    else if (f.required)
      m.require(f.key);
  }
}

// `from` as a YAML flow map, every field of the table in its order: "{key: value, ...}".
template <class T, std::size_t N>
std::string flow_map(const std::array<FieldSpec<T>, N>& fields, const T& from) {
  std::string out = "{";
  for (std::size_t i = 0; i < N; ++i)
    out += (i > 0 ? ", " : "") + std::string(fields[i].key) + ": " + fields[i].write(from);
  return out + "}";
}

// `from` as an item of a YAML block list at `indent`, one line a field of the table in its
// order: "INDENT- key: value\nINDENT  key: value\n...".
template <class T, std::size_t N>
std::string block_item(const std::array<FieldSpec<T>, N>& fields, const T& from,
                       const std::string& indent) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i)
    out += indent + (i == 0 ? "- " : "  ") + std::string(fields[i].key) + ": " +
           fields[i].write(from) + "\n";
  return out;
}

}  // namespace fingergait::sim::internal
