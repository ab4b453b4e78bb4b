// Tests the older trajectory.csv layouts the reader accepts (record/trajectory_csv.h:
// TrajectoryLayout): files earlier versions wrote (tests/record/layouts, from git history) read
// as the current file of the same run without its newer columns, files made by dropping
// columns from a current file read back, what is filled in where a layout lacks a column, the
// comparison leaving out what was not recorded, and headers of no layout still refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/record/compare.h"
#include "fingergait/record/trajectory_csv.h"
#include "record/sample_trajectory.h"
#include "support/test_paths.h"

namespace fingergait::record {
namespace {

namespace fs = std::filesystem;
using sample::bits;
using sim::PhaseKind;
using sim::TrajectoryRow;

const fs::path kSource = fs::path(FINGERGAIT_SOURCE_DIR);

std::string read_text(const fs::path& path) {
  std::string text;
  EXPECT_EQ(read_bounded(path, std::size_t{1} << 26, text), ReadStatus::ok) << path;
  return text;
}

// The text of `csv` without the columns named in `drop`: split by hand, independently of
// the reader.
std::string without_columns(const std::string& csv, const std::set<std::string>& drop) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    for (std::size_t end; (end = line.find(',', start)) != std::string::npos; start = end + 1)
      cells.push_back(line.substr(start, end - start));
    cells.push_back(line.substr(start));
    if (keep.empty())
      for (const std::string& name : cells) keep.push_back(drop.count(name) == 0);
    std::string kept;
    for (std::size_t j = 0; j < cells.size(); ++j)
      if (keep[j]) kept += (kept.empty() ? "" : ",") + cells[j];
    out += kept + '\n';
  }
  return out;
}

// The columns a layout lacks for n fingers, named as the git history's writers named them.
std::set<std::string> newer_columns(TrajectoryLayout layout, int n) {
  std::set<std::string> c;
  if (layout < TrajectoryLayout::loads) {
    c.insert("grip_force");
    for (int i = 1; i <= n; ++i) c.insert("torque" + std::to_string(i));
  }
  if (layout < TrajectoryLayout::mu_critical) c.insert("mu_critical");
  if (layout < TrajectoryLayout::slip) {
    c.insert("holding_force");
    for (int i = 1; i <= n; ++i) c.insert("vt" + std::to_string(i));
  }
  return c;
}

struct OldFile {
  const char* file;
  TrajectoryLayout layout;
  std::vector<std::string> not_recorded;
};

TEST(TrajectoryLayouts, FilesOfEarlierVersionsReadAsTheCurrentFileOfTheSameRun) {
  const TrajectoryTable current = read_trajectory_csv(kSource / "tests/golden/circle_roll.csv");
  ASSERT_EQ(current.layout, kCurrentLayout);
  const std::vector<TrajectoryRow> current_rows = trajectory_rows(current);
  const OldFile files[] = {
      {"circle_roll_rolls.csv", TrajectoryLayout::rolls, {"mu_critical"}},
      {"circle_roll_slip.csv", TrajectoryLayout::slip, {"mu_critical"}},
      {"circle_roll_mu_critical.csv", TrajectoryLayout::mu_critical, {}},
  };
  for (const OldFile& f : files) {
    SCOPED_TRACE(f.file);
    const TrajectoryTable old = read_trajectory_csv(kSource / "tests/record/layouts" / f.file);
    EXPECT_EQ(old.layout, f.layout);
    EXPECT_EQ(old.fingers, 2);
    EXPECT_EQ(old.columns, current.columns);
    EXPECT_EQ(old.kinds, current.kinds);
    ASSERT_EQ(old.rows.size(), current.rows.size());
    // Every cell is the current file's, bit for bit, but those not recorded (NaN, empty).
    const std::set<std::string> unrecorded(f.not_recorded.begin(), f.not_recorded.end());
    for (std::size_t r = 0; r < old.rows.size(); ++r)
      for (std::size_t j = 0; j < old.columns.size(); ++j) {
        const Cell& a = old.rows[r][j];
        const Cell& b = current.rows[r][j];
        if (unrecorded.count(old.columns[j])) {
          EXPECT_FALSE(a.recorded()) << "row " << r << " " << old.columns[j];
          EXPECT_EQ(a.text, "");
          continue;
        }
        ASSERT_TRUE(a.recorded()) << "row " << r << " " << old.columns[j];
        EXPECT_EQ(a.text, b.text) << "row " << r << " " << old.columns[j];
        EXPECT_EQ(bits(a.value), bits(b.value)) << "row " << r << " " << old.columns[j];
      }
    // compare agrees both ways, leaving out what the old file did not record.
    for (const bool old_first : {true, false}) {
      const Comparison c =
          old_first ? compare_trajectories(old, current) : compare_trajectories(current, old);
      EXPECT_FALSE(c.first_difference) << c.first_difference->column_name;
      EXPECT_EQ(c.not_recorded, f.not_recorded);
      EXPECT_EQ(c.identical, f.not_recorded.empty());
    }
    EXPECT_TRUE(compare_trajectories(old, old).identical);
    // Its rows: the current rows, mu_critical NaN where not recorded.
    const std::vector<TrajectoryRow> rows = trajectory_rows(old);
    ASSERT_EQ(rows.size(), current_rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
      EXPECT_EQ(rows[r].q, current_rows[r].q);
      EXPECT_EQ(rows[r].slip, current_rows[r].slip);
      EXPECT_FALSE(rows[r].holding_force);
      EXPECT_FALSE(rows[r].grip_force);
      EXPECT_TRUE(rows[r].torque.empty());
      if (unrecorded.count("mu_critical"))
        EXPECT_TRUE(std::isnan(rows[r].mu_critical));
      else
        EXPECT_EQ(bits(rows[r].mu_critical), bits(current_rows[r].mu_critical));
    }
  }
}

// The slide scenario's golden (roll, gait and slide rows, the slider's vt and the holders'
// holding force written) with the columns of each older layout dropped.
TEST(TrajectoryLayouts, ACurrentFileWithTheNewerColumnsDroppedReadsBack) {
  const std::string text = read_text(kSource / "tests/golden/ellipse_slide.csv");
  const TrajectoryTable current = parse_trajectory_csv(text, "current.csv");
  ASSERT_EQ(current.fingers, 3);
  const std::size_t kind = current.column("kind");
  std::size_t slide_rows = 0;
  for (const auto& row : current.rows) slide_rows += row[kind].text == "slide";
  ASSERT_GT(slide_rows, 10u);
  for (const TrajectoryLayout layout :
       {TrajectoryLayout::rolls, TrajectoryLayout::slip, TrajectoryLayout::mu_critical}) {
    SCOPED_TRACE(static_cast<int>(layout));
    const std::set<std::string> dropped = newer_columns(layout, 3);
    const TrajectoryTable old = parse_trajectory_csv(without_columns(text, dropped), "old.csv");
    EXPECT_EQ(old.layout, layout);
    ASSERT_EQ(old.rows.size(), current.rows.size());
    // A dropped column is filled in: vt as 0 where the finger touches in a roll or gait row,
    // and it and holding_force not recorded in a slide row; mu_critical not recorded; the
    // load columns empty (the slide has no load). Every other cell is the current one.
    for (std::size_t r = 0; r < old.rows.size(); ++r) {
      const bool slide = current.rows[r][kind].text == "slide";
      for (std::size_t j = 0; j < old.columns.size(); ++j) {
        const std::string& name = old.columns[j];
        const Cell& a = old.rows[r][j];
        const Cell& b = current.rows[r][j];
        SCOPED_TRACE("row " + std::to_string(r) + " " + name);
        const bool vt = name.rfind("vt", 0) == 0;
        if (dropped.count(name) &&
            (name == "mu_critical" ||
             (slide && (name == "holding_force" || (vt && !b.text.empty()))))) {
          EXPECT_FALSE(a.recorded());
          EXPECT_EQ(a.text, "");
        } else {
          EXPECT_TRUE(a.recorded());
          EXPECT_EQ(a.text, b.text);
        }
      }
    }
    const Comparison c = compare_trajectories(old, current);
    EXPECT_FALSE(c.first_difference) << c.first_difference->column_name;
    const std::vector<std::string> expected =
        layout == TrajectoryLayout::rolls
            ? std::vector<std::string>{"vt1", "vt2", "vt3", "holding_force", "mu_critical"}
        : layout == TrajectoryLayout::slip ? std::vector<std::string>{"mu_critical"}
                                           : std::vector<std::string>{};
    EXPECT_EQ(c.not_recorded, expected);
    // Rows: a slip not recorded is NaN, a holding force not recorded absent.
    const std::vector<TrajectoryRow> rows = trajectory_rows(old);
    const std::vector<TrajectoryRow> now = trajectory_rows(current);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const bool unknown_slide =
          layout == TrajectoryLayout::rolls && now[r].kind == PhaseKind::slide;
      EXPECT_EQ(rows[r].holding_force.has_value(),
                !unknown_slide && now[r].holding_force.has_value());
      for (std::size_t i = 0; i < 3; ++i)
        if (unknown_slide && now[r].contacts[i].touching)
          EXPECT_TRUE(std::isnan(rows[r].slip[i]));
        else
          EXPECT_EQ(rows[r].slip[i], now[r].slip[i]);
    }
  }
}

TEST(TrajectoryLayouts, AFileWrittenBeforeLoadsHasNoGripForceOrTorques) {
  sample::Trajectory tr = sample::sample_trajectory();
  for (TrajectoryRow& r : tr.rows) {
    r.grip_force = 12.5;
    r.torque = {1.0, 2.0, 3.0};
  }
  const std::string text = trajectory_csv(tr, sample::kFingers);
  const TrajectoryTable old = parse_trajectory_csv(
      without_columns(text, newer_columns(TrajectoryLayout::mu_critical, 3)), "old.csv");
  EXPECT_EQ(old.layout, TrajectoryLayout::mu_critical);
  for (const TrajectoryRow& r : trajectory_rows(old)) {
    EXPECT_FALSE(r.grip_force);
    EXPECT_TRUE(r.torque.empty());
  }
  // Against the loaded file the load columns differ: an old file is of a run without a load.
  const Comparison c = compare_trajectories(old, parse_trajectory_csv(text, "now.csv"));
  ASSERT_TRUE(c.first_difference);
  EXPECT_EQ(c.first_difference->column_name, "grip_force");
}

// The message of the InputError that parsing `text` throws ("" when it does not throw).
std::string refusal(const std::string& text) {
  try {
    parse_trajectory_csv(text, "bad.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// `csv` with the cell of `column` on line `line` (1 = the header, 2 = the first row) replaced.
std::string with_cell(std::string csv, int line, const std::string& column,
                      const std::string& cell) {
  const std::string header = csv.substr(0, csv.find('\n')) + ',';
  std::size_t j = 0;
  for (std::size_t at = 0; header.compare(at, column.size() + 1, column + ",") != 0;
       at = header.find(',', at) + 1)
    ++j;
  std::size_t start = 0;
  for (int l = 1; l < line; ++l) start = csv.find('\n', start) + 1;
  for (std::size_t k = 0; k < j; ++k) start = csv.find(',', start) + 1;
  const std::size_t end = csv.find_first_of(",\n", start);
  return csv.replace(start, end - start, cell);
}

TEST(TrajectoryLayouts, HeadersOfNoLayoutAndBadCellsOfAnOldOneAreRefusedInOneLine) {
  const std::string rolls = read_text(kSource / "tests/record/layouts/circle_roll_rolls.csv");
  const std::string slip = read_text(kSource / "tests/record/layouts/circle_roll_slip.csv");
  const std::string current = read_text(kSource / "tests/golden/circle_roll.csv");
  const std::string rolls_header = rolls.substr(0, rolls.find('\n'));
  const std::string slip_header = slip.substr(0, slip.find('\n'));
  const std::string rows_of_current = current.substr(current.find('\n') + 1);
  struct Case {
    std::string text;
    std::string needle;
  };
  const std::vector<Case> cases = {
      // A column count of no layout: the message of today, for the current layout.
      {rolls_header + ",mu_critical\n",
       "bad.csv line 1: not a trajectory.csv header: expected t,phase,kind,x,y,theta,q1_1,... "
       "with 14 + 7n columns for n fingers, got 22 columns"},
      // The count of an old layout with a wrong name: that layout's column.
      {with_cell(slip, 1, "vt2", "vt9"),
       "bad.csv line 1: not a trajectory.csv header: column 18 should be 'vt2' (2 fingers), got "
       "'vt9'"},
      {with_cell(rolls, 1, "residual", "holding_force"),
       "bad.csv line 1: not a trajectory.csv header: column 21 should be 'residual' (2 fingers)"},
      // Rows of another layout than the header's.
      {rolls_header + "\n" + rows_of_current, "bad.csv line 2: expected 21 cells, got 28"},
      // The cells of an old layout checked as the current layout's.
      {with_cell(rolls, 3, "u1", "abc"),
       "bad.csv line 3: column u1: expected a finite number or nothing, got 'abc'"},
      {with_cell(rolls, 3, "u1", ""), "bad.csv line 3: column u1: empty although contact1 is 1"},
      {with_cell(rolls, 4, "epsilon", "nan"),
       "bad.csv line 4: column epsilon: expected a finite number, got 'nan'"},
      {with_cell(slip, 3, "holding_force", "1.5"),
       "bad.csv line 3: column holding_force: written in a roll row"},
      {with_cell(slip, 3, "vt2", ""), "bad.csv line 3: column vt2: empty although contact2 is 1"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.needle);
    const std::string message = refusal(c.text);
    EXPECT_NE(message.find(c.needle), std::string::npos) << "message: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  // 21 columns are a current header of one finger and a first-layout header of two: each is
  // read as what its names say.
  EXPECT_EQ(refusal(rolls), "");
  const std::vector<std::string> one = trajectory_columns(1);
  ASSERT_EQ(one.size(), 21u);
  std::string one_header;
  for (const std::string& c : one) one_header += (one_header.empty() ? "" : ",") + c;
  const TrajectoryTable a = parse_trajectory_csv(one_header + "\n", "one.csv");
  EXPECT_EQ(a.fingers, 1);
  EXPECT_EQ(a.layout, kCurrentLayout);
  const TrajectoryTable b = parse_trajectory_csv(rolls_header + "\n", "two.csv");
  EXPECT_EQ(b.fingers, 2);
  EXPECT_EQ(b.layout, TrajectoryLayout::rolls);
}

}  // namespace
}  // namespace fingergait::record
