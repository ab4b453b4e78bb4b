// Private to record. The maps of a scenario or task file as tables of fields, each field listed
// once: its key, how the loader reads it (read_map, scenario_loader.cpp) and how the writer
// writes it back (block_map and flow_map, scenario_writer.cpp), so that the two cannot
// disagree on a name, an order or a unit. A table also holds the rules about its fields
// together (exactly one of contact and joints_deg, at most one of via and via_joints_deg),
// each run where reading reaches the field it names.
//
// The tables: the top level of a scenario (kScenarioMap) and of a task (kTaskMap), with
// hand, hand.fingers[i], initial, initial.fingers[i] and its contact, integrator, goal and
// planner (scenario_fields.cpp); a phase entry and each kind of phase, roll and gait
// (scenario_phases.cpp, which says how to add a kind).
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

using MapView = Loader::MapView;

// One field of a map: its key, how it is read into an Into and how it is written from a
// From. Most maps read into the struct they write from; some read into one that also holds
// what reading needs (the finger count, the hand's defaults) or what it reports (where a
// contact's u was given).
template <class Into, class From = Into>
struct FieldSpec {
  std::string_view key;
  // The value given in the file, into `into`, refused through the loader. nullptr: a key
  // the map accepts whose value a rule of the table refuses.
  void (*read)(const Loader& loader, const Field& value, Into& into) = nullptr;
  // The value of `from` as YAML text: a scalar or a flow collection, or with `block` the
  // lines of a block map or list, unindented. nullptr: never written.
  std::string (*write)(const From& from) = nullptr;
  bool required = false;  // refused when missing ("missing (required)")
  // When the key is missing and not required: what follows from the fields read before it
  // (nullptr: the member initialisers' defaults stand).
  void (*absent)(const Loader& loader, const MapView& map, Into& into) = nullptr;
  // Whether the writer writes the field for `from` (nullptr: always).
  bool (*written)(const From& from) = nullptr;
  bool block = false;       // written on the lines under its key, indented by two
  bool write_last = false;  // written after the map's other fields
};

// A rule about several fields of a map, run when reading reaches the field `before`,
// before that field is read (empty: after the last field).
template <class Into>
struct MapRule {
  std::string_view before;
  void (*check)(const Loader& loader, const MapView& map, Into& into) = nullptr;
};

// A map's table: its fields in the order of the loader's "expected one of" list, which is
// also the order they are read in and written in (write_last fields after the others), and
// its rules.
template <class Into, class From = Into>
struct MapSpec {
  std::span<const FieldSpec<Into, From>> fields;
  std::span<const MapRule<Into>> rules = {};
};

// What the top level of a scenario or task file is read into: the task (a scenario's
// fields go to task.scenario), and the field of each initial contact's u, for the
// pre-flight's messages.
struct Document {
  Task task;
  bool is_task = false;  // initial.fingers may be left out
  std::vector<std::optional<Field>> initial_u;
};

// What a phase, or a phase of kind P, is read into: the phase, the hand's finger count and
// the scenario's mu (a slide's mu_kinetic defaults to it).
template <class P>
struct PhaseRead {
  P phase{};
  std::size_t finger_count = 0;
  double mu = 0.0;
};

extern const MapSpec<Document, Scenario> kScenarioMap;
extern const MapSpec<Document, Scenario> kTaskMap;
// A phase entry: one key naming its kind (scenario_phases.cpp).
extern const MapSpec<PhaseRead<Phase>, Phase> kPhaseMap;

// Reads the map `f` into `into`: refuses keys not in the table (Loader::MapView), then
// reads the given fields in the table's order, refusing a required one that is missing,
// each rule run in front of the field it names. Returns the map, for checks that follow.
template <class Into, class From>
MapView read_map(const Loader& loader, const Field& f, const MapSpec<Into, From>& spec,
                 Into& into) {
  std::vector<std::string_view> keys;
  for (const FieldSpec<Into, From>& field : spec.fields) keys.push_back(field.key);
  MapView m(loader, f, keys);
  const auto run_rules = [&](std::string_view before) {
    for (const MapRule<Into>& rule : spec.rules) {
      if (rule.before == before) rule.check(loader, m, into);
    }
  };
  for (const FieldSpec<Into, From>& field : spec.fields) {
    run_rules(field.key);
    if (field.read == nullptr) continue;
    if (const auto value = m.get(field.key)) {
      field.read(loader, *value, into);
    } else if (field.required) {
      m.require(field.key);
    } else if (field.absent != nullptr) {
      field.absent(loader, m, into);
    }
  }
  run_rules({});
  return m;
}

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
