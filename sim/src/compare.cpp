#include "fingergait/sim/compare.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <system_error>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"

namespace fingergait::sim {
namespace {

// A trajectory.csv larger than this is refused (read_bounded: /dev/zero and the like end).
constexpr std::size_t kMaxTrajectoryBytes = std::size_t{1} << 30;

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
      if (!text.empty() && (!parse_number(text, cell.value) || !std::isfinite(cell.value)))
        bad("a finite number or nothing");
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
      if (text != "roll" && text != "gait") bad("roll or gait");
      cell.value = text == "gait" ? 1.0 : 0.0;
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
  const std::size_t fixed = trajectory_columns(0).size();  // t … theta, fc … residual
  if (names.size() < fixed + 5 || (names.size() - fixed) % 5 != 0)
    refuse(source, 1,
           "not a trajectory.csv header: expected t,phase,kind,x,y,theta,q1_1,... with 11 + 5n "
           "columns for n fingers, got " +
               std::to_string(names.size()) + " columns");
  const int fingers = static_cast<int>((names.size() - fixed) / 5);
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
  for (const char* name : {"fc", "modes", "epsilon", "clearance", "residual"}) c.push_back(name);
  return c;
}

std::vector<ColumnKind> trajectory_column_kinds(int fingers) {
  using K = ColumnKind;
  std::vector<K> k = {K::time, K::phase, K::kind, K::pose, K::pose, K::pose};
  k.insert(k.end(), static_cast<std::size_t>(3 * fingers), K::joint);
  k.insert(k.end(), static_cast<std::size_t>(fingers), K::contact);
  k.insert(k.end(), static_cast<std::size_t>(fingers), K::parameter);
  k.insert(k.end(), {K::fc, K::modes, K::epsilon, K::clearance, K::residual});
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
  const std::size_t first_contact = 6 + 3 * n, first_u = 6 + 4 * n;

  // Data lines: one cell per column, u written exactly when the finger is in contact.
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
      if (touching == row[first_u + f].text.empty())
        refuse(source, line,
               "column " + table.columns[first_u + f] +
                   (touching ? ": empty although " + table.columns[first_contact + f] + " is 1"
                             : ": written although " + table.columns[first_contact + f] + " is 0"));
    }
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
  for (Tolerance* t :
       {&c.time, &c.pose, &c.joint, &c.parameter, &c.epsilon, &c.clearance, &c.residual}) {
    t->abs *= s;
    t->rel *= s;
    t->floor *= s;
  }
  return c;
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
  const std::size_t common = std::min(c.rows_a, c.rows_b);
  const std::size_t t_col = 0;

  // Common rows, left to right: the first cell beyond tolerance ends the comparison.
  for (std::size_t r = 0; r < common; ++r) {
    for (std::size_t j = 0; j < a.columns.size(); ++j) {
      const Cell& x = a.rows[r][j];
      const Cell& y = b.rows[r][j];
      const Tolerance* tol = tolerances.of(a.kinds[j]);
      CellDeviation d;
      d.row = r;
      d.column = j;
      d.column_name = a.columns[j];
      d.a = x.text;
      d.b = y.text;
      d.t = a.rows[r][t_col].value;

      // Exact columns, and a u that is empty on either side: the text decides.
      if (tol == nullptr || x.text.empty() || y.text.empty()) {
        if (x.text == y.text) continue;
        c.identical = false;
        d.exact = true;
        c.first_difference = d;
        return c;
      }

      // Numbers: equal values (inf included), two magnitudes under a floor > 0, or within
      // abs + rel · max(|a|, |b|).
      if (x.value == y.value) continue;
      c.identical = false;
      if (tol->floor > 0.0 && std::abs(x.value) < tol->floor && std::abs(y.value) < tol->floor)
        continue;
      d.floor = tol->floor;
      d.deviation = std::abs(x.value - y.value);
      const bool finite = std::isfinite(x.value) && std::isfinite(y.value);
      d.tolerance =
          finite ? tol->abs + tol->rel * std::max(std::abs(x.value), std::abs(y.value)) : tol->abs;
      if (finite && d.deviation <= d.tolerance) {
        const double ratio = d.tolerance > 0.0 ? d.deviation / d.tolerance : 0.0;
        if (!c.largest || ratio > c.largest_ratio) {
          c.largest = d;
          c.largest_ratio = ratio;
        }
        continue;
      }
      c.first_difference = d;
      c.largest.reset();
      c.largest_ratio = 0.0;
      return c;
    }
  }

  // Every common row agrees: a different row count parts them at the first missing row.
  if (c.rows_a != c.rows_b) {
    c.identical = false;
    const bool a_longer = c.rows_a > c.rows_b;
    const Cell& t = (a_longer ? a : b).rows[common][t_col];
    CellDeviation d;
    d.row = common;
    d.column = a.columns.size();
    d.missing_row = true;
    d.t = t.value;
    (a_longer ? d.a : d.b) = t.text;
    c.first_difference = d;
    c.largest.reset();
    c.largest_ratio = 0.0;
  }
  return c;
}

}  // namespace fingergait::sim
