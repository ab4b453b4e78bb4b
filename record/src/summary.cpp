// summary.json (summary.h): a writer and a reader, both driven by the field lists of
// RunSummary.
#include "fingergait/record/summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <type_traits>
#include <utility>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"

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

// The writer: each field in order, into an ordered object.
class Writer {
 public:
  explicit Writer(Json& out) : out_(out) {}

  template <class T>
  void operator()(const char* key, const T& value) {
    out_[key] = to_json(value);
  }
  template <class T>
  void omitted_when_empty(const char* key, const std::optional<T>& value) {
    if (value) out_[key] = to_json(*value);
  }

  template <class T>
  static Json to_json(const T& value) {
    if constexpr (IsOptional<T>::value) {
      return value ? to_json(*value) : Json(nullptr);
    } else if constexpr (IsVector<T>::value || IsArray<T>::value) {
      Json a = Json::array();
      for (const auto& v : value) a.push_back(to_json(v));
      return a;
    } else if constexpr (std::is_class_v<T> && !std::is_same_v<T, std::string>) {
      Json o = Json::object();
      Writer w(o);
      T::fields(value, w);
      return o;
    } else {
      return Json(value);
    }
  }

 private:
  Json& out_;
};

// The reader: each field of an object, checked for its type, every key accounted for.
class Reader {
 public:
  Reader(const Json& in, std::string path, const std::string& source)
      : in_(in), path_(std::move(path)), source_(source) {}

  template <class T>
  void operator()(const char* key, T& value) {
    const Json* v = find(key);
    if (v == nullptr) fail(field(key), "missing");
    from_json(*v, field(key), value);
  }
  template <class T>
  void omitted_when_empty(const char* key, std::optional<T>& value) {
    const Json* v = find(key);
    if (v == nullptr) {
      value.reset();
      return;
    }
    T x{};
    from_json(*v, field(key), x);
    value = std::move(x);
  }
  // After the fields: no key left that is not one.
  void finish() const {
    for (auto it = in_.begin(); it != in_.end(); ++it)
      if (!seen_.contains(it.key())) fail(field(it.key().c_str()), "not a field of summary.json");
  }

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
      Reader r(v, where, source_);
      T::fields(out, r);
      r.finish();
    }
  }

 private:
  const Json* find(const char* key) {
    seen_.insert(key);
    const auto it = in_.find(key);
    return it == in_.end() ? nullptr : &*it;
  }
  std::string field(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(source_ + ": " + where + ": " + what);
  }

  const Json& in_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> seen_;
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

std::string summary_json(const RunSummary& summary) {
  return Writer::to_json(summary).dump(2) + "\n";
}

RunSummary parse_summary_json(std::string_view text, const std::string& source) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {
    throw InputError(source + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(source + ": expected a JSON object");
  RunSummary s;
  Reader reader(j, "", source);
  RunSummary::fields(s, reader);
  reader.finish();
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
