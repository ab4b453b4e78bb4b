// Private to record. The scenario loader: a YAML tree (yaml_tree.h) read into a Scenario or a
// Task field by field, each checked with its line and key path (the line left out of the
// messages for text made from a mapping, TextOrigin). The fields are those of the tables of
// scenario_fields.h, each read with the readers of single values here; scenario_loader.cpp
// reads a file through them, scenario_reach.cpp holds the pre-flight checks (every contact
// within reach, no initial interference).
#pragma once

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/core/types.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/scenario.h"
#include "yaml_tree.h"

namespace fingergait::record::internal {

// The types the reader fills (sim/scenario.h, sim/model.h), named as sim names them.
using sim::FingerModel;
using sim::FingerPlacement;
using sim::GaitPhase;
using sim::Goal;
using sim::IntegratorSettings;
using sim::JointLimits;
using sim::Load;
using sim::Model;
using sim::Phase;
using sim::PhaseKind;
using sim::PlannerSettings;
using sim::RollPhase;
using sim::Scenario;
using sim::SlidePhase;
using sim::Task;

// Degrees to radians: rad = deg · kDegToRad, one rounding.
constexpr double kDegToRad = kDeg;
// Any number beyond this in magnitude is a typo, not a scene.
constexpr double kMaxMagnitude = 1e6;
// A length or a duration below this is a typo too (CVODE cannot even step across a roll
// of 1e-300 s).
constexpr double kMinSize = 1e-6;
constexpr long long kMaxSamples = 10000;
constexpr long long kMaxFrames = 10000;
constexpr long long kMaxSteps = 1000000000;
constexpr double kMaxRtol = 0.1;
// A friction coefficient above this is a percent or a typo, not a material.
constexpr double kMaxMu = 10.0;
// The largest gait seed: the planner's seed is 32 bits.
constexpr long long kMaxSeed = 4294967295LL;
// Two initial contacts closer than this in u (modulo 2π) coincide.
constexpr double kCoincidentU = 1e-9;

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

class Loader {
 public:
  Loader(std::string source, TextOrigin origin) : source_(std::move(source)), origin_(origin) {}

  // The one-line message: the source, the line where the text has its author's lines, the
  // field's path and what is wrong.
  [[noreturn]] void fail(int line, const std::string& path, const std::string& what) const {
    throw InputError(
        escape_control(source_ + (cites_lines() ? " line " + std::to_string(line) : "") + ": " +
                       (path.empty() ? std::string("(document)") : path) + ": " + what));
  }
  [[noreturn]] void fail(const Field& f, const std::string& what) const {
    fail(f.line, f.path, what);
  }
  // Whether messages give lines: a mapping's text was made by the program, its lines are
  // nobody's (TextOrigin).
  bool cites_lines() const { return origin_ == TextOrigin::file; }

  Scenario read(const YNode& root) const;
  Task read_task(const YNode& root) const;

  // The readers of single values, public for the field tables (scenario_fields.h).
  // A map's entries, checked against the keys it may have: every key a name, none
  // unknown, none given twice.
  class MapView {
   public:
    MapView(const Loader& loader, const Field& field, std::initializer_list<std::string_view> keys)
        : MapView(loader, field, std::span<const std::string_view>(keys.begin(), keys.size())) {}
    MapView(const Loader& loader, const Field& field, std::span<const std::string_view> keys)
        : loader_(loader), field_(field) {
      if (field.node->kind != YNode::Kind::map) {
        loader.fail(field, "must be a map, got " + describe(*field.node));
      }
      const std::vector<YNode>& items = field.node->items;
      // Every unknown key of the map at once: the first names the line, the others follow.
      const YNode* first_unknown = nullptr;
      std::string others;
      for (std::size_t i = 0; i + 1 < items.size(); i += 2) {
        const YNode& key = items[i];
        if (key.kind != YNode::Kind::scalar) {
          loader.fail(key.line, field.path, "keys must be names, got " + describe(key));
        }
        if (std::find(keys.begin(), keys.end(), key.value) != keys.end()) continue;
        if (first_unknown == nullptr) {
          first_unknown = &key;
        } else {
          others += (others.empty() ? "" : ", ") + join(field.path, key.value) +
                    (loader.cites_lines() ? " (line " + std::to_string(key.line) + ")" : "");
        }
      }
      if (first_unknown != nullptr) {
        std::string expected;
        for (const std::string_view k : keys) {
          if (!expected.empty()) expected += ", ";
          expected += k;
        }
        loader.fail(first_unknown->line, join(field.path, first_unknown->value),
                    "unknown key" + (others.empty() ? std::string() : "; also unknown: " + others) +
                        " (expected one of: " + expected + ")");
      }
      for (std::size_t i = 0; i + 1 < items.size(); i += 2) {
        const YNode& key = items[i];
        const YNode& value = items[i + 1];
        const std::string path = join(field.path, key.value);
        for (const Entry& earlier : entries_) {
          if (earlier.key == key.value) {
            loader.fail(key.line, path,
                        "duplicated key" +
                            (loader.cites_lines()
                                 ? " (first given at line " + std::to_string(earlier.key_line) + ")"
                                 : ""));
          }
        }
        entries_.push_back(Entry{key.value, key.line, Field{&value, key.line, path}});
      }
    }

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
  double real(const Field& f, Sign sign = Sign::any) const {
    const YNode& n = *f.node;
    if (n.kind != YNode::Kind::scalar || !n.plain) {
      fail(f, "must be a number, got " + describe(n));
    }
    std::string_view text = n.value;
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const char* special : {".inf", "+.inf", "-.inf", ".nan"}) {
      if (lower == special) fail(f, "must be finite, got " + shown(text));
    }
    if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
    double value = 0.0;
    const char* last = text.data() + text.size();
    const auto result = std::from_chars(text.data(), last, value);
    if (text.empty() || result.ptr != last ||
        (result.ec != std::errc() && result.ec != std::errc::result_out_of_range)) {
      fail(f, "must be a number, got " + describe(n));
    }
    if (result.ec == std::errc::result_out_of_range) {
      // Beyond the doubles: too large, or too close to zero to be told from it.
      const bool underflow = std::abs(std::strtod(std::string(text).c_str(), nullptr)) < 1.0;
      fail(f, underflow ? "is too close to zero to represent, got " + shown(n.value)
                        : "magnitude above 1e6 is absurd, got " + shown(n.value));
    }
    if (!std::isfinite(value)) fail(f, "must be finite, got " + shown(n.value));
    if (std::abs(value) > kMaxMagnitude) {
      fail(f, "magnitude above 1e6 is absurd, got " + shown(n.value));
    }
    if ((sign == Sign::positive || sign == Sign::size) && !(value > 0.0)) {
      fail(f, "must be > 0, got " + n.value);
    }
    if (sign == Sign::size && value < kMinSize) {
      fail(f, "below 1e-6 is absurd for a length or a duration, got " + shown(n.value));
    }
    if (sign == Sign::non_negative && !(value >= 0.0)) fail(f, "must be ≥ 0, got " + n.value);
    return value;
  }

  double degrees(const Field& f) const { return real(f) * kDegToRad; }

  // A plain scalar that is a whole number in [lo, hi].
  long long integer(const Field& f, long long lo, long long hi) const {
    const YNode& n = *f.node;
    if (n.kind != YNode::Kind::scalar || !n.plain) {
      fail(f, "must be a whole number, got " + describe(n));
    }
    std::string_view text = n.value;
    if (text.size() > 1 && text[0] == '+' && text[1] != '-') text.remove_prefix(1);
    long long value = 0;
    const char* last = text.data() + text.size();
    const auto result = std::from_chars(text.data(), last, value);
    if (text.empty() || result.ptr != last ||
        (result.ec != std::errc() && result.ec != std::errc::result_out_of_range)) {
      fail(f, "must be a whole number, got " + describe(n));
    }
    if (result.ec == std::errc::result_out_of_range || value < lo || value > hi) {
      fail(f,
           "must be from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + n.value);
    }
    return value;
  }

  // A scalar, plain or quoted.
  std::string text(const Field& f) const {
    if (f.node->kind != YNode::Kind::scalar) fail(f, "must be text, got " + describe(*f.node));
    return f.node->value;
  }

  // The items of a list, each with its path and line.
  std::vector<Field> list(const Field& f) const {
    if (f.node->kind != YNode::Kind::sequence) {
      fail(f, "must be a list, got " + describe(*f.node));
    }
    std::vector<Field> items;
    for (std::size_t i = 0; i < f.node->items.size(); ++i) {
      const YNode& item = f.node->items[i];
      items.push_back(
          Field{&item, item.kind == YNode::Kind::null ? f.line : item.line, index_path(f.path, i)});
    }
    return items;
  }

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

  int elbow(const Field& f) const {
    const long long e =
        integer(f, std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max());
    if (e != 1 && e != -1) fail(f, "must be 1 or -1, got " + f.node->value);
    return static_cast<int>(e);
  }

  // A plain true or false.
  bool boolean(const Field& f) const {
    const YNode& n = *f.node;
    if (n.kind == YNode::Kind::scalar && n.plain && (n.value == "true" || n.value == "false")) {
      return n.value == "true";
    }
    fail(f, "must be true or false, got " + describe(n));
  }

  // A contact's u: the object parameter in radians, within one turn either way (a value
  // beyond it is most likely degrees).
  double contact_u(const Field& f) const {
    const double u = real(f);
    if (std::abs(u) > kTwoPi) {
      fail(f, "must be within [-2π, 2π]: u is in radians (the object parameter), got " +
                  f.node->value);
    }
    return u;
  }

  // An object SPEC (curve.h), a relative points file found beside the scenario.
  std::shared_ptr<const Curve> object(const Field& f) const;

 private:
  void check_curve(const MapView& m, const Scenario& s) const;
  void check_reach(const Scenario& s, const std::vector<std::optional<Field>>& initial_u,
                   const std::vector<Field>& phases) const;
  void check_initial_interference(const Scenario& s, const Field& initial) const;
  // No finger's base lies in or on the object at its initial pose; for a task also every
  // finger able to touch it there (the base within l_1 + l_2 + l_3 + r of its boundary), so
  // that the planner's grasps are not refused for a reason it cannot name.
  void check_bases(const Scenario& s, const Field& hand, bool task) const;

  std::string source_;
  TextOrigin origin_;
};

// The entry `key` of a map that has been read already (so it is there), at its key's line.
Field entry(const Field& map, std::string_view key);

}  // namespace fingergait::record::internal
