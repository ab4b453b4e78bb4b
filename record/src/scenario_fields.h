// Private to record. The maps of a scenario file as tables of fields (yaml_fields.h: FieldSpec,
// MapSpec), each field listed once: its key, how the loader reads it (read_map) and how the
// writer writes it back (block_map and flow_map, scenario_writer.cpp), so that the two cannot
// disagree on a name, an order or a unit. A table also holds the rules about its fields
// together (exactly one of contact and joints_deg, at most one of via and via_joints_deg),
// each run where reading reaches the field it names.
//
// The tables: the top level of a scenario (kScenarioMap; the fields it shares with a document
// that extends it, yaml_fields.h: scenario_top_fields), with hand, hand.fingers[i], initial,
// initial.fingers[i] and its contact, integrator and load (scenario_fields.cpp); a phase entry
// and each kind of phase, roll, gait and slide (scenario_phases.cpp, which says how to add a
// kind).
#pragma once

#include <array>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fingergait/core/types.h"
#include "fingergait/sim/model.h"
#include "fingergait/sim/scenario.h"
#include "scenario_loader.h"

namespace fingergait::record::internal {

// What a phase, or a phase of kind P, is read into: the phase, the hand's finger count and
// the scenario's mu (a slide's mu_kinetic defaults to it).
template <class P>
struct PhaseRead {
  P phase{};
  std::size_t finger_count = 0;
  double mu = 0.0;
};

// The top level of a scenario: the fields a document extending it shares
// (yaml_fields.h: scenario_top_fields) and phases.
extern const MapSpec<ScenarioRead, Scenario> kScenarioMap;
// A phase entry: one key naming its kind (scenario_phases.cpp).
extern const MapSpec<PhaseRead<Phase>, Phase> kPhaseMap;

// One field as the writer writes it.
struct WrittenField {
  std::string_view key;
  std::string value;
  bool block;
};

// The fields of `from` the writer writes, in its order: the table's, write_last ones last.
template <class Into, class From>
std::vector<WrittenField> written_fields(const MapSpec<Into, From>& spec, const From& from) {
  std::vector<WrittenField> out;
  for (const bool last : {false, true}) {
    for (const FieldSpec<Into, From>& field : spec.fields) {
      if (field.write_last != last || field.write == nullptr) continue;
      if (field.written != nullptr && !field.written(from)) continue;
      out.push_back(WrittenField{field.key, field.write(from), field.block});
    }
  }
  return out;
}

// A block map: "key: value" a line, a block value on the lines under its key.
std::string block_map(std::span<const WrittenField> fields);
// A flow map: "{key: value, ...}" (no block values).
std::string flow_map(std::span<const WrittenField> fields);
// A block list: each item's first line after "- ", its other lines indented by two.
std::string block_list(std::span<const std::string> items);

template <class Into, class From>
std::string block_map(const MapSpec<Into, From>& spec, const From& from) {
  return block_map(written_fields(spec, from));
}
template <class Into, class From>
std::string flow_map(const MapSpec<Into, From>& spec, const From& from) {
  return flow_map(written_fields(spec, from));
}
// The items of `from`, each as a block map of `spec`, as a block list.
template <class Into, class From>
std::string block_list_of(const MapSpec<Into, From>& spec, const std::vector<From>& from) {
  std::vector<std::string> items;
  for (const From& item : from) items.push_back(block_map(spec, item));
  return block_list(items);
}

// The writer's values (scenario_writer.cpp): numbers in shortest round-trip form, angles
// as the shortest degree value that converts back to the same radians.
std::string fmt(double x);
std::string format_degrees(double rad);
std::string vec2(const Vec2& v);
std::string list_of(std::initializer_list<std::string> items);
std::string list_of(std::span<const std::string> items);
std::string yaml_string(const std::string& text);
std::string degrees3(const std::array<double, 3>& q);
std::string pose(const Pose2& X);

}  // namespace fingergait::record::internal
