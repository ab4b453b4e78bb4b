// The seam through which another module reads a YAML format that extends a scenario's with keys
// of its own (plan/task.h: a planning task, a scenario's top level without phases, with a goal
// and the planner's settings): record's one field-table mechanism and its readers of single
// values, with the one-line messages of scenario_yaml.h ("t.yaml line 16: goal.tolerance_deg:
// must be > 0, got 0"; for text made from a mapping, TextOrigin::mapping, the key path alone).
//
// A map of a file is a table of fields (MapSpec: each field's key, how it is read and how it is
// written, and the rules between fields; field_table.h's mechanism, which summary.json's tables
// share), read by read_map with a Loader, which refuses unknown
// and duplicated keys and reports every bad value at the line of its field. A document that
// extends a scenario reads its top level into a type derived from ScenarioRead, through a table
// that begins with scenario_top_fields_for<Doc>() (the scenario's keys but phases, in the file's
// order) followed by its own, with read_document: the text parsed and refused as a scenario's
// is, the fields read, then the scenario's pre-flight (reach, interference) run.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/types.h"
#include "fingergait/record/field_table.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/scenario.h"

namespace fingergait::record::yaml {

// Degrees to radians: rad = deg · kDegToRad, one rounding.
constexpr double kDegToRad = kDeg;
// Any number beyond this in magnitude is a typo, not a scene.
constexpr double kMaxMagnitude = 1e6;
// A length or a duration below this is a typo too (CVODE cannot even step across a roll
// of 1e-300 s).
constexpr double kMinSize = 1e-6;
// The most integration steps of a roll, or rows of a search.
constexpr long long kMaxSteps = 1000000000;
// The largest seed: the path planner's and the planner's seeds are 32 bits.
constexpr long long kMaxSeed = 4294967295LL;

// A node of a YAML text with its line, keys in their order and duplicates kept.
struct YNode {
  enum class Kind { null, scalar, sequence, map };
  Kind kind = Kind::null;
  int line = 1;       // 1-based
  bool plain = true;  // a scalar written without quotes or block indicators
  std::string value;
  std::vector<YNode> items;  // a sequence's items; a map's keys and values, alternating
};

// A value quoted in a message, shortened when long.
std::string shown(std::string_view text);

// A field's key path: parent.key, and parent[i] for a list's item.
std::string join(const std::string& parent, std::string_view key);
std::string index_path(const std::string& parent, std::size_t i);

// What a node is, for "must be X, got Y".
std::string describe(const YNode& node);

// A node together with where it is: its field path and the line to report for it: a map's
// value is reported at its key's line (where the field is named; an empty value has no
// place of its own), a list's item at its own line.
struct Field {
  const YNode* node;
  int line;
  std::string path;
};

// positive: > 0; size: a length or a duration, > 0 and at least kMinSize.
enum class Sign { any, positive, non_negative, size };

// The messages of a document and the readers of its single values.
class Loader {
 public:
  Loader(std::string source, TextOrigin origin) : source_(std::move(source)), origin_(origin) {}

  // The one-line message: the source, the line where the text has its author's lines, the
  // field's path and what is wrong.
  [[noreturn]] void fail(int line, const std::string& path, const std::string& what) const;
  [[noreturn]] void fail(const Field& f, const std::string& what) const {
    fail(f.line, f.path, what);
  }
  // Whether messages give lines: a mapping's text was made by the program, its lines are
  // nobody's (TextOrigin).
  bool cites_lines() const { return origin_ == TextOrigin::file; }
  const std::string& source() const { return source_; }

  // A map's entries, checked against the keys it may have: every key a name, none
  // unknown, none given twice.
  class MapView {
   public:
    MapView(const Loader& loader, const Field& field, std::initializer_list<std::string_view> keys)
        : MapView(loader, field, std::span<const std::string_view>(keys.begin(), keys.size())) {}
    MapView(const Loader& loader, const Field& field, std::span<const std::string_view> keys);

    std::optional<Field> get(std::string_view key) const {
      for (const Entry& e : entries_) {
        if (e.key == key) return e.field;
      }
      return std::nullopt;
    }
    Field require(std::string_view key) const {
      if (std::optional<Field> f = get(key)) return *f;
      loader_.fail(field_.line, join(field_.path, key), "missing (required)");
    }
    bool has(std::string_view key) const { return get(key).has_value(); }
    std::size_t size() const { return entries_.size(); }
    const Field& field() const { return field_; }

   private:
    struct Entry {
      std::string key;
      int key_line;
      Field field;
    };
    const Loader& loader_;
    Field field_;
    std::vector<Entry> entries_;
  };

  // A plain scalar that is a finite number of sensible magnitude, with a sign condition.
  double real(const Field& f, Sign sign = Sign::any) const;

  double degrees(const Field& f) const { return real(f) * kDegToRad; }

  // A plain scalar that is a whole number in [lo, hi].
  long long integer(const Field& f, long long lo, long long hi) const;

  // A scalar, plain or quoted.
  std::string text(const Field& f) const {
    if (f.node->kind != YNode::Kind::scalar) fail(f, "must be text, got " + describe(*f.node));
    return f.node->value;
  }

  // The items of a list, each with its path and line.
  std::vector<Field> list(const Field& f) const;

  template <std::size_t N>
  std::array<double, N> reals(const Field& f, Sign sign = Sign::any) const {
    const std::vector<Field> items = list(f);
    if (items.size() != N) {
      fail(f, "must be a list of " + std::to_string(N) + " numbers, got " +
                  std::to_string(items.size()));
    }
    std::array<double, N> values{};
    for (std::size_t i = 0; i < N; ++i) values[i] = real(items[i], sign);
    return values;
  }

  template <std::size_t N>
  std::array<double, N> angles(const Field& f) const {
    std::array<double, N> values = reals<N>(f);
    for (double& v : values) v *= kDegToRad;
    return values;
  }

  // An elbow: 1 or -1.
  int elbow(const Field& f) const;

  // A plain true or false.
  bool boolean(const Field& f) const;

  // A contact's u: the object parameter in radians, within one turn either way (a value
  // beyond it is most likely degrees).
  double contact_u(const Field& f) const;

  // An object SPEC (curve.h), a relative points file found beside the scenario.
  std::shared_ptr<const Curve> object(const Field& f) const;

 private:
  std::string source_;
  TextOrigin origin_;
};

using MapView = Loader::MapView;

// The entry `key` of a map that has been read already (so it is there), at its key's line.
Field entry(const Field& map, std::string_view key);

// The YAML side of record's field tables (field_table.h): a field is read through the Loader
// from its Field, a missing one's default follows from the MapView, and it is written as YAML
// text.
struct YamlFormat {
  using Reader = Loader;
  using Value = Field;
  using Map = MapView;
  using Text = std::string;
};

// One field of a map (field_table.h: FieldOf): required fields missing are refused with
// "missing (required)".
template <class Into, class From = Into>
using FieldSpec = FieldOf<YamlFormat, Into, From>;

// A rule about several fields of a map (field_table.h: MapRuleOf).
template <class Into>
using MapRule = MapRuleOf<YamlFormat, Into>;

// A map's table (field_table.h: MapSpecOf): its fields in the order of the loader's "expected
// one of" list, which is also the order they are read in and written in, and its rules.
template <class Into, class From = Into>
using MapSpec = MapSpecOf<YamlFormat, Into, From>;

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

// ---- a document whose top level is a scenario's and more ----

// What the top level of a scenario, or of a document that extends one, is read into: the
// scenario (phases empty where the document has none), what its reading allows, and the field
// of each initial contact's u, for the pre-flight's messages.
struct ScenarioRead {
  sim::Scenario scenario;
  // initial.fingers may be left out (a planning task: the planner then chooses the grasp).
  bool fingers_optional = false;
  // Every finger's base within its reach of the object at its initial pose, besides outside it
  // (a planning task: that the planner's grasps are not refused for a reason it cannot name).
  bool bases_within_reach = false;
  std::vector<std::optional<Field>> initial_u;
};

// The fields of a scenario's top level that a document extending it shares, in the file's order
// (scenario_yaml.h: object, mu, hand, load, initial, integrator, clearance_threshold,
// curve_tolerance, frames; phases is not among them).
inline constexpr std::size_t kScenarioTopFieldCount = 9;
std::span<const FieldSpec<ScenarioRead, sim::Scenario>> scenario_top_fields();

namespace detail {
template <class Doc, std::size_t I>
void read_top(const Loader& loader, const Field& value, Doc& doc) {
  scenario_top_fields()[I].read(loader, value, doc);
}
template <class Doc, std::size_t I>
void absent_top(const Loader& loader, const MapView& map, Doc& doc) {
  scenario_top_fields()[I].absent(loader, map, doc);
}
template <class Doc, std::size_t... I>
std::array<FieldSpec<Doc, sim::Scenario>, sizeof...(I)> top_fields_for(std::index_sequence<I...>) {
  const std::span<const FieldSpec<ScenarioRead, sim::Scenario>> base = scenario_top_fields();
  return {{FieldSpec<Doc, sim::Scenario>{
      .key = base[I].key,
      .read = base[I].read != nullptr ? &read_top<Doc, I> : nullptr,
      .write = base[I].write,
      .required = base[I].required,
      .absent = base[I].absent != nullptr ? &absent_top<Doc, I> : nullptr,
      .written = base[I].written,
      .block = base[I].block,
      .write_last = base[I].write_last}...}};
}
}  // namespace detail

// scenario_top_fields() for a document read into a Doc derived from ScenarioRead: the same keys,
// rules of reading and writers, each reading into the Doc's ScenarioRead.
template <class Doc>
requires std::derived_from<Doc, ScenarioRead>
    std::array<FieldSpec<Doc, sim::Scenario>, kScenarioTopFieldCount> scenario_top_fields_for() {
  return detail::top_fields_for<Doc>(std::make_index_sequence<kScenarioTopFieldCount>());
}

// The YAML tree of `yaml_text`, refused as a scenario's text is (empty, binary, over 16 MiB, a
// second document, anchors, aliases, tags, nesting too deep), through `loader`.
YNode document_tree(const Loader& loader, const std::string& yaml_text);

// The scenario's pre-flight on what `top` (the document's top level) was read into: the object
// within the interference checker's piece budget, no base in or on the object (and within reach
// with bases_within_reach), and, where initial fingers are given, every contact within reach
// (through the phases read, if any) and no interference in the initial state (scenario_yaml.h).
void check_scenario(const Loader& loader, const MapView& top, const ScenarioRead& doc);

// Reads `yaml_text` (named `source` in messages) into `doc` through the top-level table `top`,
// then runs check_scenario.
template <class Doc, class From>
requires std::derived_from<Doc, ScenarioRead>
void read_document(const std::string& yaml_text, const std::string& source, TextOrigin origin,
                   const MapSpec<Doc, From>& top, Doc& doc) {
  const Loader loader(source, origin);
  const YNode root = document_tree(loader, yaml_text);
  doc.scenario.source = source;
  const MapView m = read_map(loader, Field{&root, root.line, ""}, top, doc);
  check_scenario(loader, m, doc);
  doc.initial_u.clear();  // its fields point into the tree
}

// The text of the file at `path` (at most 16 MiB), or an InputError naming it as a `what` file:
// "t.yaml: cannot open the task file".
std::string read_document_text(const std::string& path, const char* what);

}  // namespace fingergait::record::yaml
