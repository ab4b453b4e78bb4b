// Scenario and task files: YAML read into a Model, the initial state and the phases (or a
// task's goal and planner), validated field by field with the line and path of every field,
// through the tables of scenario_fields.h (the writer is scenario_writer.cpp).
#include "scenario_loader.h"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/interference.h"
#include "scenario_fields.h"

namespace fingergait::record {

using namespace fingergait::sim;  // the scenario and run types the files hold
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
  Document doc;
  Scenario& s = doc.task.scenario;
  s.source = source_;
  const MapView m = read_map(*this, Field{&root, root.line, ""}, kScenarioMap, doc);
  check_curve(m, s);
  check_bases(s, m.require("hand"), false);
  check_reach(s, doc.initial_u, list(m.require("phases")));
  check_initial_interference(s, m.require("initial"));
  return std::move(s);
}

Task Loader::read_task(const YNode& root) const {
  Document doc;
  doc.is_task = true;
  Task& t = doc.task;
  t.scenario.source = source_;
  const MapView m = read_map(*this, Field{&root, root.line, ""}, kTaskMap, doc);
  t.initial_given = !t.scenario.initial.empty();
  check_curve(m, t.scenario);
  check_bases(t.scenario, m.require("hand"), true);
  if (t.initial_given) {
    check_reach(t.scenario, doc.initial_u, {});
    check_initial_interference(t.scenario, m.require("initial"));
  }
  return std::move(t);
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

Scenario parse_scenario(const std::string& yaml_text, const std::string& source,
                        TextOrigin origin) {
  const Loader loader(source, origin);
  return loader.read(tree(loader, yaml_text));
}

Task parse_task(const std::string& yaml_text, const std::string& source, TextOrigin origin) {
  const Loader loader(source, origin);
  return loader.read_task(tree(loader, yaml_text));
}

Task load_task(const std::string& path) { return parse_task(read_text(path, "task"), path); }

Scenario load_scenario(const std::string& path) {
  return parse_scenario(read_text(path, "scenario"), path);
}

}  // namespace fingergait::record
