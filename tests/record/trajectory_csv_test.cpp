// trajectory.csv (record/trajectory_csv.h): the writer's file read back bit for bit, files
// read by name, and every malformed file refused naming the file, the line and the column.
#include "fingergait/record/trajectory_csv.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/record/compare.h"
#include "record/sample_trajectory.h"

namespace fingergait::record {
namespace {

using namespace sample;

// The message of the InputError that parsing `text` throws ("" when it does not throw).
std::string refusal(const std::string& text) {
  try {
    parse_trajectory_csv(text, "bad.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ReadTrajectory, RoundTripsTrajectoryCsvExactly) {
  const Trajectory tr = sample_trajectory();
  const std::string csv = trajectory_csv(tr, kFingers);
  const TrajectoryTable t = parse_trajectory_csv(csv, "test.csv");

  // The header is the writer's.
  EXPECT_EQ(t.fingers, kFingers);
  std::string header;
  for (const std::string& c : t.columns) header += (header.empty() ? "" : ",") + c;
  EXPECT_EQ(header + "\n", csv.substr(0, csv.find('\n') + 1));
  ASSERT_EQ(t.rows.size(), tr.rows.size());

  // Every number reads back bit for bit; the text columns as written.
  const auto value = [&](std::size_t row, const std::string& column) {
    const std::size_t j = t.column(column);
    EXPECT_NE(j, TrajectoryTable::npos) << column;
    return t.rows[row][j];
  };
  for (std::size_t i = 0; i < tr.rows.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    const TrajectoryRow& r = tr.rows[i];
    EXPECT_EQ(bits(value(i, "t").value), bits(r.t));
    EXPECT_EQ(value(i, "phase").value, r.phase);
    EXPECT_EQ(value(i, "kind").text, to_string(r.kind));
    EXPECT_EQ(bits(value(i, "x").value), bits(r.X_WO.p.x()));
    EXPECT_EQ(bits(value(i, "y").value), bits(r.X_WO.p.y()));
    EXPECT_EQ(bits(value(i, "theta").value), bits(r.X_WO.theta));
    for (int f = 0; f < kFingers; ++f) {
      const std::string n = std::to_string(f + 1);
      for (int j = 0; j < 3; ++j)
        EXPECT_EQ(bits(value(i, "q" + n + "_" + std::to_string(j + 1)).value), bits(r.q[f][j]));
      EXPECT_EQ(value(i, "contact" + n).text, r.contacts[f].touching ? "1" : "0");
      if (r.contacts[f].touching)
        EXPECT_EQ(bits(value(i, "u" + n).value), bits(r.contacts[f].u));
      else
        EXPECT_EQ(value(i, "u" + n).text, "");
    }
    EXPECT_EQ(value(i, "fc").text, r.fc ? "1" : "0");
    EXPECT_EQ(value(i, "modes").text, modes_string(r.modes));
    EXPECT_EQ(bits(value(i, "epsilon").value), bits(r.epsilon));
    EXPECT_EQ(bits(value(i, "clearance").value), bits(r.clearance));
    EXPECT_EQ(bits(value(i, "residual").value), bits(r.residual));
  }
  EXPECT_EQ(value(1, "modes").text, "12 23");
  EXPECT_TRUE(std::signbit(value(0, "theta").value));
  EXPECT_EQ(value(5, "clearance").value, kInf);
}

TEST(ReadTrajectory, ReadsAFileAndRefusesMissingOnesByName) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("fingergait_compare_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "trajectory.csv";
  {
    std::ofstream out(file, std::ios::binary);
    out << trajectory_csv(sample_trajectory(), kFingers);
  }
  const TrajectoryTable t = read_trajectory_csv(file);
  EXPECT_EQ(t.source, file.string());
  EXPECT_EQ(t.rows.size(), 6u);
  EXPECT_TRUE(compare_trajectories(t, table_of(sample_trajectory())).identical);

  for (const std::filesystem::path& bad : {dir / "missing.csv", dir}) {
    try {
      read_trajectory_csv(bad);
      ADD_FAILURE() << bad << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad.string()), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(ReadTrajectory, RefusesMalformedFilesNamingFileLineAndColumn) {
  const std::string good = trajectory_csv(sample_trajectory(), kFingers);
  ASSERT_EQ(refusal(good), "");
  struct Case {
    std::string text;
    std::string needle;
  };
  const std::string header = good.substr(0, good.find('\n') + 1);
  const std::vector<Case> cases = {
      {"", "bad.csv line 1: empty file"},
      {"t,phase\n", "bad.csv line 1: not a trajectory.csv header"},
      {"x" + good, "bad.csv line 1: not a trajectory.csv header: column 1 should be 't'"},
      {with_cell(good, 1, "u2", "v2"),
       "bad.csv line 1: not a trajectory.csv header: column 20 should be 'u2'"},
      {good.substr(0, good.size() - 1), "bad.csv line 7: the last line has no newline"},
      {header + "\n", "bad.csv line 2: empty line"},
      {with_cell(good, 3, "residual", "1\r"), "bad.csv line 3: carriage return"},
      {with_cell(good, 3, "x", "1,2"), "bad.csv line 3: expected 35 cells, got 36"},
      {with_cell(good, 4, "q2_1", "0.5x"),
       "bad.csv line 4: column q2_1: expected a finite number, got '0.5x'"},
      {with_cell(good, 4, "q2_1", " 0.5"), "bad.csv line 4: column q2_1: expected a finite number"},
      {with_cell(good, 4, "q2_1", "+0.5"), "bad.csv line 4: column q2_1: expected a finite number"},
      {with_cell(good, 5, "t", "nan"),
       "bad.csv line 5: column t: expected a finite number, got 'nan'"},
      {with_cell(good, 5, "epsilon", "inf"),
       "bad.csv line 5: column epsilon: expected a finite number"},
      {with_cell(good, 5, "x", ""), "bad.csv line 5: column x: expected a finite number, got ''"},
      {with_cell(good, 5, "clearance", "-inf"),
       "bad.csv line 5: column clearance: expected a finite number or inf"},
      {with_cell(good, 5, "clearance", "nan"), "bad.csv line 5: column clearance"},
      {with_cell(good, 2, "phase", "-1"), "bad.csv line 2: column phase: expected a phase number"},
      {with_cell(good, 2, "phase", "01"), "bad.csv line 2: column phase: expected a phase number"},
      {with_cell(good, 2, "phase", "0.0"), "bad.csv line 2: column phase"},
      {with_cell(good, 2, "kind", "Roll"),
       "bad.csv line 2: column kind: expected roll, gait or slide, got 'Roll'"},
      {with_cell(good, 2, "contact3", "2"), "bad.csv line 2: column contact3: expected 0 or 1"},
      {with_cell(good, 2, "fc", "true"), "bad.csv line 2: column fc: expected 0 or 1"},
      {with_cell(good, 3, "modes", "12  23"), "bad.csv line 3: column modes: expected modes"},
      {with_cell(good, 3, "modes", "12;23"), "bad.csv line 3: column modes"},
      {with_cell(good, 3, "modes", " 12"), "bad.csv line 3: column modes"},
      {with_cell(good, 3, "u1", ""), "bad.csv line 3: column u1: empty although contact1 is 1"},
      {with_cell(good, 6, "u2", "1.5"),
       "bad.csv line 6: column u2: written although contact2 is 0"},
      {with_cell(good, 6, "u1", "abc"),
       "bad.csv line 6: column u1: expected a finite number or nothing"},
      {with_cell(good, 3, "vt1", ""), "bad.csv line 3: column vt1: empty although contact1 is 1"},
      {with_cell(good, 6, "vt2", "0"),
       "bad.csv line 6: column vt2: written although contact2 is 0"},
      {with_cell(good, 4, "vt3", "inf"),
       "bad.csv line 4: column vt3: expected a finite number or nothing, got 'inf'"},
      {with_cell(good, 3, "holding_force", "1.5"),
       "bad.csv line 3: column holding_force: written in a roll row"},
      {with_cell(good, 3, "kind", "slide"),
       "bad.csv line 3: column holding_force: empty in a slide row"},
      {with_cell(with_cell(good, 3, "kind", "slide"), 3, "holding_force", "-1"),
       "bad.csv line 3: column holding_force: expected a number ≥ 0, inf or nothing, got '-1'"},
      {with_cell(good, 3, "mu_critical", ""),
       "bad.csv line 3: column mu_critical: expected a number ≥ 0 or inf, got ''"},
      {with_cell(good, 4, "mu_critical", "-0.5"),
       "bad.csv line 4: column mu_critical: expected a number ≥ 0 or inf, got '-0.5'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.needle);
    const std::string message = refusal(c.text);
    EXPECT_NE(message.find(c.needle), std::string::npos) << "message: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  // A header alone is a trajectory of no rows.
  EXPECT_EQ(parse_trajectory_csv(header, "h.csv").rows.size(), 0u);
}

// The rows read back are the rows written, ψ aside (the file does not hold it).
TEST(TrajectoryRows, RowsReadBackAreTheRowsWritten) {
  Trajectory tr = sample_trajectory();
  tr.rows[2].kind = PhaseKind::slide;
  tr.rows[2].slip = {0.0, 0.0, -0.125};
  tr.rows[2].holding_force = 3.5;
  tr.rows[1].mu_critical = 0.2110000000000001;
  const std::vector<TrajectoryRow> rows = trajectory_rows(table_of(tr));
  ASSERT_EQ(rows.size(), tr.rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    const TrajectoryRow& a = tr.rows[i];
    const TrajectoryRow& b = rows[i];
    EXPECT_EQ(bits(a.t), bits(b.t));
    EXPECT_EQ(a.phase, b.phase);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(bits(a.X_WO.theta), bits(b.X_WO.theta));
    EXPECT_EQ(a.q, b.q);
    for (int f = 0; f < kFingers; ++f) {
      EXPECT_EQ(a.contacts[f].touching, b.contacts[f].touching);
      if (a.contacts[f].touching) {
        EXPECT_EQ(bits(a.contacts[f].u), bits(b.contacts[f].u));
      }
      EXPECT_EQ(b.contacts[f].psi, 0.0);
    }
    EXPECT_EQ(a.fc, b.fc);
    EXPECT_EQ(a.modes, b.modes);
    EXPECT_EQ(bits(a.epsilon), bits(b.epsilon));
    EXPECT_EQ(bits(a.clearance), bits(b.clearance));
    EXPECT_EQ(a.holding_force, b.holding_force);
    EXPECT_EQ(bits(a.mu_critical), bits(b.mu_critical));
  }
  EXPECT_EQ(rows[2].slip[2], -0.125);
  // Written again, the rows give the same file.
  Trajectory again;
  again.rows = rows;
  EXPECT_EQ(trajectory_csv(again, kFingers), trajectory_csv(tr, kFingers));
}

}  // namespace
}  // namespace fingergait::record
