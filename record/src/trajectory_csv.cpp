#include "fingergait/record/trajectory_csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <variant>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/core/types.h"

namespace fingergait::record {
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

// The kinds of phase a row may have, by name (sim/scenario.h: PhaseKind, one per alternative of
// Phase), and their names for a message: "roll, gait or slide".
std::optional<sim::PhaseKind> phase_kind_named(std::string_view name) {
  for (std::size_t k = 0; k < std::variant_size_v<sim::Phase>; ++k)
    if (sim::to_string(static_cast<sim::PhaseKind>(k)) == name)
      return static_cast<sim::PhaseKind>(k);
  return std::nullopt;
}
std::string phase_kind_names() {
  constexpr std::size_t n = std::variant_size_v<sim::Phase>;
  std::string names;
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) names += k + 1 == n ? " or " : ", ";
    names += sim::to_string(static_cast<sim::PhaseKind>(k));
  }
  return names;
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
    case ColumnKind::mu_critical:
      if (!parse_number(text, cell.value) || cell.value < 0.0) bad("a number ≥ 0 or inf");
      break;
    case ColumnKind::grip_force:
    case ColumnKind::torque:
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
    case ColumnKind::kind: {
      const std::optional<sim::PhaseKind> k = phase_kind_named(text);
      if (!k) bad(phase_kind_names());
      cell.value = static_cast<double>(*k);  // roll 0, gait 1, slide 2
      break;
    }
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

// Every layout, newest first: the order in which a header is matched against them.
constexpr TrajectoryLayout kLayoutsNewestFirst[] = {
    TrajectoryLayout::loads, TrajectoryLayout::mu_critical, TrajectoryLayout::slip,
    TrajectoryLayout::rolls};

struct Header {
  int fingers = 0;
  TrajectoryLayout layout = kCurrentLayout;
};

// The header line: a layout's scheme for some number of fingers ≥ 1. Refused as for the
// current layout when no layout has its column count, else at the first wrong column of the
// layout (of those with its count, newest first) whose names it follows longest.
Header parse_header(std::string_view line, const std::string& source) {
  const std::vector<std::string_view> names = split(line, ',');
  struct Mismatch {
    std::size_t column = 0;
    Header header;
  };
  std::optional<Mismatch> nearest;
  for (const TrajectoryLayout layout : kLayoutsNewestFirst) {
    const std::size_t fixed = trajectory_columns(0, layout).size();
    const std::size_t per_finger = trajectory_columns(1, layout).size() - fixed;
    if (names.size() < fixed + per_finger || (names.size() - fixed) % per_finger != 0) continue;
    const int fingers = static_cast<int>((names.size() - fixed) / per_finger);
    const std::vector<std::string> expected = trajectory_columns(fingers, layout);
    std::size_t j = 0;
    while (j < names.size() && names[j] == expected[j]) ++j;
    if (j == names.size()) return {fingers, layout};
    if (!nearest || j > nearest->column) nearest = Mismatch{j, {fingers, layout}};
  }
  if (!nearest) {
    const std::size_t fixed = trajectory_columns(0).size();  // t … theta, fc … grip_force
    refuse(source, 1,
           "not a trajectory.csv header: expected t,phase,kind,x,y,theta,q1_1,... with " +
               std::to_string(fixed) + " + 7n columns for n fingers, got " +
               std::to_string(names.size()) + " columns");
  }
  const std::size_t j = nearest->column;
  const int fingers = nearest->header.fingers;
  refuse(source, 1,
         "not a trajectory.csv header: column " + std::to_string(j + 1) + " should be '" +
             trajectory_columns(fingers, nearest->header.layout)[j] + "' (" +
             std::to_string(fingers) + " fingers), got " + quote(names[j]));
}

// A cell a file of an older layout does not hold (trajectory_csv.h): the value NaN.
Cell not_recorded() { return Cell{"", std::numeric_limits<double>::quiet_NaN()}; }

// The cell of a column of kind `kind` that a file of an older layout lacks, in a row that is a
// slide row or not, of a finger that touches or not (for vt), by trajectory_csv.h's rules.
Cell missing_cell(ColumnKind kind, bool slide, bool touching) {
  switch (kind) {
    case ColumnKind::slip:
      if (!touching) return Cell{};
      return slide ? not_recorded() : Cell{"0", 0.0};
    case ColumnKind::holding_force:
      return slide ? not_recorded() : Cell{};
    case ColumnKind::mu_critical:
      return not_recorded();
    case ColumnKind::grip_force:
    case ColumnKind::torque:
      return Cell{};
    default:
      FINGERGAIT_DEMAND(false);  // every other column is in every layout
  }
  return Cell{};
}

// One column of a layout: its name and kind.
struct Column {
  std::string name;
  ColumnKind kind;
};

// The columns of `layout` for `fingers` fingers (trajectory_csv.h), the one list from which
// names and kinds are both taken.
std::vector<Column> columns_of(int fingers, TrajectoryLayout layout) {
  using K = ColumnKind;
  std::vector<Column> c = {{"t", K::time}, {"phase", K::phase}, {"kind", K::kind},
                           {"x", K::pose}, {"y", K::pose},      {"theta", K::pose}};
  const auto per_finger = [&](const char* prefix, K kind) {
    for (int i = 1; i <= fingers; ++i) c.push_back({numbered(prefix, i), kind});
  };
  for (int i = 1; i <= fingers; ++i)
    for (int j = 1; j <= 3; ++j) c.push_back({numbered("q", i, j), K::joint});
  per_finger("contact", K::contact);
  per_finger("u", K::parameter);
  if (layout >= TrajectoryLayout::slip) per_finger("vt", K::slip);
  c.insert(c.end(), {{"fc", K::fc},
                     {"modes", K::modes},
                     {"epsilon", K::epsilon},
                     {"clearance", K::clearance},
                     {"residual", K::residual}});
  if (layout >= TrajectoryLayout::slip) c.push_back({"holding_force", K::holding_force});
  if (layout >= TrajectoryLayout::mu_critical) c.push_back({"mu_critical", K::mu_critical});
  if (layout >= TrajectoryLayout::loads) {
    c.push_back({"grip_force", K::grip_force});
    per_finger("torque", K::torque);
  }
  return c;
}

}  // namespace

std::vector<std::string> trajectory_columns(int fingers, TrajectoryLayout layout) {
  std::vector<std::string> names;
  for (Column& c : columns_of(fingers, layout)) names.push_back(std::move(c.name));
  return names;
}

std::vector<ColumnKind> trajectory_column_kinds(int fingers, TrajectoryLayout layout) {
  std::vector<ColumnKind> kinds;
  for (const Column& c : columns_of(fingers, layout)) kinds.push_back(c.kind);
  return kinds;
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

  // The header fixes the layout and the number of fingers, and so every column; where each
  // column of the current scheme is in the file (npos: one its layout lacks).
  const Header header = parse_header(lines[0], source);
  table.fingers = header.fingers;
  table.layout = header.layout;
  table.columns = trajectory_columns(table.fingers);
  table.kinds = trajectory_column_kinds(table.fingers);
  const std::vector<std::string> file_columns = trajectory_columns(table.fingers, table.layout);
  std::vector<std::size_t> in_file(table.columns.size(), TrajectoryTable::npos);
  for (std::size_t j = 0; j < table.columns.size(); ++j) {
    const auto it = std::find(file_columns.begin(), file_columns.end(), table.columns[j]);
    if (it != file_columns.end()) in_file[j] = static_cast<std::size_t>(it - file_columns.begin());
  }
  const std::size_t n = static_cast<std::size_t>(table.fingers);
  const std::size_t first_contact = 6 + 3 * n, first_u = 6 + 4 * n, first_vt = 6 + 5 * n;
  const std::size_t holding = table.column("holding_force");
  // The current scheme's fixed positions, which the checks of each row below index by.
  FINGERGAIT_DEMAND(table.kinds.size() == table.columns.size() && table.columns[2] == "kind");
  FINGERGAIT_DEMAND(table.columns[first_contact] == "contact1" && table.columns[first_u] == "u1" &&
                    table.columns[first_vt] == "vt1" && holding != TrajectoryTable::npos);

  // Data lines: one cell per column of the file's layout, in file order (which the current
  // scheme keeps), then the columns it lacks filled in; u and vt written exactly when the
  // finger is in contact, holding_force exactly in a slide row, where recorded.
  table.rows.reserve(lines.size() - 1);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::size_t line = i + 1;
    const std::vector<std::string_view> fields = split(lines[i], ',');
    if (fields.size() != file_columns.size())
      refuse(source, line,
             "expected " + std::to_string(file_columns.size()) + " cells, got " +
                 std::to_string(fields.size()));
    std::vector<Cell> row(table.columns.size());
    for (std::size_t j = 0; j < row.size(); ++j)
      if (in_file[j] != TrajectoryTable::npos)
        row[j] = parse_cell(fields[in_file[j]], table.kinds[j], table.columns[j], source, line);
    const bool slide = row[2].text == "slide";
    for (std::size_t j = 0; j < row.size(); ++j)
      if (in_file[j] == TrajectoryTable::npos) {
        const bool slip = table.kinds[j] == ColumnKind::slip;
        row[j] = missing_cell(table.kinds[j], slide,
                              slip && row[first_contact + (j - first_vt)].text == "1");
      }
    for (std::size_t f = 0; f < n; ++f) {
      const bool touching = row[first_contact + f].text == "1";
      for (const std::size_t j : {first_u + f, first_vt + f})
        if (row[j].recorded() && touching == row[j].text.empty())
          refuse(
              source, line,
              "column " + table.columns[j] +
                  (touching ? ": empty although " + table.columns[first_contact + f] + " is 1"
                            : ": written although " + table.columns[first_contact + f] + " is 0"));
    }
    if (row[holding].recorded() && slide == row[holding].text.empty())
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

std::string trajectory_csv(const sim::Trajectory& trajectory, int fingers) {
  std::string out;
  for (const std::string& name : trajectory_columns(fingers)) {
    if (!out.empty()) out += ',';
    out += name;
  }
  out += '\n';
  const auto n = static_cast<std::size_t>(fingers);
  for (const sim::TrajectoryRow& r : trajectory.rows) {
    // Every row has the scenario's fingers, or its cells would shift under the header.
    FINGERGAIT_DEMAND(r.q.size() == n && r.contacts.size() == n && r.slip.size() <= n &&
                      r.torque.size() <= n);
    out += format_double(r.t) + ',' + std::to_string(r.phase) + ',' +
           std::string(sim::to_string(r.kind));
    out += ',' + format_double(r.X_WO.p.x()) + ',' + format_double(r.X_WO.p.y()) + ',' +
           format_double(r.X_WO.theta);
    for (const auto& q : r.q)
      for (const double v : q) out += ',' + format_double(v);
    for (const sim::Contact& c : r.contacts) out += c.touching ? ",1" : ",0";
    for (const sim::Contact& c : r.contacts) out += ',' + (c.touching ? format_double(c.u) : "");
    for (std::size_t i = 0; i < r.contacts.size(); ++i)
      out +=
          ',' + (r.contacts[i].touching ? format_double(i < r.slip.size() ? r.slip[i] : 0.0) : "");
    out += r.fc ? ",1," : ",0,";
    out += sim::modes_string(r.modes);
    out += ',' + format_double(r.epsilon) + ',' + format_double(r.clearance) + ',' +
           format_double(r.residual) + ',' +
           (r.holding_force ? format_double(*r.holding_force) : std::string()) + ',' +
           format_double(r.mu_critical) + ',' +
           (r.grip_force ? format_double(*r.grip_force) : std::string());
    for (int i = 0; i < fingers; ++i)
      out += ',' + (static_cast<std::size_t>(i) < r.torque.size()
                        ? format_double(r.torque[static_cast<std::size_t>(i)])
                        : std::string());
    out += '\n';
  }
  return out;
}

std::vector<sim::TrajectoryRow> trajectory_rows(const TrajectoryTable& table) {
  const int n = table.fingers;
  const auto col = [&](const std::string& name) {
    const std::size_t c = table.column(name);
    if (c == TrajectoryTable::npos) throw InputError(table.source + ": no column " + name);
    return c;
  };
  const std::size_t c_t = col("t"), c_phase = col("phase"), c_kind = col("kind"), c_x = col("x"),
                    c_y = col("y"), c_theta = col("theta"), c_q = col("q1_1"),
                    c_contact = col("contact1"), c_u = col("u1"), c_vt = col("vt1"),
                    c_fc = col("fc"), c_modes = col("modes"), c_eps = col("epsilon"),
                    c_clear = col("clearance"), c_res = col("residual"),
                    c_hold = col("holding_force"), c_mu = col("mu_critical"),
                    c_grip = col("grip_force"), c_torque = col("torque1");
  std::vector<sim::TrajectoryRow> rows;
  rows.reserve(table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const std::vector<Cell>& cells = table.rows[r];
    FINGERGAIT_DEMAND(cells.size() == table.columns.size());
    sim::TrajectoryRow row;
    row.t = cells[c_t].value;
    row.phase = static_cast<int>(cells[c_phase].value);
    row.kind = static_cast<sim::PhaseKind>(static_cast<int>(cells[c_kind].value));
    row.X_WO.p = Vec2(cells[c_x].value, cells[c_y].value);
    row.X_WO.theta = cells[c_theta].value;
    row.q.resize(static_cast<std::size_t>(n));
    row.contacts.resize(static_cast<std::size_t>(n));
    row.slip.resize(static_cast<std::size_t>(n));
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
      for (std::size_t j = 0; j < 3; ++j) row.q[i][j] = cells[c_q + 3 * i + j].value;
      row.contacts[i].touching = cells[c_contact + i].text == "1";
      row.contacts[i].u = cells[c_u + i].value;
      row.slip[i] = cells[c_vt + i].value;
    }
    row.fc = cells[c_fc].text == "1";
    // "12 23": one mask per group of finger digits.
    ContactMask mask = 0;
    for (const char ch : cells[c_modes].text + " ") {
      if (ch == ' ') {
        if (mask != 0) row.modes.push_back(mask);
        mask = 0;
        continue;
      }
      const int finger = ch - '0';
      if (finger < 1 || finger > n)
        throw InputError(table.source + " line " + std::to_string(r + 2) + ": modes: '" +
                         cells[c_modes].text + "' names a finger the hand does not have");
      mask |= ContactMask{1} << (finger - 1);
    }
    row.epsilon = cells[c_eps].value;
    row.clearance = cells[c_clear].value;
    row.residual = cells[c_res].value;
    if (!cells[c_hold].text.empty()) row.holding_force = cells[c_hold].value;
    row.mu_critical = cells[c_mu].value;
    if (!cells[c_grip].text.empty()) {
      row.grip_force = cells[c_grip].value;
      for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
        row.torque.push_back(cells[c_torque + i].value);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace fingergait::record
