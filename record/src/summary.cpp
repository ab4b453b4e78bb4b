// summary.json (summary.h): a writer and a reader, both driven by one table per map of the
// file (field_table.h's mechanism, the scenario YAML's).
#include "fingergait/record/summary.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <string_view>
#include <type_traits>
#include <utility>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/record/field_table.h"

namespace fingergait::record {

using namespace fingergait::sim;  // the scenario and run types the files hold
namespace {

using Json = nlohmann::ordered_json;

template <class T>
struct IsVector : std::false_type {};
template <class T>
struct IsVector<std::vector<T>> : std::true_type {};
template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <class T>
struct IsArray : std::false_type {};
template <class T, std::size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};

// ---- summary.json's maps as tables of fields (field_table.h, the YAML tables' mechanism) ----

class JsonReader;
// A field's value and its path ("phases[2].t_end") for messages.
struct JsonValue {
  const Json* json;
  std::string path;
};
// The JSON side of the field tables: a field is read through the JsonReader from its value;
// one missing is refused ("missing") or stays empty; it is written as a JSON value.
struct JsonFormat {
  using Reader = JsonReader;
  using Value = JsonValue;
  using Map = Json;
  using Text = Json;
};
template <class T>
using JsonField = FieldOf<JsonFormat, T>;

// Each map's table (its fields in the file's order), Table<T>::fields, below.
template <class T>
struct Table;

template <class T>
concept HasTable = requires {
  Table<T>::fields;
};

// A value as JSON: lists, optionals (null when empty) and maps by their table.
template <class T>
Json to_json(const T& value) {
  if constexpr (IsOptional<T>::value) {
    return value ? to_json(*value) : Json(nullptr);
  } else if constexpr (IsVector<T>::value || IsArray<T>::value) {
    Json a = Json::array();
    for (const auto& v : value) a.push_back(to_json(v));
    return a;
  } else if constexpr (HasTable<T>) {
    Json o = Json::object();
    for (const JsonField<T>& field : Table<T>::fields) {
      if (field.written == nullptr || field.written(value))
        o[std::string(field.key)] = field.write(value);
    }
    return o;
  } else {
    return Json(value);
  }
}

// The reader: each value checked for its type, each map's fields read in its table's order
// (the first missing one refused), then every key accounted for.
class JsonReader {
 public:
  explicit JsonReader(const std::string& source) : source_(source) {}

  template <class T>
  void from_json(const Json& v, const std::string& where, T& out) const {
    if constexpr (IsOptional<T>::value) {
      if (v.is_null()) {
        out.reset();
      } else {
        typename T::value_type x{};
        from_json(v, where, x);
        out = std::move(x);
      }
    } else if constexpr (IsVector<T>::value) {
      if (!v.is_array()) fail(where, "expected a list");
      out.clear();
      for (std::size_t i = 0; i < v.size(); ++i) {
        typename T::value_type x{};
        from_json(v[i], where + "[" + std::to_string(i) + "]", x);
        out.push_back(std::move(x));
      }
    } else if constexpr (IsArray<T>::value) {
      if (!v.is_array() || v.size() != out.size())
        fail(where, "expected a list of " + std::to_string(out.size()) + " numbers");
      for (std::size_t i = 0; i < out.size(); ++i)
        from_json(v[i], where + "[" + std::to_string(i) + "]", out[i]);
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!v.is_string()) fail(where, "expected a string");
      out = v.get<std::string>();
    } else if constexpr (std::is_floating_point_v<T>) {
      // +inf (a clearance with no pair of bodies to measure) is written as null.
      if (v.is_null()) {
        out = std::numeric_limits<T>::infinity();
        return;
      }
      if (!v.is_number()) fail(where, "expected a number");
      out = v.get<T>();
    } else if constexpr (std::is_integral_v<T>) {
      if (!v.is_number_integer()) fail(where, "expected an integer");
      out = v.get<T>();
    } else {
      if (!v.is_object()) fail(where, "expected an object");
      read_map(v, where, out);
    }
  }

  // The object `in` (at `path`, empty for the top level) into `out` by T's table.
  template <class T>
  void read_map(const Json& in, const std::string& path, T& out) const {
    const auto field_path = [&](std::string_view key) {
      return path.empty() ? std::string(key) : path + "." + std::string(key);
    };
    std::set<std::string, std::less<>> seen;
    for (const JsonField<T>& field : Table<T>::fields) {
      seen.emplace(field.key);
      const auto it = in.find(std::string(field.key));
      if (it == in.end()) {
        if (field.required) fail(field_path(field.key), "missing");
        if (field.absent != nullptr) field.absent(*this, in, out);
        continue;
      }
      field.read(*this, JsonValue{&*it, field_path(field.key)}, out);
    }
    for (auto it = in.begin(); it != in.end(); ++it)
      if (!seen.contains(it.key())) fail(field_path(it.key()), "not a field of summary.json");
  }

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(source_ + ": " + where + ": " + what);
  }

  const std::string& source_;
};

template <class M>
struct MemberOf;
template <class C, class T>
struct MemberOf<T C::*> {
  using Class = C;
  using Type = T;
};
template <auto M>
using ClassOf = typename MemberOf<decltype(M)>::Class;
template <auto M>
using TypeOf = typename MemberOf<decltype(M)>::Type;

template <auto M>
void read_member(const JsonReader& reader, const JsonValue& v, ClassOf<M>& into) {
  reader.from_json(*v.json, v.path, into.*M);
}
template <auto M>
Json write_member(const ClassOf<M>& from) {
  return to_json(from.*M);
}
// An optional member given: its value read as the value itself (a null number is +inf).
template <auto M>
void read_given(const JsonReader& reader, const JsonValue& v, ClassOf<M>& into) {
  typename TypeOf<M>::value_type x{};
  reader.from_json(*v.json, v.path, x);
  into.*M = std::move(x);
}
template <auto M>
Json write_given(const ClassOf<M>& from) {
  return to_json(*(from.*M));
}
template <auto M>
bool has_value(const ClassOf<M>& from) {
  return (from.*M).has_value();
}

// A field always written and required (an optional one written as null when empty).
template <auto M>
constexpr JsonField<ClassOf<M>> field(std::string_view key) {
  return {.key = key, .read = &read_member<M>, .write = &write_member<M>, .required = true};
}
// An optional field written only when it has a value, empty when missing.
template <auto M>
constexpr JsonField<ClassOf<M>> omitted_when_empty(std::string_view key) {
  return {.key = key, .read = &read_given<M>, .write = &write_given<M>, .written = &has_value<M>};
}

// The tables, in the file's order (summary.h).
using S = RunSummary;
template <>
struct Table<S::Finger> {
  static constexpr std::array fields{
      field<&S::Finger::base>("base"), field<&S::Finger::links>("links"),
      field<&S::Finger::link_width>("link_width"), field<&S::Finger::tip_radius>("tip_radius")};
};
template <>
struct Table<S::Phase> {
  static constexpr std::array fields{
      field<&S::Phase::kind>("kind"),
      field<&S::Phase::t_start>("t_start"),
      field<&S::Phase::t_end>("t_end"),
      omitted_when_empty<&S::Phase::finger>("finger"),
      field<&S::Phase::stopped_by>("stopped_by"),
      omitted_when_empty<&S::Phase::rotation>("rotation"),
      omitted_when_empty<&S::Phase::translation>("translation"),
      omitted_when_empty<&S::Phase::joint_speed_first>("joint_speed_first"),
      omitted_when_empty<&S::Phase::joint_speed_last>("joint_speed_last")};
};
template <>
struct Table<S::Event> {
  static constexpr std::array fields{field<&S::Event::t>("t"), field<&S::Event::phase>("phase"),
                                     field<&S::Event::cause>("cause")};
};
template <>
struct Table<S::Failure> {
  static constexpr std::array fields{field<&S::Failure::t>("t"), field<&S::Failure::phase>("phase"),
                                     field<&S::Failure::cause>("cause"),
                                     field<&S::Failure::kind>("kind")};
};
template <>
struct Table<S> {
  static constexpr std::array fields{
      field<&S::object>("object"),
      field<&S::mu>("mu"),
      field<&S::fingers>("fingers"),
      field<&S::phases>("phases"),
      field<&S::final_theta>("final_theta"),
      field<&S::steps>("steps"),
      field<&S::rhs_evals>("rhs_evals"),
      field<&S::events>("events"),
      field<&S::max_residual>("max_residual"),
      field<&S::min_clearance>("min_clearance"),
      omitted_when_empty<&S::min_clearance_rolls>("min_clearance_rolls"),
      omitted_when_empty<&S::min_clearance_gaits>("min_clearance_gaits"),
      omitted_when_empty<&S::mu_critical>("mu_critical"),
      omitted_when_empty<&S::mu_margin>("mu_margin"),
      field<&S::wall_s>("wall_s"),
      field<&S::rows>("rows"),
      field<&S::clearance_queries>("clearance_queries"),
      field<&S::curve_deviation>("curve_deviation"),
      field<&S::frames>("frames"),
      field<&S::failure>("failure")};
};

}  // namespace

RunSummary run_summary(const Scenario& sc, const RunResult& result, double wall_s) {
  const Trajectory& tr = result.trajectory;
  RunSummary s;
  s.object = sc.model.curve->spec();
  s.mu = sc.model.mu;
  for (const FingerModel& f : sc.model.fingers)
    s.fingers.push_back(
        {{f.X_WB.p.x(), f.X_WB.p.y(), f.X_WB.theta}, f.links, f.link_width, f.tip_radius});
  for (const PhaseRecord& p : tr.phases) {
    RunSummary::Phase ph;
    ph.kind = std::string(to_string(p.kind));
    ph.t_start = p.t_start;
    ph.t_end = p.t_end;
    if (p.kind != PhaseKind::roll) ph.finger = p.finger + 1;
    ph.stopped_by = stopped_by_text(p);
    if (p.kind != PhaseKind::gait) {
      ph.rotation = p.rotation;
      ph.translation = std::array<double, 2>{p.translation.x(), p.translation.y()};
    }
    ph.joint_speed_first = p.joint_speed_first;
    ph.joint_speed_last = p.joint_speed_last;
    s.phases.push_back(std::move(ph));
  }
  s.final_theta = result.final_state.X_WO.theta;
  s.steps = tr.steps;
  s.rhs_evals = tr.rhs_evals;
  for (const Event& e : tr.events) s.events.push_back({e.t, e.phase, to_string(e)});
  s.max_residual = tr.max_residual;
  s.min_clearance = tr.min_clearance;
  for (const TrajectoryRow& r : tr.rows) {
    std::optional<double>& m =
        r.kind == PhaseKind::gait ? s.min_clearance_gaits : s.min_clearance_rolls;
    if (std::isfinite(r.clearance)) m = std::min(m.value_or(r.clearance), r.clearance);
  }
  double mu = 0.0;
  for (const TrajectoryRow& r : tr.rows) mu = std::max(mu, r.mu_critical);
  if (!tr.rows.empty() && std::isfinite(mu)) {
    s.mu_critical = mu;
    if (mu > 0.0) s.mu_margin = sc.model.mu / mu;
  }
  s.wall_s = wall_s;
  s.rows = tr.rows.size();
  s.clearance_queries = tr.clearance_queries;
  s.curve_deviation = tr.curve_deviation;
  s.frames = sc.frames;
  if (result.failure)
    s.failure =
        RunSummary::Failure{result.failure->t(), result.failure->phase(), result.failure->what(),
                            std::string(to_string(result.failure->kind()))};
  return s;
}

std::string summary_json(const RunSummary& summary) { return to_json(summary).dump(2) + "\n"; }

RunSummary parse_summary_json(std::string_view text, const std::string& source) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {
    throw InputError(source + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(source + ": expected a JSON object");
  RunSummary s;
  JsonReader(source).read_map(j, "", s);
  return s;
}

RunSummary read_summary_json(const std::filesystem::path& path) {
  constexpr std::size_t kMaxBytes = std::size_t{16} << 20;
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(name + ": not a regular file, not a summary.json");
  std::string text;
  if (read_bounded(path, kMaxBytes, text) != ReadStatus::ok)
    throw InputError(name + ": cannot read the file");
  if (text.size() > kMaxBytes) throw InputError(name + ": larger than 16 MiB; not a summary.json");
  return parse_summary_json(text, name);
}

}  // namespace fingergait::record
