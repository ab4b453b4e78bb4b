// The object SPEC of the command line: "ellipse:A,B", "circle:R", "superellipse:A,B,P",
// "points:FILE".
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/error.h"

namespace fingergait {
namespace {

// The parameters of a numeric shape: its name, how its numbers are written, and their
// names in order.
struct ShapeForm {
  std::string_view kind;
  std::string_view count_words;
  std::vector<std::string_view> names;
  std::size_t lengths;  // the first `lengths` numbers are lengths
};

// Lengths beyond these are typos, not objects (scenarios bound every number by 1e6 too).
constexpr double kMinLength = 1e-6;
constexpr double kMaxLength = 1e6;

// Splits "a,b,c" at the commas (empty fields kept, so that "4," has two fields).
std::vector<std::string_view> split_fields(std::string_view text) {
  std::vector<std::string_view> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    if (comma == std::string_view::npos) {
      fields.push_back(text.substr(begin));
      return fields;
    }
    fields.push_back(text.substr(begin, comma - begin));
    begin = comma + 1;
  }
}

// Parses the fields of a numeric shape strictly: each a whole std::from_chars number,
// finite and > 0, and a length from 1e-6 to 1e6.
std::vector<double> parse_numbers(std::string_view spec, std::string_view parameters,
                                  const ShapeForm& form) {
  const std::string prefix = "object '" + std::string(spec) + "': ";
  std::string names;
  for (std::size_t i = 0; i < form.names.size(); ++i) {
    if (i > 0) names += ',';
    names += form.names[i];
  }
  const std::string usage =
      std::string(form.kind) + " needs " + std::string(form.count_words) + " " + names;
  const std::vector<std::string_view> fields = split_fields(parameters);
  if (fields.size() != form.names.size()) throw InputError(prefix + usage);

  std::vector<double> values;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string_view field = fields[i];
    const std::string name(form.names[i]);
    if (field.empty()) throw InputError(prefix + name + " is missing; " + usage);
    double value = 0.0;
    const char* last = field.data() + field.size();
    const auto result = std::from_chars(field.data(), last, value);
    if (result.ptr != last ||
        (result.ec != std::errc() && result.ec != std::errc::result_out_of_range)) {
      throw InputError(prefix + name + " = '" + std::string(field) + "' is not a number");
    }
    if (result.ec == std::errc::result_out_of_range || !std::isfinite(value)) {
      throw InputError(prefix + name + " = '" + std::string(field) + "' is not finite");
    }
    if (!(value > 0.0)) {
      throw InputError(prefix + name + " = '" + std::string(field) + "' must be > 0");
    }
    if (form.lengths > i && (value < kMinLength || value > kMaxLength)) {
      throw InputError(prefix + name + " = '" + std::string(field) +
                       "' is absurd; a length must be from 1e-6 to 1e6");
    }
    values.push_back(value);
  }
  return values;
}

}  // namespace

std::shared_ptr<const Curve> parse_object_spec(std::string_view spec) {
  const std::string prefix = "object '" + std::string(spec) + "': ";
  const std::size_t colon = spec.find(':');
  if (colon == std::string_view::npos) {
    throw InputError(prefix + "expected KIND:PARAMETERS, one of ellipse:A,B, circle:R, " +
                     "superellipse:A,B,P or points:FILE");
  }
  const std::string_view kind = spec.substr(0, colon);
  const std::string_view parameters = spec.substr(colon + 1);

  if (kind == "ellipse") {
    const auto v = parse_numbers(spec, parameters, {"ellipse", "two numbers", {"A", "B"}, 2});
    return make_ellipse(v[0], v[1]);
  }
  if (kind == "circle") {
    const auto v = parse_numbers(spec, parameters, {"circle", "one number", {"R"}, 1});
    return make_circle(v[0]);
  }
  if (kind == "superellipse") {
    const auto v =
        parse_numbers(spec, parameters, {"superellipse", "three numbers", {"A", "B", "P"}, 2});
    if (v[2] < 2.0) {
      throw InputError(prefix +
                       "superellipse exponent P must be ≥ 2 (smaller P has infinite curvature "
                       "at the axes)");
    }
    return make_superellipse(v[0], v[1], v[2]);
  }
  if (kind == "points") {
    if (parameters.empty()) throw InputError(prefix + "points needs a file name, points:FILE");
    return read_point_spline(std::string(parameters));
  }
  throw InputError(prefix + "unknown shape '" + std::string(kind) +
                   "' (expected ellipse, circle, superellipse or points)");
}

}  // namespace fingergait
