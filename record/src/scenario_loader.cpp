// Scenario files: YAML read into a Model, the initial state and the phases, validated field by
// field with the line and path of every field, through the tables of scenario_fields.h (the
// writer is scenario_writer.cpp); and the parts of yaml_fields.h a document extending a
// scenario's reads through: its tree, its pre-flight and its file's text.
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

namespace yaml {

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

YNode document_tree(const Loader& loader, const std::string& yaml_text) {
  try {
    return internal::parse_tree(yaml_text);
  } catch (const internal::TreeRefusal& r) {
    loader.fail(r.line, r.path, r.what);
  }
}

void check_scenario(const Loader& loader, const MapView& top, const ScenarioRead& doc) {
  const Scenario& s = doc.scenario;
  internal::check_curve(loader, top, s);
  internal::check_bases(loader, s, top.require("hand"), doc.bases_within_reach);
  // Initial fingers are given but where a document lets them be left out.
  if (s.initial.empty()) return;
  const std::optional<Field> phases = top.get("phases");
  internal::check_reach(loader, s, doc.initial_u,
                        phases ? loader.list(*phases) : std::vector<Field>{});
  internal::check_initial_interference(loader, s, top.require("initial"));
}

std::string read_document_text(const std::string& path, const char* what) {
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

}  // namespace yaml

namespace internal {

// The object as the interference checker's convex pieces, within curve_tolerance: a
// tolerance too fine for the curve (more than its piece budget) is refused here, named,
// rather than when a run starts.
void check_curve(const Loader& loader, const MapView& m, const Scenario& s) {
  try {
    const InterferenceChecker checker(s.model);
  } catch (const std::invalid_argument& e) {
    const auto tolerance = m.get("curve_tolerance");
    loader.fail(tolerance ? *tolerance : m.require("object"),
                "cannot be met by the interference checker's pieces of " + s.model.curve->spec() +
                    " with curve_tolerance " + format_double(s.model.curve_tolerance) + " (" +
                    e.what() + ")");
  }
}

}  // namespace internal

Scenario parse_scenario(const std::string& yaml_text, const std::string& source,
                        TextOrigin origin) {
  yaml::ScenarioRead doc;
  yaml::read_document(yaml_text, source, origin, internal::kScenarioMap, doc);
  return std::move(doc.scenario);
}

Scenario load_scenario(const std::string& path) {
  return parse_scenario(yaml::read_document_text(path, "scenario"), path);
}

}  // namespace fingergait::record
