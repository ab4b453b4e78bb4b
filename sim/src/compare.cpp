#include "fingergait/sim/compare.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/core/types.h"

namespace fingergait::sim {
namespace {

// A trajectory.csv larger than this is refused (read_bounded: /dev/zero and the like end).
constexpr std::size_t kMaxTrajectoryBytes = std::size_t{1} << 30;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Row times closer than this (relative to the time, at least 1 s) are one node of an
// interpolant.
constexpr double kSameTime = 1e-10;

// A quoted excerpt of the input for an error message, cut short when long.
std::string quote(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string q(1, '\'');
  q.append(s.substr(0, kMax)).append(s.size() > kMax ? "...'" : "'");
  return q;
}

// "<prefix><i>" and "<prefix><i>_<j>", appended rather than prepended (GCC 12 warns,
// wrongly, about `"q" + std::to_string(i)`).
std::string numbered(const char* prefix, int i, int j = 0) {
  std::string s(prefix);
  s += std::to_string(i);
  if (j > 0) s.append("_").append(std::to_string(j));
  return s;
}

[[noreturn]] void refuse(const std::string& source, std::size_t line, const std::string& what) {
  throw InputError(source + " line " + std::to_string(line) + ": " + what);
}

// The fields of a line between separators (one field for a line without any).
std::vector<std::string_view> split(std::string_view line, char sep) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(sep, start);
    fields.push_back(line.substr(start, end - start));
    if (end == std::string_view::npos) return fields;
    start = end + 1;
  }
}

// A double that is the whole of `text`; NaN is never accepted.
bool parse_number(std::string_view text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return !text.empty() && ec == std::errc() && ptr == end && !std::isnan(value);
}

// Modes: groups of digits separated by single spaces, or nothing.
bool valid_modes(std::string_view text) {
  if (text.empty()) return true;
  if (text.front() == ' ' || text.back() == ' ') return false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' ? text[i - 1] == ' ' : (c < '0' || c > '9')) return false;
  }
  return true;
}

// One cell of a data line, checked against its column's kind.
Cell parse_cell(std::string_view text, ColumnKind kind, const std::string& column,
                const std::string& source, std::size_t line) {
  Cell cell{std::string(text), 0.0};
  const auto bad = [&](const std::string& expected) {
    refuse(source, line, "column " + column + ": expected " + expected + ", got " + quote(text));
  };
  switch (kind) {
    case ColumnKind::time:
    case ColumnKind::pose:
    case ColumnKind::joint:
    case ColumnKind::epsilon:
    case ColumnKind::residual:
      if (!parse_number(text, cell.value) || !std::isfinite(cell.value)) bad("a finite number");
      break;
    case ColumnKind::clearance:
      if (!parse_number(text, cell.value) || cell.value == -std::numeric_limits<double>::infinity())
        bad("a finite number or inf");
      break;
    case ColumnKind::parameter:
    case ColumnKind::slip:
      if (!text.empty() && (!parse_number(text, cell.value) || !std::isfinite(cell.value)))
        bad("a finite number or nothing");
      break;
    case ColumnKind::holding_force:
      if (!text.empty() && (!parse_number(text, cell.value) || cell.value < 0.0))
        bad("a number ≥ 0, inf or nothing");
      break;
    case ColumnKind::phase: {
      int phase = 0;
      const char* end = text.data() + text.size();
      const auto [ptr, ec] = std::from_chars(text.data(), end, phase);
      if (text.empty() || ec != std::errc() || ptr != end || phase < 0 ||
          std::to_string(phase) != text)
        bad("a phase number (0, 1, ...)");
      cell.value = phase;
      break;
    }
    case ColumnKind::kind:
      if (text != "roll" && text != "gait" && text != "slide") bad("roll, gait or slide");
      cell.value = text == "gait" ? 1.0 : text == "slide" ? 2.0 : 0.0;
      break;
    case ColumnKind::contact:
    case ColumnKind::fc:
      if (text != "0" && text != "1") bad("0 or 1");
      cell.value = text == "1" ? 1.0 : 0.0;
      break;
    case ColumnKind::modes:
      if (!valid_modes(text)) bad("modes such as '12 23'");
      break;
  }
  return cell;
}

// The header line: the writer's scheme for some number of fingers ≥ 1.
int parse_header(std::string_view line, const std::string& source) {
  const std::vector<std::string_view> names = split(line, ',');
  const std::size_t fixed = trajectory_columns(0).size();  // t … theta, fc … holding_force
  if (names.size() < fixed + 6 || (names.size() - fixed) % 6 != 0)
    refuse(source, 1,
           "not a trajectory.csv header: expected t,phase,kind,x,y,theta,q1_1,... with 12 + 6n "
           "columns for n fingers, got " +
               std::to_string(names.size()) + " columns");
  const int fingers = static_cast<int>((names.size() - fixed) / 6);
  const std::vector<std::string> expected = trajectory_columns(fingers);
  for (std::size_t j = 0; j < names.size(); ++j)
    if (names[j] != expected[j])
      refuse(source, 1,
             "not a trajectory.csv header: column " + std::to_string(j + 1) + " should be '" +
                 expected[j] + "' (" + std::to_string(fingers) + " fingers), got " +
                 quote(names[j]));
  return fingers;
}

std::string format_short(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

}  // namespace

std::vector<std::string> trajectory_columns(int fingers) {
  std::vector<std::string> c = {"t", "phase", "kind", "x", "y", "theta"};
  for (int i = 1; i <= fingers; ++i)
    for (int j = 1; j <= 3; ++j) c.push_back(numbered("q", i, j));
  for (int i = 1; i <= fingers; ++i) c.push_back(numbered("contact", i));
  for (int i = 1; i <= fingers; ++i) c.push_back(numbered("u", i));
  for (int i = 1; i <= fingers; ++i) c.push_back(numbered("vt", i));
  for (const char* name : {"fc", "modes", "epsilon", "clearance", "residual", "holding_force"})
    c.push_back(name);
  return c;
}

std::vector<ColumnKind> trajectory_column_kinds(int fingers) {
  using K = ColumnKind;
  std::vector<K> k = {K::time, K::phase, K::kind, K::pose, K::pose, K::pose};
  k.insert(k.end(), static_cast<std::size_t>(3 * fingers), K::joint);
  k.insert(k.end(), static_cast<std::size_t>(fingers), K::contact);
  k.insert(k.end(), static_cast<std::size_t>(fingers), K::parameter);
  k.insert(k.end(), static_cast<std::size_t>(fingers), K::slip);
  k.insert(k.end(), {K::fc, K::modes, K::epsilon, K::clearance, K::residual, K::holding_force});
  return k;
}

std::size_t TrajectoryTable::column(std::string_view name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? npos : static_cast<std::size_t>(it - columns.begin());
}

TrajectoryTable parse_trajectory_csv(std::string_view text, const std::string& source) {
  TrajectoryTable table;
  table.source = source;
  if (text.empty()) refuse(source, 1, "empty file, expected the trajectory.csv header");

  // Lines end with '\n', the last one included: a file cut short is refused.
  std::vector<std::string_view> lines = split(text, '\n');
  if (!lines.back().empty())
    refuse(source, lines.size(), "the last line has no newline (the file is cut short?)");
  lines.pop_back();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find('\r') != std::string_view::npos)
      refuse(source, i + 1, "carriage return: lines must end with '\\n' alone");
    if (lines[i].empty()) refuse(source, i + 1, "empty line");
  }

  // The header fixes the number of fingers and so every column.
  table.fingers = parse_header(lines[0], source);
  table.columns = trajectory_columns(table.fingers);
  table.kinds = trajectory_column_kinds(table.fingers);
  const std::size_t n = static_cast<std::size_t>(table.fingers);
  const std::size_t first_contact = 6 + 3 * n, first_u = 6 + 4 * n, first_vt = 6 + 5 * n;
  const std::size_t holding = table.columns.size() - 1;

  // Data lines: one cell per column, u and vt written exactly when the finger is in contact,
  // holding_force exactly in a slide row.
  table.rows.reserve(lines.size() - 1);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::size_t line = i + 1;
    const std::vector<std::string_view> fields = split(lines[i], ',');
    if (fields.size() != table.columns.size())
      refuse(source, line,
             "expected " + std::to_string(table.columns.size()) + " cells, got " +
                 std::to_string(fields.size()));
    std::vector<Cell> row;
    row.reserve(fields.size());
    for (std::size_t j = 0; j < fields.size(); ++j)
      row.push_back(parse_cell(fields[j], table.kinds[j], table.columns[j], source, line));
    for (std::size_t f = 0; f < n; ++f) {
      const bool touching = row[first_contact + f].text == "1";
      for (const std::size_t j : {first_u + f, first_vt + f})
        if (touching == row[j].text.empty())
          refuse(
              source, line,
              "column " + table.columns[j] +
                  (touching ? ": empty although " + table.columns[first_contact + f] + " is 1"
                            : ": written although " + table.columns[first_contact + f] + " is 0"));
    }
    const bool slide = row[2].text == "slide";
    if (slide == row[holding].text.empty())
      refuse(source, line,
             slide ? "column holding_force: empty in a slide row"
                   : "column holding_force: written in a " + row[2].text + " row");
    table.rows.push_back(std::move(row));
  }
  return table;
}

TrajectoryTable read_trajectory_csv(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_directory(path, ec) &&
      !std::filesystem::is_regular_file(path, ec))
    throw InputError(name + ": not a regular file, not a trajectory.csv");
  std::string text;
  switch (read_bounded(path, kMaxTrajectoryBytes, text)) {
    case ReadStatus::ok:
      break;
    case ReadStatus::is_directory:
      throw InputError(name + ": is a directory, not a trajectory.csv");
    case ReadStatus::cannot_open:
      throw InputError(name + ": cannot open the trajectory file");
    case ReadStatus::read_error:
      throw InputError(name + ": cannot read the trajectory file");
  }
  if (text.size() > kMaxTrajectoryBytes)
    throw InputError(name + ": larger than " + std::to_string(kMaxTrajectoryBytes >> 30) +
                     " GiB; not a trajectory file");
  return parse_trajectory_csv(text, name);
}

const Tolerance* CompareTolerances::of(ColumnKind k) const {
  switch (k) {
    case ColumnKind::time:
      return &time;
    case ColumnKind::pose:
      return &pose;
    case ColumnKind::joint:
      return &joint;
    case ColumnKind::parameter:
      return &parameter;
    case ColumnKind::epsilon:
      return &epsilon;
    case ColumnKind::clearance:
      return &clearance;
    case ColumnKind::residual:
      return &residual;
    case ColumnKind::slip:
      return &slip;
    case ColumnKind::holding_force:
      return &holding_force;
    case ColumnKind::phase:
    case ColumnKind::kind:
    case ColumnKind::contact:
    case ColumnKind::fc:
    case ColumnKind::modes:
      return nullptr;
  }
  return nullptr;
}

CompareTolerances CompareTolerances::scaled(double s) const {
  if (!(s >= 0.0) || !std::isfinite(s))
    throw InputError("tolerance scale: expected a finite number >= 0, got " + format_short(s));
  CompareTolerances c = *this;
  for (Tolerance* t : {&c.time, &c.pose, &c.joint, &c.parameter, &c.slip, &c.epsilon, &c.clearance,
                       &c.residual, &c.holding_force}) {
    t->abs *= s;
    t->rel *= s;
    t->floor *= s;
  }
  return c;
}

namespace {

// A run of rows with the same discrete state (phase, kind, contacts, fc, modes): between two
// events. Rows [first, last].
struct Segment {
  std::size_t first = 0, last = 0;
};

bool discrete(ColumnKind k) {
  return k == ColumnKind::phase || k == ColumnKind::kind || k == ColumnKind::contact ||
         k == ColumnKind::fc || k == ColumnKind::modes;
}

// The first discrete column (in column order) where row ra of a and row rb of b differ, or npos.
std::size_t state_difference(const TrajectoryTable& a, std::size_t ra, const TrajectoryTable& b,
                             std::size_t rb) {
  for (std::size_t j = 0; j < a.columns.size(); ++j)
    if (discrete(a.kinds[j]) && a.rows[ra][j].text != b.rows[rb][j].text) return j;
  return TrajectoryTable::npos;
}

// The phase around a segment: the rows of the same phase number.
Segment phase_of(const TrajectoryTable& t, const Segment& s) {
  Segment p = s;
  const std::string& phase = t.rows[s.first][1].text;
  while (p.first > 0 && t.rows[p.first - 1][1].text == phase) --p.first;
  while (p.last + 1 < t.rows.size() && t.rows[p.last + 1][1].text == phase) ++p.last;
  return p;
}

std::vector<Segment> segments_of(const TrajectoryTable& t) {
  std::vector<Segment> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (r == 0 || state_difference(t, r - 1, t, r) != TrajectoryTable::npos)
      out.push_back({r, r});
    else
      out.back().last = r;
  }
  return out;
}

double time_of(const TrajectoryTable& t, std::size_t r) { return t.rows[r][0].value; }

// The value of column j of segment s at time `at` (within the segment's span): the
// interpolant of compare.h, through the rows of distinct times nearest `at`. A parameter u is
// unwrapped across 2π on the way.
double interpolate(const TrajectoryTable& t, const Segment& s, std::size_t j, double at,
                   bool smooth) {
  // The rows of distinct times, in order: of rows closer than kSameTime (a root located
  // and the step just after it), the last.
  std::vector<std::size_t> nodes;
  for (std::size_t r = s.first; r <= s.last; ++r) {
    if (!nodes.empty() && time_of(t, r) - time_of(t, nodes.back()) <=
                              kSameTime * std::max(1.0, std::abs(time_of(t, r))))
      nodes.back() = r;
    else
      nodes.push_back(r);
  }
  const auto after = std::upper_bound(nodes.begin(), nodes.end(), at,
                                      [&](double x, std::size_t r) { return x < time_of(t, r); });
  const std::size_t i =
      after == nodes.begin() ? 0 : static_cast<std::size_t>(after - nodes.begin()) - 1;
  if (time_of(t, nodes[i]) == at || nodes.size() == 1) return t.rows[nodes[i]][j].value;
  // The stencil: kStencil nodes about [i, i + 1] (2 for a linear one), inside the segment.
  const std::size_t want = smooth ? std::min<std::size_t>(6, nodes.size()) : 2;
  std::size_t lo = i + 1 >= want / 2 ? i + 1 - want / 2 : 0;
  if (lo + want > nodes.size()) lo = nodes.size() - want;
  const bool wrap = t.kinds[j] == ColumnKind::parameter;
  const double ref = t.rows[nodes[lo]][j].value;
  double value = 0.0;
  for (std::size_t k = lo; k < lo + want; ++k) {
    double w = 1.0;
    const double tk = time_of(t, nodes[k]);
    for (std::size_t m = lo; m < lo + want; ++m)
      if (m != k) w *= (at - time_of(t, nodes[m])) / (tk - time_of(t, nodes[m]));
    double y = t.rows[nodes[k]][j].value;
    if (wrap) y = ref + std::remainder(y - ref, kTwoPi);
    value += w * y;
  }
  return value;
}

// The value of column j of segment s at time `at` within its span, by the rule of
// compare.h: a roll's state (pose, joints, u) is smooth across its events (a contact mode
// that changes changes no rate), so it is interpolated over the whole roll; the kinked
// minima and everything in a gait linearly within the segment.
double value_in(const TrajectoryTable& t, const Segment& s, std::size_t j, double at) {
  const ColumnKind k = t.kinds[j];
  const bool state = k == ColumnKind::pose || k == ColumnKind::joint ||
                     k == ColumnKind::parameter || k == ColumnKind::slip;
  const bool smooth = state && t.rows[s.first][2].text != "gait";
  return smooth ? interpolate(t, phase_of(t, s), j, at, true) : interpolate(t, s, j, at, false);
}

// The group of a continuous column kind, for the report.
const char* group_of(ColumnKind k) {
  switch (k) {
    case ColumnKind::pose:
      return "pose";
    case ColumnKind::joint:
      return "joints";
    case ColumnKind::parameter:
      return "u";
    case ColumnKind::epsilon:
      return "epsilon";
    case ColumnKind::clearance:
      return "clearance";
    case ColumnKind::residual:
      return "residual";
    case ColumnKind::slip:
      return "slip";
    case ColumnKind::holding_force:
      return "holding_force";
    default:
      return "events";
  }
}

}  // namespace

double interpolate_at(const TrajectoryTable& table, std::size_t column, double t) {
  if (column >= table.columns.size() || table.rows.empty())
    throw std::invalid_argument("interpolate_at: no such column or no rows");
  const auto outside = [&] {
    return std::invalid_argument("interpolate_at: t = " + format_double(t) +
                                 " is outside the trajectory's segments");
  };
  // The first row at or after t; before it, when t falls between two rows of one segment.
  const auto at_or_after =
      std::lower_bound(table.rows.begin(), table.rows.end(), t,
                       [](const std::vector<Cell>& row, double x) { return row[0].value < x; });
  if (at_or_after == table.rows.end()) throw outside();
  std::size_t r = static_cast<std::size_t>(at_or_after - table.rows.begin());
  if (time_of(table, r) > t) {
    if (r == 0 || state_difference(table, r - 1, table, r) != TrajectoryTable::npos)
      throw outside();
    --r;
  }
  // Its segment.
  Segment s{r, r};
  while (s.first > 0 && state_difference(table, s.first - 1, table, r) == TrajectoryTable::npos)
    --s.first;
  while (s.last + 1 < table.rows.size() &&
         state_difference(table, s.last + 1, table, r) == TrajectoryTable::npos)
    ++s.last;
  return value_in(table, s, column, t);
}

Comparison compare_trajectories(const TrajectoryTable& a, const TrajectoryTable& b,
                                const CompareTolerances& tolerances) {
  if (a.fingers != b.fingers || a.columns != b.columns)
    throw InputError(a.source + " has " + std::to_string(a.fingers) + " fingers and " + b.source +
                     " has " + std::to_string(b.fingers) +
                     ": their trajectories cannot be compared");
  Comparison c;
  c.rows_a = a.rows.size();
  c.rows_b = b.rows.size();
  c.identical = c.rows_a == c.rows_b;
  for (std::size_t r = 0; c.identical && r < c.rows_a; ++r)
    for (std::size_t j = 0; c.identical && j < a.columns.size(); ++j)
      c.identical = a.rows[r][j].text == b.rows[r][j].text;
  if (c.identical) return c;

  const std::vector<Segment> sa = segments_of(a), sb = segments_of(b);
  c.events = std::max(sa.size(), sb.size());
  const double t_tol = tolerances.time.abs;
  std::vector<GroupDeviation> groups;
  // A deviation within tolerance, kept when it is its group's largest (the first of equals).
  const auto note = [&](const char* group, double deviation, double tolerance, double t,
                        std::size_t row, const std::string& column) {
    const double ratio = tolerance > 0.0 ? deviation / tolerance : 0.0;
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const GroupDeviation& g) { return g.group == group; });
    if (it == groups.end())
      groups.push_back(GroupDeviation{group, deviation, ratio, t, row, column, tolerance});
    else if (deviation > it->largest)
      *it = GroupDeviation{group, deviation, ratio, t, row, column, tolerance};
  };
  // The earliest difference wins; at equal times, the earlier column.
  std::optional<CellDeviation> first;
  const auto part = [&](CellDeviation d) {
    if (!first || d.t < first->t || (d.t == first->t && d.column < first->column))
      first = std::move(d);
  };

  // Events: the segments must follow each other in the same order and states, each
  // starting at the same time within the time tolerance.
  const std::size_t common = std::min(sa.size(), sb.size());
  std::size_t matched = common;
  for (std::size_t k = 0; k < common; ++k) {
    const std::size_t ra = sa[k].first, rb = sb[k].first;
    const double ta = time_of(a, ra), tb = time_of(b, rb);
    const std::size_t j = state_difference(a, ra, b, rb);
    if (j == TrajectoryTable::npos && std::abs(ta - tb) > t_tol) {
      // The same event at two times.
      CellDeviation d;
      d.event = true;
      d.t = std::min(ta, tb);
      d.row = ta <= tb ? ra : rb;
      d.column = 0;
      d.column_name = a.columns[0];
      d.a = a.rows[ra][0].text;
      d.b = b.rows[rb][0].text;
      d.deviation = std::abs(ta - tb);
      d.tolerance = t_tol;
      part(d);
      matched = k;
      break;
    }
    if (j != TrajectoryTable::npos) {
      // Another event, or one the other has not: they part where the earlier of the two
      // segments starts, the other trajectory being in its own state at that time.
      const bool a_first = ta <= tb;
      const double t = a_first ? ta : tb;
      const TrajectoryTable& other = a_first ? b : a;
      const std::size_t r = a_first ? ra : rb;
      std::size_t ro = 0;  // the other's row at time t: the last at or before it
      for (std::size_t q = 0; q < other.rows.size() && time_of(other, q) <= t; ++q) ro = q;
      const std::size_t col = state_difference(a_first ? a : b, r, other, ro);
      CellDeviation d;
      d.exact = true;
      d.event = true;
      d.t = t;
      d.row = r;
      d.column = col == TrajectoryTable::npos ? j : col;
      d.column_name = a.columns[d.column];
      d.a = a.rows[a_first ? r : ro][d.column].text;
      d.b = b.rows[a_first ? ro : r][d.column].text;
      part(d);
      matched = k;
      break;
    }
    if (k > 0) note("events", std::abs(ta - tb), t_tol, std::min(ta, tb), ra, a.columns[0]);
  }
  // One ends first: the first row of the longer beyond the shorter's end (and its tolerance).
  if (matched == common) {
    const double end_a = time_of(a, c.rows_a - 1), end_b = time_of(b, c.rows_b - 1);
    if (sa.size() != sb.size() || std::abs(end_a - end_b) > t_tol) {
      const bool a_longer = sa.size() != sb.size() ? sa.size() > sb.size() : end_a > end_b;
      const TrajectoryTable& longer = a_longer ? a : b;
      const double end = a_longer ? end_b : end_a;
      std::size_t r = 0;
      while (r < longer.rows.size() && time_of(longer, r) <= end + t_tol &&
             !(sa.size() != sb.size() && r >= (a_longer ? sa : sb)[common].first))
        ++r;
      CellDeviation d;
      d.missing_row = true;
      d.event = true;
      d.row = r;
      d.column = a.columns.size();
      d.t = time_of(longer, r);
      (a_longer ? d.a : d.b) = longer.rows[r][0].text;
      part(d);
    } else {
      note("events", std::abs(end_a - end_b), t_tol, std::min(end_a, end_b), c.rows_a - 1,
           a.columns[0]);
    }
  }

  // Continuous columns at every row time of either file, the other interpolated in the
  // same segment; only the segments both have in the same order are compared.
  const auto compare_rows = [&](const TrajectoryTable& x, const std::vector<Segment>& sx,
                                const TrajectoryTable& y, const std::vector<Segment>& sy,
                                bool x_is_a) {
    for (std::size_t k = 0; k < matched; ++k) {
      const double y0 = time_of(y, sy[k].first), y1 = time_of(y, sy[k].last);
      for (std::size_t r = sx[k].first; r <= sx[k].last; ++r) {
        const double t = time_of(x, r);
        if (t < y0 || t > y1) continue;  // within the time tolerance of an event
        for (std::size_t j = 0; j < x.columns.size(); ++j) {
          const Tolerance* tol = tolerances.of(x.kinds[j]);
          if (tol == nullptr || x.kinds[j] == ColumnKind::time) continue;
          const Cell& cx = x.rows[r][j];
          if (cx.text.empty()) continue;  // a u out of contact (the same in the other)
          const bool infinite = !std::isfinite(cx.value) ||
                                !std::isfinite(y.rows[sy[k].first][j].value) ||
                                !std::isfinite(y.rows[sy[k].last][j].value);
          double vy = 0.0;
          std::string ty;
          if (infinite) {
            // inf (no pair of bodies): the cell at the same time, which must be equal.
            std::size_t ry = sy[k].first;
            for (std::size_t q = sy[k].first; q <= sy[k].last && time_of(y, q) <= t; ++q) ry = q;
            vy = y.rows[ry][j].value;
            ty = y.rows[ry][j].text;
          } else {
            vy = value_in(y, sy[k], j, t);
            ty = format_double(vy);
          }
          double deviation = cx.value == vy ? 0.0 : std::abs(cx.value - vy);
          if (x.kinds[j] == ColumnKind::parameter)
            deviation = std::abs(std::remainder(cx.value - vy, kTwoPi));
          const bool both_tiny =
              tol->floor > 0.0 && std::abs(cx.value) < tol->floor && std::abs(vy) < tol->floor;
          const bool finite = std::isfinite(cx.value) && std::isfinite(vy);
          const double allowed =
              finite ? tol->abs + tol->rel * std::max(std::abs(cx.value), std::abs(vy)) : tol->abs;
          const bool agree = cx.value == vy || both_tiny || (finite && deviation <= allowed);
          if (agree) {
            if (!both_tiny) note(group_of(x.kinds[j]), deviation, allowed, t, r, x.columns[j]);
            continue;
          }
          CellDeviation d;
          d.row = r;
          d.column = j;
          d.column_name = x.columns[j];
          d.t = t;
          d.a = x_is_a ? cx.text : ty;
          d.b = x_is_a ? ty : cx.text;
          d.interpolated = x_is_a ? 'b' : 'a';
          d.deviation = finite ? deviation : kInfinity;
          d.tolerance = allowed;
          d.floor = tol->floor;
          part(d);
          break;  // the earliest column of this row; later rows cannot part earlier
        }
        if (first && first->t <= t) break;
      }
    }
  };
  compare_rows(a, sa, b, sb, true);
  compare_rows(b, sb, a, sa, false);

  c.groups = std::move(groups);
  std::sort(c.groups.begin(), c.groups.end(), [](const GroupDeviation& x, const GroupDeviation& y) {
    static constexpr std::string_view order[] = {"events",    "pose",     "joints",
                                                 "u",         "slip",     "epsilon",
                                                 "clearance", "residual", "holding_force"};
    const auto rank = [](std::string_view g) {
      return std::find(std::begin(order), std::end(order), g) - std::begin(order);
    };
    return rank(x.group) < rank(y.group);
  });
  c.first_difference = first;
  // When they agree: the group deviation closest to its tolerance.
  if (!first) {
    for (const GroupDeviation& g : c.groups)
      if (g.ratio > c.largest_ratio) {
        c.largest_ratio = g.ratio;
        CellDeviation d;
        d.row = g.row;
        d.column_name = g.column;
        d.column = a.column(g.column);
        d.t = g.t;
        d.deviation = g.largest;
        d.tolerance = g.tolerance;
        c.largest = d;
      }
  }
  return c;
}

}  // namespace fingergait::sim
