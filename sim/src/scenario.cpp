// Scenario files: YAML read into a Model, the initial state and the phases, validated
// field by field with the line of every field; and the resolved scenario written back.
#include "fingergait/sim/scenario.h"

#include <yaml-cpp/anchor.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "fingergait/core/error.h"
#include "fingergait/core/grasp_modes.h"
#include "fingergait/core/io.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/placement.h"
#include "fingergait/sim/rolling.h"
#include "fingergait/sim/simulator.h"

namespace fingergait::sim {
namespace {

// Degrees to radians: rad = deg · kDegToRad, one rounding.
constexpr double kDegToRad = kDeg;
// Any number beyond this in magnitude is a typo, not a scene.
constexpr double kMaxMagnitude = 1e6;
// A length or a duration below this is a typo too (CVODE cannot even step across a roll
// of 1e-300 s).
constexpr double kMinSize = 1e-6;
// Larger inputs are not scenarios; refusing them bounds the work of a bad input.
constexpr std::size_t kMaxBytes = std::size_t{16} << 20;
// The format nests five levels deep; anything much deeper is refused while parsing.
constexpr std::size_t kMaxDepth = 16;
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

// ---------------------------------------------------------------------------------------
// A YAML tree with a line for every node, built from the parser's events, so that keys
// keep their order and duplicates, and anchors, aliases and tags can be refused.

struct YNode {
  enum class Kind { null, scalar, sequence, map };
  Kind kind = Kind::null;
  int line = 1;       // 1-based
  bool plain = true;  // a scalar written without quotes or block indicators
  std::string value;
  std::vector<YNode> items;  // a sequence's items; a map's keys and values, alternating
};

int line_of(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 1; }

// A value quoted in a message, shortened when long.
std::string shown(std::string_view text) {
  constexpr std::size_t kShown = 40;
  if (text.size() <= kShown) return "'" + std::string(text) + "'";
  return "'" + std::string(text.substr(0, kShown)) + "...'";
}

std::string join(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string index_path(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

// What a node is, for "must be X, got Y".
std::string describe(const YNode& node) {
  switch (node.kind) {
    case YNode::Kind::null:
      return "nothing (null)";
    case YNode::Kind::sequence:
      return "a list";
    case YNode::Kind::map:
      return "a map";
    case YNode::Kind::scalar:
      break;
  }
  return (node.plain ? "" : "the string ") + shown(node.value);
}

// Refusals raised while the parser runs (anchors, aliases, tags, depth, documents).
struct Refusal {
  int line;
  std::string what;
};

class TreeBuilder : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) throw Refusal{line_of(mark), "a second YAML document is not allowed"};
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    refuse_anchor(mark, anchor);
    add(YNode{YNode::Kind::null, line_of(mark), true, {}, {}});
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    throw Refusal{line_of(mark), "YAML aliases (*name) are not allowed"};
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    refuse_anchor(mark, anchor);
    // The parser tags an untagged plain scalar "?" and an untagged quoted one "!".
    if (tag != "?" && tag != "!") refuse_tag(mark, tag);
    add(YNode{YNode::Kind::scalar, line_of(mark), tag == "?", value, {}});
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, tag, anchor, YNode::Kind::sequence);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, tag, anchor, YNode::Kind::map);
  }
  void OnMapEnd() override { close(); }
  void OnAnchor(const YAML::Mark& mark, const std::string&) override {
    throw Refusal{line_of(mark), "YAML anchors (&name) are not allowed"};
  }

  const std::optional<YNode>& root() const { return root_; }

  // The field path of the place the parser has reached, for errors raised mid-parse.
  std::string path() const {
    std::string p;
    for (const YNode& open_node : stack_) {
      if (open_node.kind == YNode::Kind::sequence) {
        p = index_path(p, open_node.items.size());
      } else if (open_node.items.size() % 2 == 1) {
        p = join(p, escape_control(open_node.items.back().value));
      }
    }
    return p;
  }

 private:
  void refuse_anchor(const YAML::Mark& mark, YAML::anchor_t anchor) const {
    if (anchor != YAML::NullAnchor)
      throw Refusal{line_of(mark), "YAML anchors (&name) are not allowed"};
  }
  [[noreturn]] static void refuse_tag(const YAML::Mark& mark, const std::string& tag) {
    throw Refusal{line_of(mark), "YAML tags are not allowed (got " + shown(tag) + ")"};
  }
  void open(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
            YNode::Kind kind) {
    refuse_anchor(mark, anchor);
    if (tag != "?") refuse_tag(mark, tag);
    if (stack_.size() >= kMaxDepth) {
      throw Refusal{line_of(mark), "nested deeper than " + std::to_string(kMaxDepth) + " levels"};
    }
    stack_.push_back(YNode{kind, line_of(mark), true, {}, {}});
  }
  void close() {
    YNode done = std::move(stack_.back());
    stack_.pop_back();
    add(std::move(done));
  }
  void add(YNode node) {
    if (stack_.empty()) {
      root_ = std::move(node);
    } else {
      stack_.back().items.push_back(std::move(node));
    }
  }

  int documents_ = 0;
  std::vector<YNode> stack_;
  std::optional<YNode> root_;
};

// The first byte that makes `text` not a UTF-8 text file (a NUL or other control byte,
// a malformed UTF-8 sequence), or npos.
std::size_t first_binary_byte(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x80) {
      if ((byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r') || byte == 0x7f) return i;
      ++i;
      continue;
    }
    // A multi-byte sequence: its length from the lead byte, shortest forms only.
    std::size_t length = 0;
    unsigned char second_lo = 0x80;
    unsigned char second_hi = 0xbf;
    if (byte >= 0xc2 && byte <= 0xdf) {
      length = 2;
    } else if (byte >= 0xe0 && byte <= 0xef) {
      length = 3;
      if (byte == 0xe0) second_lo = 0xa0;
      if (byte == 0xed) second_hi = 0x9f;
    } else if (byte >= 0xf0 && byte <= 0xf4) {
      length = 4;
      if (byte == 0xf0) second_lo = 0x90;
      if (byte == 0xf4) second_hi = 0x8f;
    } else {
      return i;
    }
    if (i + length > text.size()) return i;
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      const unsigned char lo = k == 1 ? second_lo : 0x80;
      const unsigned char hi = k == 1 ? second_hi : 0xbf;
      if (next < lo || next > hi) return i;
    }
    i += length;
  }
  return std::string_view::npos;
}

// ---------------------------------------------------------------------------------------
// Reading the tree into a Scenario.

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
  explicit Loader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(int line, const std::string& path, const std::string& what) const {
    throw InputError(escape_control(source_ + " line " + std::to_string(line) + ": " +
                                    (path.empty() ? std::string("(document)") : path) + ": " +
                                    what));
  }
  [[noreturn]] void fail(const Field& f, const std::string& what) const {
    fail(f.line, f.path, what);
  }

  Scenario read(const YNode& root) const;
  Task read_task(const YNode& root) const;

 private:
  // A map's entries, checked against the keys it may have: every key a name, none
  // unknown, none given twice.
  class MapView {
   public:
    MapView(const Loader& loader, const Field& field, std::initializer_list<std::string_view> keys)
        : loader_(loader), field_(field) {
      if (field.node->kind != YNode::Kind::map) {
        loader.fail(field, "must be a map, got " + describe(*field.node));
      }
      const std::vector<YNode>& items = field.node->items;
      for (std::size_t i = 0; i + 1 < items.size(); i += 2) {
        const YNode& key = items[i];
        const YNode& value = items[i + 1];
        if (key.kind != YNode::Kind::scalar) {
          loader.fail(key.line, field.path, "keys must be names, got " + describe(key));
        }
        const std::string path = join(field.path, key.value);
        if (std::find(keys.begin(), keys.end(), key.value) == keys.end()) {
          std::string expected;
          for (const std::string_view k : keys) {
            if (!expected.empty()) expected += ", ";
            expected += k;
          }
          loader.fail(key.line, path, "unknown key (expected one of: " + expected + ")");
        }
        for (const Entry& earlier : entries_) {
          if (earlier.key == key.value) {
            loader.fail(
                key.line, path,
                "duplicated key (first given at line " + std::to_string(earlier.key_line) + ")");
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

  std::shared_ptr<const Curve> object(const Field& f) const;
  FingerModel finger(const Field& f, const FingerModel& defaults) const;
  void hand(const Field& f, Model& model) const;
  void integrator(const Field& f, IntegratorSettings& settings) const;
  FingerPlacement initial_finger(const Field& f, std::optional<Field>& u_field) const;
  std::vector<std::optional<Field>> initial(const Field& f, Scenario& s,
                                            bool fingers_optional = false) const;
  // The keys a scenario and a task share (everything but phases, goal and planner); the
  // initial contacts' u fields.
  std::vector<std::optional<Field>> common(const MapView& m, Scenario& s,
                                           bool fingers_optional) const;
  void check_curve(const MapView& m, const Scenario& s) const;
  Goal goal(const Field& f) const;
  PlannerSettings planner(const Field& f) const;
  RollPhase roll(const Field& f) const;
  GaitPhase gait(const Field& f, std::size_t finger_count) const;
  Phase phase(const Field& f, std::size_t finger_count) const;
  void check_reach(const Scenario& s, const std::vector<std::optional<Field>>& initial_u,
                   const std::vector<Field>& phases) const;
  void check_initial_interference(const Scenario& s, const Field& initial) const;

  std::string source_;
};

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

FingerModel Loader::finger(const Field& f, const FingerModel& defaults) const {
  const MapView m(*this, f, {"base", "links", "tip_radius", "link_width", "joint_limits_deg"});
  FingerModel finger = defaults;
  const std::array<double, 3> base = reals<3>(m.require("base"));
  finger.X_WB = Pose2{Vec2(base[0], base[1]), base[2] * kDegToRad};
  finger.links = reals<3>(m.require("links"), Sign::size);
  if (const auto r = m.get("tip_radius")) finger.tip_radius = real(*r, Sign::size);
  if (const auto w = m.get("link_width")) finger.link_width = real(*w, Sign::size);
  if (const auto limits = m.get("joint_limits_deg")) {
    const std::vector<Field> joints = list(*limits);
    if (joints.size() != 3) {
      fail(*limits, "must be a list of 3 entries, [lo, hi] or null per joint, got " +
                        std::to_string(joints.size()));
    }
    for (std::size_t j = 0; j < 3; ++j) {
      if (joints[j].node->kind == YNode::Kind::null) continue;
      const std::array<double, 2> lo_hi = angles<2>(joints[j]);
      if (!(lo_hi[0] < lo_hi[1])) {
        fail(joints[j], "lower limit must be < upper limit, got [" +
                            joints[j].node->items[0].value + ", " + joints[j].node->items[1].value +
                            "]");
      }
      finger.limits[j] = JointLimits{lo_hi[0], lo_hi[1]};
    }
  }
  return finger;
}

void Loader::hand(const Field& f, Model& model) const {
  const MapView m(*this, f, {"tip_radius", "link_width", "self_interference", "fingers"});
  FingerModel defaults;
  if (const auto r = m.get("tip_radius")) defaults.tip_radius = real(*r, Sign::size);
  if (const auto w = m.get("link_width")) defaults.link_width = real(*w, Sign::size);
  if (const auto si = m.get("self_interference")) model.self_interference = boolean(*si);
  const Field fingers = m.require("fingers");
  const std::vector<Field> items = list(fingers);
  if (items.empty()) fail(fingers, "needs at least one finger");
  if (items.size() > static_cast<std::size_t>(kMaxContacts)) {
    fail(fingers, "has " + std::to_string(items.size()) + " fingers; at most " +
                      std::to_string(kMaxContacts) + " (the contact modes' bit masks)");
  }
  for (const Field& item : items) model.fingers.push_back(finger(item, defaults));
}

void Loader::integrator(const Field& f, IntegratorSettings& settings) const {
  const MapView m(
      *this, f,
      {"method", "rtol", "atol", "max_steps", "min_step", "max_step", "max_error_test_failures",
       "max_convergence_failures", "max_nonlinear_iterations"});
  if (const auto method = m.get("method")) {
    const std::string name = text(*method);
    if (name == "adams") {
      settings.method = IntegratorSettings::Method::adams;
    } else if (name == "bdf") {
      settings.method = IntegratorSettings::Method::bdf;
    } else {
      fail(*method, "must be adams or bdf, got " + shown(name));
    }
  }
  if (const auto rtol = m.get("rtol")) {
    settings.rtol = real(*rtol, Sign::positive);
    if (settings.rtol > kMaxRtol) fail(*rtol, "must be in (0, 0.1], got " + rtol->node->value);
  }
  if (const auto atol = m.get("atol")) settings.atol = real(*atol, Sign::positive);
  if (const auto steps = m.get("max_steps")) {
    settings.max_steps = static_cast<long>(integer(*steps, 1, kMaxSteps));
  }
  // CVODE's step bounds (0: none) and per-step limits (model.h: IntegratorSettings).
  if (const auto h = m.get("min_step")) settings.min_step = real(*h, Sign::non_negative);
  if (const auto h = m.get("max_step")) settings.max_step = real(*h, Sign::non_negative);
  if (settings.max_step > 0.0 && settings.min_step > settings.max_step) {
    fail(*m.get("min_step"), "must not exceed max_step (" + format_double(settings.max_step) +
                                 "), got " + format_double(settings.min_step));
  }
  if (const auto k = m.get("max_error_test_failures"))
    settings.max_error_test_failures = static_cast<int>(integer(*k, 1, 1000));
  if (const auto k = m.get("max_convergence_failures"))
    settings.max_convergence_failures = static_cast<int>(integer(*k, 1, 1000));
  if (const auto k = m.get("max_nonlinear_iterations"))
    settings.max_nonlinear_iterations = static_cast<int>(integer(*k, 1, 1000));
}

// One entry of initial.fingers; u_field is set to the contact's u when there is one.
FingerPlacement Loader::initial_finger(const Field& f, std::optional<Field>& u_field) const {
  const MapView m(*this, f, {"contact", "joints_deg"});
  FingerPlacement placement;
  const auto contact = m.get("contact");
  const auto joints = m.get("joints_deg");
  if (contact && joints) fail(f, "give either contact or joints_deg, not both");
  if (!contact && !joints) {
    fail(f, "needs contact: {u, phi3_deg, elbow} or joints_deg: [q1, q2, q3]");
  }
  if (joints) {
    placement.joints = angles<3>(*joints);
    return placement;
  }
  const MapView c(*this, *contact, {"u", "phi3_deg", "elbow"});
  u_field = c.require("u");
  placement.u = contact_u(*u_field);
  if (const auto phi3 = c.get("phi3_deg"))
    placement.phi3 = degrees(*phi3);
  else
    placement.choose_phi3 = true;
  if (const auto e = c.get("elbow"))
    placement.elbow = elbow(*e);
  else
    placement.choose_elbow = placement.choose_phi3;
  return placement;
}

std::vector<std::optional<Field>> Loader::initial(const Field& f, Scenario& s,
                                                  bool fingers_optional) const {
  const MapView m(*this, f, {"pose", "fingers"});
  const std::array<double, 3> pose = reals<3>(m.require("pose"));
  s.initial_pose = Pose2{Vec2(pose[0], pose[1]), pose[2] * kDegToRad};
  if (fingers_optional && !m.has("fingers")) return {};
  const Field fingers = m.require("fingers");
  const std::vector<Field> items = list(fingers);
  if (items.size() != s.model.fingers.size()) {
    fail(fingers, "has " + std::to_string(items.size()) +
                      (items.size() == 1 ? " entry" : " entries") + " but hand.fingers has " +
                      std::to_string(s.model.fingers.size()) + "; give one per finger");
  }
  std::vector<std::optional<Field>> u_fields(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    s.initial.push_back(initial_finger(items[i], u_fields[i]));
  }

  // No two initial contacts at the same place on the object.
  for (std::size_t j = 0; j < s.initial.size(); ++j) {
    if (!s.initial[j].u) continue;
    for (std::size_t i = 0; i < j; ++i) {
      if (!s.initial[i].u) continue;
      const double d = std::abs(wrap_parameter(*s.initial[j].u) - wrap_parameter(*s.initial[i].u));
      if (std::min(d, kTwoPi - d) < kCoincidentU) {
        fail(*u_fields[j], "coincides with the contact of finger " + std::to_string(i + 1));
      }
    }
  }
  return u_fields;
}

RollPhase Loader::roll(const Field& f) const {
  const MapView m(*this, f,
                  {"rotation_deg", "center", "translation", "duration", "rolling_weight", "until"});
  RollPhase roll;
  if (const auto r = m.get("rotation_deg")) roll.rotation = degrees(*r);
  if (const auto c = m.get("center")) {
    const std::array<double, 2> v = reals<2>(*c);
    roll.center = Vec2(v[0], v[1]);
  }
  if (const auto t = m.get("translation")) {
    const std::array<double, 2> v = reals<2>(*t);
    roll.translation = Vec2(v[0], v[1]);
  }
  if (const auto d = m.get("duration")) roll.duration = real(*d, Sign::size);
  if (const auto w = m.get("rolling_weight")) roll.rolling_weight = real(*w, Sign::non_negative);
  if (const auto u = m.get("until")) {
    const std::string name = text(*u);
    if (name == "end") {
      roll.until = RollPhase::Until::end;
    } else if (name == "event") {
      roll.until = RollPhase::Until::event;
    } else {
      fail(*u, "must be end or event, got " + shown(name));
    }
  }
  return roll;
}

GaitPhase Loader::gait(const Field& f, std::size_t finger_count) const {
  const MapView m(*this, f,
                  {"finger", "u", "phi3_deg", "elbow", "joints_deg", "duration", "lift", "samples",
                   "via", "via_joints_deg", "seed"});
  GaitPhase gait;
  const Field finger = m.require("finger");
  gait.finger = static_cast<int>(integer(finger, 1, static_cast<long long>(finger_count))) - 1;

  // The target: in contact at u, or parked at joints_deg (with u absent or null).
  const auto u = m.get("u");
  const bool to_contact = u && u->node->kind != YNode::Kind::null;
  const auto joints = m.get("joints_deg");
  if (to_contact && joints) fail(*joints, "give either u or joints_deg, not both");
  if (to_contact) {
    gait.target.u = contact_u(*u);
    if (const auto phi3 = m.get("phi3_deg"))
      gait.target.phi3 = degrees(*phi3);
    else
      gait.target.choose_phi3 = true;
    if (const auto e = m.get("elbow"))
      gait.target.elbow = elbow(*e);
    else
      gait.target.choose_elbow = gait.target.choose_phi3;
  } else {
    if (!joints) {
      fail(f.line, join(f.path, "u"),
           "missing: give u (the new contact) or u: null with joints_deg (to park the finger)");
    }
    for (const char* contact_only : {"phi3_deg", "elbow"}) {
      if (const auto extra = m.get(contact_only))
        fail(*extra, "only with a contact u, not with joints_deg");
    }
    gait.target.joints = angles<3>(*joints);
  }
  if (const auto d = m.get("duration")) gait.duration = real(*d, Sign::size);
  if (const auto l = m.get("lift")) gait.lift = real(*l, Sign::non_negative);
  if (const auto n = m.get("samples")) gait.samples = static_cast<int>(integer(*n, 1, kMaxSamples));

  // The waypoints of the transfer: tip-centre positions in O, or joint postures.
  const auto via = m.get("via");
  const auto via_joints = m.get("via_joints_deg");
  if (via && via_joints) fail(*via_joints, "give either via or via_joints_deg, not both");
  if (via) {
    for (const Field& item : list(*via)) {
      const std::array<double, 2> p = reals<2>(item);
      gait.via.emplace_back(p[0], p[1]);
    }
  }
  if (via_joints) {
    for (const Field& item : list(*via_joints)) gait.via_joints.push_back(angles<3>(item));
  }
  if (const auto seed = m.get("seed")) {
    gait.seed = static_cast<std::uint32_t>(integer(*seed, 0, kMaxSeed));
  }
  return gait;
}

Phase Loader::phase(const Field& f, std::size_t finger_count) const {
  const MapView m(*this, f, {"roll", "gait"});
  if (m.size() != 1) {
    fail(f, m.size() == 0 ? "must be one of roll: {...} or gait: {...}"
                          : "has both roll and gait; give one per phase entry");
  }
  if (const auto r = m.get("roll")) return roll(*r);
  return gait(m.require("gait"), finger_count);
}

std::vector<std::optional<Field>> Loader::common(const MapView& m, Scenario& s,
                                                 bool fingers_optional) const {
  s.source = source_;
  s.model.curve = object(m.require("object"));
  const Field mu = m.require("mu");
  s.model.mu = real(mu, Sign::positive);
  if (s.model.mu > kMaxMu) {
    fail(mu, "above 10 is not a friction coefficient (a percent? write 0.3 for 30 %), got " +
                 mu.node->value);
  }
  hand(m.require("hand"), s.model);
  std::vector<std::optional<Field>> initial_u = initial(m.require("initial"), s, fingers_optional);
  if (const auto i = m.get("integrator")) integrator(*i, s.model.integrator);
  if (const auto c = m.get("clearance_threshold")) {
    s.model.clearance_threshold = real(*c, Sign::non_negative);
  }
  if (const auto c = m.get("curve_tolerance")) s.model.curve_tolerance = real(*c, Sign::positive);
  if (const auto fr = m.get("frames")) s.frames = static_cast<int>(integer(*fr, 1, kMaxFrames));
  return initial_u;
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
  const Field top{&root, root.line, ""};
  const MapView m(*this, top,
                  {"object", "mu", "hand", "initial", "integrator", "clearance_threshold",
                   "curve_tolerance", "frames", "phases"});
  Scenario s;
  const std::vector<std::optional<Field>> initial_u = common(m, s, false);
  const Field phases = m.require("phases");
  const std::vector<Field> items = list(phases);
  if (items.empty()) fail(phases, "is empty; give at least one roll or gait");
  for (const Field& item : items) s.phases.push_back(phase(item, s.model.fingers.size()));
  check_curve(m, s);
  check_reach(s, initial_u, items);
  check_initial_interference(s, m.require("initial"));
  return s;
}

Goal Loader::goal(const Field& f) const {
  const MapView m(*this, f, {"rotation_deg", "translation", "tolerance_deg"});
  Goal g;
  g.rotation = degrees(m.require("rotation_deg"));
  if (const auto t = m.get("translation")) {
    const std::array<double, 2> v = reals<2>(*t);
    g.translation = Vec2(v[0], v[1]);
  }
  if (const auto t = m.get("tolerance_deg")) g.tolerance = degrees(*t);
  if (!(g.tolerance > 0.0)) {
    fail(*m.get("tolerance_deg"), "must be > 0, got " + m.get("tolerance_deg")->node->value);
  }
  return g;
}

PlannerSettings Loader::planner(const Field& f) const {
  const MapView m(*this, f, {"max_stages", "min_epsilon", "seed", "budget"});
  PlannerSettings p;
  if (const auto k = m.get("max_stages")) p.max_stages = static_cast<int>(integer(*k, 1, 1000));
  if (const auto e = m.get("min_epsilon")) p.min_epsilon = real(*e, Sign::non_negative);
  if (const auto k = m.get("seed")) p.seed = static_cast<std::uint32_t>(integer(*k, 0, kMaxSeed));
  if (const auto k = m.get("budget")) p.budget = static_cast<long>(integer(*k, 1, kMaxSteps));
  return p;
}

Task Loader::read_task(const YNode& root) const {
  const Field top{&root, root.line, ""};
  const MapView m(*this, top,
                  {"object", "mu", "hand", "initial", "integrator", "clearance_threshold",
                   "curve_tolerance", "frames", "goal", "planner", "phases"});
  if (m.has("phases")) fail(*m.get("phases"), "a task has no phases: the planner finds them");
  Task t;
  const std::vector<std::optional<Field>> initial_u = common(m, t.scenario, true);
  t.initial_given = !t.scenario.initial.empty();
  t.goal = goal(m.require("goal"));
  if (const auto p = m.get("planner")) t.planner = planner(*p);
  check_curve(m, t.scenario);
  if (t.initial_given) {
    check_reach(t.scenario, initial_u, {});
    check_initial_interference(t.scenario, m.require("initial"));
  }
  return t;
}

// The entry `key` of a map that has been read already (so it is there), at its key's line.
Field entry(const Field& map, std::string_view key) {
  const std::vector<YNode>& items = map.node->items;
  for (std::size_t i = 0; i + 1 < items.size(); i += 2) {
    if (items[i].value == key) return Field{&items[i + 1], items[i].line, join(map.path, key)};
  }
  return map;
}

// Pre-flight: every initial contact and every gait's target contact within its finger's
// reach (placement.h: a posture the placement allows reaches the contact, and for a gait
// its whole approach), and no gait's target on a contact known to be held by another
// finger. The object's motion is prescribed (RollPhase), so its pose where each gait
// starts is known before simulating: the initial pose carried through the rolls before
// it (a roll with until: end completes its motion or fails the run). After a roll that
// ends at its first event (until: event) the pose is not known before simulating, and the
// gaits after it are left to the simulator.
void Loader::check_reach(const Scenario& s, const std::vector<std::optional<Field>>& initial_u,
                         const std::vector<Field>& phases) const {
  for (std::size_t i = 0; i < s.initial.size(); ++i) {
    const FingerPlacement& p = s.initial[i];
    if (!p.u || !reachable_postures(s.model, static_cast<int>(i), s.initial_pose, *p.u, p,
                                    Approach{0.0, 1}, 1)
                     .empty())
      continue;
    fail(*initial_u[i], "finger " + std::to_string(i + 1) +
                            " cannot reach the contact at u = " + format_double(*p.u) + " " +
                            posture_words(p) + " (inverse kinematics has no solution)");
  }
  Pose2 X_WO = s.initial_pose;
  // The contacts known before simulating: the initial ones and those gaits put down,
  // until a roll moves them.
  std::vector<std::optional<double>> known(s.initial.size());
  for (std::size_t i = 0; i < s.initial.size(); ++i) known[i] = s.initial[i].u;
  for (std::size_t k = 0; k < s.phases.size(); ++k) {
    if (const auto* roll = std::get_if<RollPhase>(&s.phases[k])) {
      // From a roll that may stop early on, the object's pose is the simulator's to know.
      if (roll->until == RollPhase::Until::event) return;
      const ObjectMotion motion{X_WO,           0.0,          roll->duration,
                                roll->rotation, roll->center, roll->translation};
      X_WO = motion.pose(roll->duration);
      std::fill(known.begin(), known.end(), std::nullopt);
      continue;
    }
    const GaitPhase& gait = std::get<GaitPhase>(s.phases[k]);
    const auto f = static_cast<std::size_t>(gait.finger);
    known[f] = gait.target.u;
    if (!gait.target.u) continue;
    for (std::size_t i = 0; i < known.size(); ++i) {
      if (i == f || !known[i]) continue;
      const double d = std::abs(wrap_parameter(*gait.target.u) - wrap_parameter(*known[i]));
      if (std::min(d, kTwoPi - d) < kCoincidentU) {
        fail(entry(entry(phases[k], "gait"), "u"), "coincides with the contact of finger " +
                                                       std::to_string(i + 1) +
                                                       " (u = " + format_double(*known[i]) + ")");
      }
    }
    if (!reachable_postures(s.model, gait.finger, X_WO, *gait.target.u, gait.target,
                            Approach{gait.lift, gait.samples}, 1)
             .empty())
      continue;
    const Field where{phases[k].node, phases[k].line, phases[k].path + ".gait"};
    fail(where,
         unreachable_target_message(gait.finger, *gait.target.u, gait.target, gait.lift, X_WO));
  }
}

// No bodies that must not touch overlap in the initial state, and none is within
// clearance_threshold when the first phase is a roll (the roll could not start: the
// simulator checks the same clearance there). The state is the simulator's own
// (initial_state, with the postures the engine chooses), checked by the same
// InterferenceChecker the run uses.
void Loader::check_initial_interference(const Scenario& s, const Field& initial) const {
  State state;
  try {
    state = initial_state(s);
  } catch (const InputError& e) {
    std::string what = e.what();
    if (what.starts_with(s.source + ": ")) what.erase(0, s.source.size() + 2);
    fail(initial, what);
  }
  std::vector<bool> touching(state.contacts.size());
  for (std::size_t i = 0; i < touching.size(); ++i) touching[i] = state.contacts[i].touching;
  const ClearanceReport c = InterferenceChecker(s.model).check(state.X_WO, state.q, touching);
  if (c.clearance <= 0.0) {
    fail(initial, c.closest + " overlap (distance 0) in the initial state");
  }
  const bool roll_first = !s.phases.empty() && std::holds_alternative<RollPhase>(s.phases.front());
  if (roll_first && c.clearance <= s.model.clearance_threshold) {
    fail(initial, c.closest + " are " + format_significant(c.clearance, 6) +
                      " apart, at or below " + "clearance_threshold " +
                      format_double(s.model.clearance_threshold) + " where the first roll starts");
  }
}

// ---------------------------------------------------------------------------------------
// Writing.

// The shortest degree value d with d · kDegToRad == rad: the candidates are the doubles
// next to rad / kDegToRad (a degree value read from a file is among them). When none
// converts back exactly the nearest is taken.
std::string format_degrees(double rad) {
  if (rad == 0.0 || !std::isfinite(rad)) return format_double(rad);
  constexpr int kReach = 4;
  double d = rad / kDegToRad;
  for (int i = 0; i < kReach; ++i) d = std::nextafter(d, -std::numeric_limits<double>::infinity());
  std::string best;
  double best_error = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 2 * kReach; ++i) {
    const double error = std::abs(d * kDegToRad - rad);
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

}  // namespace

namespace {

// The YAML tree of a scenario or task file, with its text checks: not huge, not binary, one
// document, no anchors, aliases or tags.
YNode parse_tree(const Loader& loader, const std::string& yaml_text) {
  // Text files only, and not huge ones.
  if (yaml_text.size() > kMaxBytes) {
    loader.fail(
        1, "",
        "the file is larger than " + std::to_string(kMaxBytes >> 20) + " MiB; not a scenario");
  }
  if (const std::size_t bad = first_binary_byte(yaml_text); bad != std::string::npos) {
    const auto line =
        1 + std::count(yaml_text.begin(), yaml_text.begin() + static_cast<long>(bad), '\n');
    loader.fail(static_cast<int>(line), "",
                "binary data (byte " + std::to_string(bad + 1) + "), not a YAML text file");
  }

  // The YAML tree, with anchors, aliases, tags and extra documents refused as they come.
  std::istringstream in(yaml_text);
  TreeBuilder builder;
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(builder)) {
    }
  } catch (const Refusal& r) {
    loader.fail(r.line, builder.path(), r.what);
  } catch (const YAML::Exception& e) {
    loader.fail(line_of(e.mark), builder.path(), "YAML syntax error: " + e.msg);
  }
  if (!builder.root()) loader.fail(1, "", "the file is empty (no YAML document)");
  return *builder.root();
}

// The text of a scenario or task file (at most kMaxBytes), or an InputError naming it.
std::string read_text(const std::string& path, const char* what) {
  std::string text;
  switch (read_bounded(path, kMaxBytes, text)) {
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

Scenario parse_scenario(const std::string& yaml_text, const std::string& source) {
  const Loader loader(source);
  return loader.read(parse_tree(loader, yaml_text));
}

Task parse_task(const std::string& yaml_text, const std::string& source) {
  const Loader loader(source);
  return loader.read_task(parse_tree(loader, yaml_text));
}

Task load_task(const std::string& path) { return parse_task(read_text(path, "task"), path); }

std::vector<double> placement_phi3_candidates(const FingerPlacement& p, double normal) {
  if (!p.choose_phi3) return {p.phi3};
  constexpr int kSteps = 12;  // 5° steps up to ±60°
  std::vector<double> out;
  out.reserve(2 * kSteps + 1);
  for (int k = -kSteps; k <= kSteps; ++k) out.push_back(normal + k * (kTwoPi / 72.0));
  return out;
}

Scenario load_scenario(const std::string& path) {
  return parse_scenario(read_text(path, "scenario"), path);
}

namespace {

// ", phi3_deg: …, elbow: …" of a contact placement, leaving out what the engine chooses.
std::string posture(const FingerPlacement& p) {
  std::string out;
  if (!p.choose_phi3) out += ", phi3_deg: " + format_degrees(p.phi3);
  if (!p.choose_elbow) out += ", elbow: " + std::to_string(p.elbow);
  return out;
}

}  // namespace

std::string scenario_to_yaml(const Scenario& s) {
  const Model& model = s.model;
  std::string out;
  out += "# fingergait scenario, fully resolved: every default written out.\n";
  out += "object: " + yaml_string(model.curve ? model.curve->spec() : std::string()) + "\n";
  out += "mu: " + fmt(model.mu) + "\n";

  out += std::string("hand:\n  self_interference: ") +
         (model.self_interference ? "true" : "false") + "\n  fingers:\n";
  for (const FingerModel& f : model.fingers) {
    out += "    - base: " + pose(f.X_WB) + "\n";
    out += "      links: " + list_of({fmt(f.links[0]), fmt(f.links[1]), fmt(f.links[2])}) + "\n";
    out += "      tip_radius: " + fmt(f.tip_radius) + "\n";
    out += "      link_width: " + fmt(f.link_width) + "\n";
    std::string limits[3];
    for (std::size_t j = 0; j < 3; ++j) {
      limits[j] =
          f.limits[j]
              ? list_of({format_degrees(f.limits[j]->lower), format_degrees(f.limits[j]->upper)})
              : "null";
    }
    out += "      joint_limits_deg: " + list_of({limits[0], limits[1], limits[2]}) + "\n";
  }

  out += "initial:\n  pose: " + pose(s.initial_pose) + "\n  fingers:\n";
  for (const FingerPlacement& p : s.initial) {
    if (p.u) {
      out += "    - contact: {u: " + fmt(*p.u) + posture(p) + "}\n";
    } else {
      out += "    - joints_deg: " + degrees3(p.joints.value_or(std::array<double, 3>{})) + "\n";
    }
  }

  const IntegratorSettings& in = model.integrator;
  out += std::string("integrator: {method: ") +
         (in.method == IntegratorSettings::Method::bdf ? "bdf" : "adams") +
         ", rtol: " + fmt(in.rtol) + ", atol: " + fmt(in.atol) +
         ", max_steps: " + std::to_string(in.max_steps) + ", min_step: " + fmt(in.min_step) +
         ", max_step: " + fmt(in.max_step) +
         ", max_error_test_failures: " + std::to_string(in.max_error_test_failures) +
         ", max_convergence_failures: " + std::to_string(in.max_convergence_failures) +
         ", max_nonlinear_iterations: " + std::to_string(in.max_nonlinear_iterations) + "}\n";
  out += "clearance_threshold: " + fmt(model.clearance_threshold) + "\n";
  out += "curve_tolerance: " + fmt(model.curve_tolerance) + "\n";
  out += "frames: " + std::to_string(s.frames) + "\n";

  out += "phases:\n";
  for (const Phase& phase : s.phases) {
    if (const auto* roll = std::get_if<RollPhase>(&phase)) {
      out += "  - roll: {rotation_deg: " + format_degrees(roll->rotation) +
             ", center: " + vec2(roll->center) + ", translation: " + vec2(roll->translation) +
             ", duration: " + fmt(roll->duration) +
             ", rolling_weight: " + fmt(roll->rolling_weight) +
             ", until: " + (roll->until == RollPhase::Until::event ? "event" : "end") + "}\n";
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
