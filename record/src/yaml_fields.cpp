// The readers of single values and the map view of yaml_fields.h, with their one-line messages.
#include "fingergait/record/yaml_fields.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <system_error>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"

namespace fingergait::record::yaml {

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

void Loader::fail(int line, const std::string& path, const std::string& what) const {
  throw InputError(escape_control(source_ + (cites_lines() ? " line " + std::to_string(line) : "") +
                                  ": " + (path.empty() ? std::string("(document)") : path) + ": " +
                                  what));
}

Loader::MapView::MapView(const Loader& loader, const Field& field,
                         std::span<const std::string_view> keys)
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

double Loader::real(const Field& f, Sign sign) const {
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

long long Loader::integer(const Field& f, long long lo, long long hi) const {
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

std::vector<Field> Loader::list(const Field& f) const {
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

int Loader::elbow(const Field& f) const {
  const long long e =
      integer(f, std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max());
  if (e != 1 && e != -1) fail(f, "must be 1 or -1, got " + f.node->value);
  return static_cast<int>(e);
}

bool Loader::boolean(const Field& f) const {
  const YNode& n = *f.node;
  if (n.kind == YNode::Kind::scalar && n.plain && (n.value == "true" || n.value == "false")) {
    return n.value == "true";
  }
  fail(f, "must be true or false, got " + describe(n));
}

double Loader::contact_u(const Field& f) const {
  const double u = real(f);
  if (std::abs(u) > kTwoPi) {
    fail(f,
         "must be within [-2π, 2π]: u is in radians (the object parameter), got " + f.node->value);
  }
  return u;
}

Field entry(const Field& map, std::string_view key) {
  const std::vector<YNode>& items = map.node->items;
  for (std::size_t i = 0; i + 1 < items.size(); i += 2) {
    if (items[i].value == key) return Field{&items[i + 1], items[i].line, join(map.path, key)};
  }
  return map;
}

}  // namespace fingergait::record::yaml
