// `fingergait run` when things go wrong: numerical faults end the run with exit
// code 3 and one line giving the time, the phase, the kind and the cause; SIGINT and
// SIGTERM end it at the next step with exit code 130; in both cases trajectory.csv is
// complete and valid up to that instant and summary.json records the failure. Outputs are
// staged beside --out (cli/output_dir.h): a refused run leaves --out as it was, and
// nothing temporary is left behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "fingergait/record/compare.h"
#include "support/subprocess.h"
#include "support/test_paths.h"

namespace fingergait {
namespace {

namespace fs = std::filesystem;
using test_support::count_lines;
using test_support::ProcessResult;
using test_support::read_file;
using test_support::run_process;

const fs::path kScenarios = fs::path(FINGERGAIT_SOURCE_DIR) / "scenarios";

// A fresh scratch directory for one test.
fs::path scratch(const std::string& name) {
  return test_support::scratch_directory("faults_" + name);
}

// scenarios/circle_roll.yaml with text appended (YAML: later top-level keys are new keys).
fs::path circle_with(const fs::path& dir, const std::string& extra,
                     const std::string& object = "") {
  std::string text = read_file(kScenarios / "circle_roll.yaml");
  if (!object.empty()) {
    const std::size_t at = text.find("object: circle:2");
    EXPECT_NE(at, std::string::npos);
    text.replace(at, std::string("object: circle:2").size(), "object: " + object);
  }
  const fs::path path = dir / "scenario.yaml";
  std::ofstream(path) << text << extra;
  return path;
}

// Entries of `dir` whose names mark a staging directory.
std::vector<std::string> leftovers(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos)
      out.push_back(e.path().string());
  return out;
}

// The kept outputs of a run that stopped early: trajectory.csv reads back (every row
// complete, finite, times non-decreasing) and summary.json's failure matches its last row.
nlohmann::json expect_kept(const fs::path& out, const std::string& kind) {
  const record::TrajectoryTable table = record::read_trajectory_csv(out / "trajectory.csv");
  EXPECT_FALSE(table.rows.empty());
  const nlohmann::json summary = nlohmann::json::parse(read_file(out / "summary.json"));
  EXPECT_TRUE(summary["failure"].is_object()) << summary.dump();
  if (!summary["failure"].is_object() || table.rows.empty()) return summary;
  const nlohmann::json& f = summary["failure"];
  EXPECT_EQ(f["kind"], kind) << f.dump();
  EXPECT_TRUE(f["t"].is_number() && f["phase"].is_number_integer() && f["cause"].is_string());
  EXPECT_EQ(summary["rows"].get<std::size_t>(), table.rows.size());
  EXPECT_NEAR(f["t"].get<double>(), table.rows.back().front().value, 1e-12);
  double t = -1.0;
  for (const std::vector<record::Cell>& row : table.rows) {
    EXPECT_EQ(row.size(), table.columns.size());
    EXPECT_GE(row.front().value, t);
    t = row.front().value;
    for (const record::Cell& c : row) EXPECT_TRUE(std::isfinite(c.value)) << c.text;
  }
  const nlohmann::json& last = summary["events"].back();
  EXPECT_EQ(last["cause"], "failure: " + f["cause"].get<std::string>());
  return summary;
}

TEST(RunFaults, TooMuchWorkExits3WithTimePhaseAndCause) {
  const fs::path dir = scratch("work");
  const fs::path yaml = circle_with(dir, "integrator: {max_steps: 5}\n");
  const fs::path out = dir / "run";
  const ProcessResult r =
      run_process(FINGERGAIT_EXE, {"run", yaml.string(), "--out", out.string()}, dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("fingergait: run failed at t = ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(" in phase 0 (solver): CVODE: too much work"), std::string::npos) << r.err;
  const nlohmann::json summary = expect_kept(out, "solver");
  EXPECT_EQ(summary["rows"], 6);  // the start and 5 steps
  // A failed run still draws what it has.
  EXPECT_TRUE(fs::exists(out / "frames" / "frame_0001.png"));
  EXPECT_TRUE(leftovers(dir).empty());
  fs::remove_all(dir);
}

TEST(RunFaults, ErrorTestAndConvergenceFailuresExit3) {
  const fs::path dir = scratch("cvode");
  struct Case {
    std::string integrator, flag;
  };
  const Case cases[] = {
      {"integrator: {rtol: 1.0e-12, atol: 1.0e-14, min_step: 0.05, max_nonlinear_iterations: 50}\n",
       "CV_ERR_FAILURE"},
      {"integrator: {method: bdf, min_step: 0.2, max_nonlinear_iterations: 1, "
       "max_convergence_failures: 1}\n",
       "CV_CONV_FAILURE"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.flag);
    const fs::path yaml = circle_with(dir, c.integrator);
    const fs::path out = dir / ("run_" + c.flag);
    const ProcessResult r = run_process(
        FINGERGAIT_EXE, {"run", yaml.string(), "--out", out.string(), "--no-frames"}, dir);
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("in phase 0 (solver)"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.flag), std::string::npos) << r.err;
    const nlohmann::json summary = expect_kept(out, "solver");
    EXPECT_NE(summary["failure"]["cause"].get<std::string>().find(c.flag), std::string::npos);
  }
  fs::remove_all(dir);
}

TEST(RunFaults, KinematicSingularityExits3) {
  // On the ellipse (2.4 cos u, 2 sin u) a 90° turn stretches the fingers straight.
  const fs::path dir = scratch("singular");
  std::string text = read_file(kScenarios / "circle_roll.yaml");
  text.replace(text.find("object: circle:2"), std::string("object: circle:2").size(),
               "object: ellipse:2.4,2");
  text.replace(text.find("rotation_deg: 60"), std::string("rotation_deg: 60").size(),
               "rotation_deg: 90");
  const fs::path yaml = dir / "scenario.yaml";
  std::ofstream(yaml) << text;
  const fs::path out = dir / "run";
  const ProcessResult r = run_process(
      FINGERGAIT_EXE, {"run", yaml.string(), "--out", out.string(), "--no-frames"}, dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("(kinematic_singularity): finger "), std::string::npos) << r.err;
  expect_kept(out, "kinematic_singularity");
  fs::remove_all(dir);
}

// A roll that must end (until: end, the default) but is stopped by a root function exits 3,
// saying how far it got; under until: event the same roll is a success.
TEST(RunFaults, ARollStoppedShortExits3UnlessItWasAskedToStopAtAnEvent) {
  const fs::path dir = scratch("short");
  const fs::path yaml = circle_with(dir, "clearance_threshold: 0.65\n");
  const fs::path out = dir / "run";
  const ProcessResult r = run_process(
      FINGERGAIT_EXE, {"run", yaml.string(), "--out", out.string(), "--no-frames"}, dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(" in phase 0 (interference): roll stopped at "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("° of 60.00°: clearance finger "), std::string::npos) << r.err;
  const nlohmann::json summary = expect_kept(out, "interference");
  ASSERT_EQ(summary["phases"].size(), 1u);
  const nlohmann::json& phase = summary["phases"][0];
  EXPECT_EQ(phase["stopped_by"].get<std::string>().rfind("clearance: ", 0), 0u) << phase.dump();
  EXPECT_GT(phase["rotation"].get<double>(), 0.1);
  EXPECT_LT(phase["rotation"].get<double>(), 60.0 * M_PI / 180.0);
  EXPECT_EQ(phase["translation"].size(), 2u);

  // until: event.
  std::string text = read_file(yaml);
  const std::size_t at = text.find("- roll: {");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + std::string("- roll: {").size(), "until: event, ");
  std::ofstream(yaml) << text;
  const fs::path out2 = dir / "run2";
  const ProcessResult ok = run_process(
      FINGERGAIT_EXE, {"run", yaml.string(), "--out", out2.string(), "--no-frames"}, dir);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(ok.err.empty()) << ok.err;
  const nlohmann::json s2 = nlohmann::json::parse(read_file(out2 / "summary.json"));
  EXPECT_TRUE(s2["failure"].is_null());
  EXPECT_EQ(s2["phases"][0]["stopped_by"], phase["stopped_by"]);
  EXPECT_EQ(s2["phases"][0]["rotation"], phase["rotation"]);
  EXPECT_EQ(read_file(out2 / "trajectory.csv"), read_file(out / "trajectory.csv"));
  fs::remove_all(dir);
}

TEST(RunFaults, SigintAndSigtermStopTheRunAndKeepIt) {
  for (const int signo : {SIGINT, SIGTERM}) {
    const std::string name = signo == SIGINT ? "SIGINT" : "SIGTERM";
    SCOPED_TRACE(name);
    const fs::path dir = scratch("signal_" + name);
    // About a million steps: far longer than the test waits.
    const fs::path yaml = circle_with(dir, "integrator: {max_step: 1.0e-6, max_steps: 10000000}\n");
    const fs::path out = dir / "run";
    const test_support::StartedProcess child = test_support::start_process(
        FINGERGAIT_EXE, {"run", yaml.string(), "--out", out.string()}, dir);
    ASSERT_GT(child.pid, 0);
    // The staging directory appears once the scenario is loaded and the run begins.
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (leftovers(dir).empty() && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_FALSE(leftovers(dir).empty());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ASSERT_EQ(::kill(child.pid, signo), 0);
    const ProcessResult r = test_support::finish_process(child, 60.0);
    const std::string& err = r.err;
    EXPECT_EQ(r.exit_code, 130) << err;
    EXPECT_EQ(count_lines(err), 1) << err;
    EXPECT_EQ(err.rfind("fingergait: interrupted by " + name + " at t = ", 0), 0u) << err;
    const nlohmann::json summary = expect_kept(out, "interrupted");
    EXPECT_EQ(summary["failure"]["cause"], "interrupted by " + name);
    EXPECT_GT(summary["rows"].get<int>(), 1);
    EXPECT_LT(summary["failure"]["t"].get<double>(), 1.0);
    EXPECT_FALSE(fs::exists(out / "frames"));  // an interrupted run is not drawn
    EXPECT_TRUE(leftovers(dir).empty());
    fs::remove_all(dir);
  }
}

TEST(RunFaults, SigintAbandonsAnAtlasAndLeavesOutAsItWas) {
  const fs::path dir = scratch("atlas_signal");
  const fs::path out = dir / "atlas";
  // About 1.3e8 cells: a second or more on this machine, far longer than the wait.
  const test_support::StartedProcess child =
      test_support::start_process(FINGERGAIT_EXE,
                                  {"atlas", "--object", "ellipse:4,2.5", "--mu", "0.3", "--fingers",
                                   "3", "--res", "512", "--out", out.string()},
                                  dir);
  ASSERT_GT(child.pid, 0);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (leftovers(dir).empty() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_FALSE(leftovers(dir).empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_EQ(::kill(child.pid, SIGINT), 0);
  const ProcessResult r = test_support::finish_process(child, 120.0);
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("fingergait: interrupted by SIGINT; " + out.string() + " is left as it was"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(leftovers(dir).empty());
  fs::remove_all(dir);
}

TEST(RunFaults, ARefusedRunLeavesOutAsItWas) {
  const fs::path dir = scratch("staging");
  const fs::path out = dir / "run";
  fs::create_directories(out / "frames");
  std::ofstream(out / "keep.txt") << "mine\n";
  std::ofstream(out / "trajectory.csv") << "old\n";
  std::ofstream(out / "frames" / "frame_0099.png") << "old frame\n";

  // Refused scenarios (exit 2): --out is untouched, no staging directory remains.
  const fs::path bad = circle_with(dir, "integrator: {max_step: -1}\n");
  const ProcessResult refused =
      run_process(FINGERGAIT_EXE, {"run", bad.string(), "--out", out.string()}, dir);
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_EQ(read_file(out / "trajectory.csv"), "old\n");
  EXPECT_EQ(read_file(out / "keep.txt"), "mine\n");
  EXPECT_TRUE(fs::exists(out / "frames" / "frame_0099.png"));
  EXPECT_TRUE(leftovers(dir).empty());
  const ProcessResult bad_size = run_process(
      FINGERGAIT_EXE,
      {"run", (kScenarios / "circle_roll.yaml").string(), "--out", out.string(), "--size", "0x0"},
      dir);
  EXPECT_EQ(bad_size.exit_code, 2) << bad_size.err;
  EXPECT_EQ(read_file(out / "trajectory.csv"), "old\n");

  // A good run replaces what it writes (frames/ as a whole) and leaves the rest alone.
  const ProcessResult good = run_process(
      FINGERGAIT_EXE,
      {"run", (kScenarios / "circle_roll.yaml").string(), "--out", out.string(), "--size", "96x72"},
      dir);
  EXPECT_EQ(good.exit_code, 0) << good.err;
  EXPECT_NE(read_file(out / "trajectory.csv"), "old\n");
  EXPECT_EQ(read_file(out / "keep.txt"), "mine\n");
  EXPECT_FALSE(fs::exists(out / "frames" / "frame_0099.png"));
  EXPECT_TRUE(fs::exists(out / "frames" / "frame_0001.png"));
  EXPECT_TRUE(fs::exists(out / "contact_sheet.png"));
  EXPECT_NE(good.out.find("wrote " + out.string() + "/trajectory.csv"), std::string::npos)
      << good.out;
  EXPECT_EQ(good.out.find(".tmp-"), std::string::npos) << good.out;
  EXPECT_TRUE(leftovers(dir).empty());

  // render redraws through a staging directory too.
  const std::string sheet = read_file(out / "contact_sheet.png");
  const ProcessResult again = run_process(
      FINGERGAIT_EXE, {"render", out.string(), "--size", "64x48", "--frames", "3"}, dir);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(fs::exists(out / "frames" / "frame_0003.png"));
  EXPECT_FALSE(fs::exists(out / "frames" / "frame_0004.png"));
  EXPECT_NE(read_file(out / "contact_sheet.png"), sheet);
  EXPECT_EQ(again.out.find(".tmp-"), std::string::npos) << again.out;
  EXPECT_TRUE(leftovers(dir).empty());

  // An --out that is a file, or below one, is refused before anything runs.
  std::ofstream(dir / "plain") << "x";
  for (const fs::path& target : {dir / "plain", dir / "plain" / "sub"}) {
    const ProcessResult r = run_process(
        FINGERGAIT_EXE,
        {"run", (kScenarios / "circle_roll.yaml").string(), "--out", target.string()}, dir);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("--out: "), std::string::npos) << r.err;
  }
  EXPECT_EQ(read_file(dir / "plain"), "x");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fingergait
