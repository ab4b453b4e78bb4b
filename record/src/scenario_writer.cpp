// The resolved scenario written back as YAML (scenario_to_yaml), every default written out:
// the tables of scenario_fields.h as block and flow maps, and the values they write.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "fingergait/core/io.h"
#include "fingergait/core/types.h"
#include "fingergait/record/scenario_yaml.h"
#include "scenario_fields.h"

namespace fingergait::record {

double degrees_written(double rad) {
  if (rad == 0.0 || !std::isfinite(rad)) return rad;
  constexpr int kReach = 4;
  double d = rad / kDeg;
  for (int i = 0; i < kReach; ++i) d = std::nextafter(d, -std::numeric_limits<double>::infinity());
  double best = d;
  double best_error = std::numeric_limits<double>::infinity();
  std::size_t best_size = 0;
  for (int i = 0; i <= 2 * kReach; ++i) {
    const double error = std::abs(d * kDeg - rad);
    const std::size_t size = format_double(d).size();
    if (error < best_error || (error == best_error && size < best_size)) {
      best = d;
      best_error = error;
      best_size = size;
    }
    d = std::nextafter(d, std::numeric_limits<double>::infinity());
  }
  return best;
}

using namespace fingergait::sim;  // the scenario and run types the files hold
namespace internal {

// The shortest degree value d with d · kDeg == rad: the candidates are the doubles
// next to rad / kDeg (a degree value read from a file is among them). When none
// converts back exactly the nearest is taken.
std::string format_degrees(double rad) { return format_double(degrees_written(rad)); }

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

std::string list_of(std::span<const std::string> items) {
  std::string out = "[";
  for (const std::string& item : items) {
    if (out.size() > 1) out += ", ";
    out += item;
  }
  return out + "]";
}

std::string list_of(std::initializer_list<std::string> items) {
  return list_of(std::span<const std::string>(items.begin(), items.size()));
}

std::string fmt(double x) { return format_double(x); }

std::string degrees3(const std::array<double, 3>& q) {
  return list_of({format_degrees(q[0]), format_degrees(q[1]), format_degrees(q[2])});
}

std::string vec2(const Vec2& v) { return list_of({fmt(v.x()), fmt(v.y())}); }

std::string pose(const Pose2& X) {
  return list_of({fmt(X.p.x()), fmt(X.p.y()), format_degrees(X.theta)});
}

namespace {

// The lines of `text`, each with its newline, after `first` (the first line) or `other`.
std::string prefixed_lines(const std::string& text, std::string_view first,
                           std::string_view other) {
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    end = end == std::string::npos ? text.size() : end + 1;
    out += std::string(start == 0 ? first : other) + text.substr(start, end - start);
    start = end;
  }
  return out;
}

}  // namespace

std::string block_map(std::span<const WrittenField> fields) {
  std::string out;
  for (const WrittenField& f : fields) {
    out += std::string(f.key) + ":";
    if (!f.block) {
      out += " " + f.value + "\n";
      continue;
    }
    out += "\n" + prefixed_lines(f.value, "  ", "  ");
  }
  return out;
}

std::string flow_map(std::span<const WrittenField> fields) {
  std::string out = "{";
  for (std::size_t i = 0; i < fields.size(); ++i)
    out += (i > 0 ? ", " : "") + std::string(fields[i].key) + ": " + fields[i].value;
  return out + "}";
}

std::string block_list(std::span<const std::string> items) {
  std::string out;
  for (const std::string& item : items) out += prefixed_lines(item, "- ", "  ");
  return out;
}

}  // namespace internal

std::string scenario_to_yaml(const Scenario& s) {
  return "# fingergait scenario, fully resolved: every default written out.\n" +
         internal::block_map(internal::kScenarioMap, s);
}

}  // namespace fingergait::record
