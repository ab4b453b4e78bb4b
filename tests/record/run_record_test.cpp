// Tests record/src/run_record.cpp on its own: a run's directory written and read back (the
// rows as simulated, bit for bit; the scenario as run), scenario.yaml's comment line over a
// scenario that reads back the same, and the refusals of a directory that is not a run's.
#include "fingergait/record/run_record.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/record/trajectory_csv.h"
#include "fingergait/sim/simulator.h"
#include "support/minimal_scenario.h"

namespace fingergait::record {
namespace {

using namespace fingergait::sim;  // the scenarios and runs the files hold

// Two fingers on the ellipse and a short roll (tests/support/minimal_scenario.h's scenario
// with a roll of its own).
const std::string kShort =
    test_support::minimal_scenario_with("phases:\n  - roll: {rotation_deg: 3, duration: 0.2}\n");

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("fingergait_run_record_test_" + std::to_string(::getpid())) /
                                    name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string refusal_of(const std::filesystem::path& dir) {
  try {
    read_run_record(dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunRecord, TheScenarioFileIsACommentOverTheResolvedScenario) {
  const Scenario s = parse_scenario(kShort, "short.yaml");
  const std::string text = scenario_record_yaml(s);
  const std::size_t eol = text.find('\n');
  ASSERT_NE(eol, std::string::npos);
  EXPECT_EQ(text.substr(0, 2), "# ");
  EXPECT_NE(text.find("reproduces trajectory.csv byte for byte"), std::string::npos);
  // Read back, the comment aside, it is the scenario written.
  const Scenario back = parse_scenario(text, "short.yaml");
  EXPECT_EQ(scenario_to_yaml(back), scenario_to_yaml(s));
  EXPECT_EQ(text.substr(eol + 1), scenario_to_yaml(s));
}

TEST(RunRecord, ARunWrittenReadsBackAsRun) {
  const Scenario s = parse_scenario(kShort, "short.yaml");
  const RunResult run = run_scenario(s);
  ASSERT_FALSE(run.failure);
  ASSERT_GE(run.trajectory.rows.size(), 2u);
  const std::filesystem::path dir = scratch("run");
  write_run_record(dir, s, run, 0.5);
  for (const char* file : {"trajectory.csv", "summary.json", "scenario.yaml"})
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  const RecordedRun back = read_run_record(dir);
  EXPECT_EQ(scenario_to_yaml(back.scenario), scenario_to_yaml(s));
  EXPECT_EQ(back.scenario.source, (dir / "scenario.yaml").string());
  ASSERT_EQ(back.rows.size(), run.trajectory.rows.size());
  for (std::size_t k = 0; k < back.rows.size(); ++k) {
    SCOPED_TRACE(k);
    const TrajectoryRow& a = run.trajectory.rows[k];
    const TrajectoryRow& b = back.rows[k];
    EXPECT_EQ(a.t, b.t);
    EXPECT_EQ(a.X_WO.p, b.X_WO.p);
    EXPECT_EQ(a.X_WO.theta, b.X_WO.theta);
    EXPECT_EQ(a.q, b.q);
    ASSERT_EQ(a.contacts.size(), b.contacts.size());
    for (std::size_t i = 0; i < a.contacts.size(); ++i) {
      EXPECT_EQ(a.contacts[i].touching, b.contacts[i].touching);
      EXPECT_EQ(a.contacts[i].u, b.contacts[i].u);
    }
    EXPECT_EQ(a.epsilon, b.epsilon);
    EXPECT_EQ(a.fc, b.fc);
  }
  std::filesystem::remove_all(dir.parent_path());
}

TEST(RunRecord, ADirectoryThatIsNotARunsIsRefusedNamingItsFile) {
  const std::filesystem::path dir = scratch("bad");
  EXPECT_EQ(refusal_of(dir), (dir / "scenario.yaml").string() +
                                 ": missing (a run directory records its scenario there; run it "
                                 "again to record it)");
  const Scenario s = parse_scenario(kShort, "short.yaml");
  write_file_atomic(dir / "scenario.yaml", scenario_record_yaml(s));
  // A trajectory of three fingers beside a scenario of two.
  TrajectoryRow row;
  row.q.assign(3, {0.0, 0.0, 0.0});
  row.contacts.assign(3, Contact{});
  row.slip.assign(3, 0.0);
  Trajectory three;
  three.rows.push_back(row);
  write_file_atomic(dir / "trajectory.csv", trajectory_csv(three, 3));
  EXPECT_EQ(refusal_of(dir),
            (dir / "trajectory.csv").string() + ": 3 fingers, but scenario.yaml has 2");
  // Its header and no rows.
  write_file_atomic(dir / "trajectory.csv", trajectory_csv(Trajectory{}, 2));
  EXPECT_EQ(refusal_of(dir), (dir / "trajectory.csv").string() + ": no rows");
  std::filesystem::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace fingergait::record
