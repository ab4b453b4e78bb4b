// `fingergait plan`: a plan written as plan.yaml and plan.json and run into the directory
// exactly as `fingergait run plan.yaml` runs it; no plan: exit 4 with one line and
// partial.yaml; --no-run; the same task, the same plan; view.html with the plan's stages.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/scenario.h"
#include "support/subprocess.h"
#include "support/test_paths.h"

namespace fingergait {
namespace {

namespace fs = std::filesystem;
using test_support::count_lines;
using test_support::ProcessResult;
using test_support::read_file;
using test_support::run_process;

const fs::path kTasks = fs::path(FINGERGAIT_SOURCE_DIR) / "scenarios/tasks";

// A fresh scratch directory for one test.
fs::path scratch(const std::string& name) {
  return test_support::scratch_directory("plan_" + name);
}

TEST(PlanCommand, WritesAPlanThatRunReplaysByteForByte) {
  const fs::path dir = scratch("found");
  const fs::path out = dir / "out";
  const std::string task = (kTasks / "disk_three_fingers_90.yaml").string();
  const ProcessResult r =
      run_process(FINGERGAIT_EXE, {"plan", task, "--out", out.string(), "--no-frames"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (const char* f : {"plan.yaml", "plan.json", "trajectory.csv", "summary.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_FALSE(fs::exists(out / "partial.yaml"));
  const std::string yaml = read_file(out / "plan.yaml");
  EXPECT_EQ(yaml.rfind("# A plan found by `fingergait plan ", 0), 0u) << yaml;
  const nlohmann::json j = nlohmann::json::parse(read_file(out / "plan.json"));
  EXPECT_TRUE(j["found"].get<bool>());
  EXPECT_GE(j["stages"].get<int>(), 2);
  EXPECT_EQ(j["stage_records"].size(), j["stages"].get<std::size_t>());
  EXPECT_GT(j["min_epsilon"].get<double>(), 0.0);
  EXPECT_TRUE(j["blocked_by"].is_null());

  // `fingergait run plan.yaml` gives the same trajectory.
  const fs::path again = dir / "again";
  const ProcessResult rr = run_process(
      FINGERGAIT_EXE, {"run", (out / "plan.yaml").string(), "--out", again.string(), "--no-frames"},
      dir);
  ASSERT_EQ(rr.exit_code, 0) << rr.err;
  EXPECT_EQ(read_file(again / "trajectory.csv"), read_file(out / "trajectory.csv"));

  // view.html: the plan's stages on its timeline (plan.json's words), and `fingergait view`
  // writes the same page again; the replay's page, without plan.json, has no stages.
  const std::string page = read_file(out / "view.html");
  EXPECT_NE(page.find("\"stages\":[{\"kind\":\"roll\""), std::string::npos);
  EXPECT_NE(page.find(j["stage_records"][1]["ended_by"].get<std::string>()), std::string::npos);
  EXPECT_NE(read_file(again / "view.html").find("\"stages\":[]"), std::string::npos);
  const ProcessResult rv =
      run_process(FINGERGAIT_EXE, {"view", out.string(), "--out", (dir / "v.html").string()}, dir);
  ASSERT_EQ(rv.exit_code, 0) << rv.err;
  EXPECT_EQ(read_file(dir / "v.html"), page);

  // The same task, the same plan (plan.json differs only in wall_s).
  const fs::path second = dir / "second";
  const ProcessResult r2 =
      run_process(FINGERGAIT_EXE, {"plan", task, "--out", second.string(), "--no-run"}, dir);
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_EQ(read_file(second / "plan.yaml"), yaml);
  EXPECT_FALSE(fs::exists(second / "trajectory.csv"));  // --no-run
  nlohmann::json j2 = nlohmann::json::parse(read_file(second / "plan.json"));
  nlohmann::json j1 = j;
  j1["wall_s"] = 0;
  j2["wall_s"] = 0;
  EXPECT_EQ(j1, j2);
  fs::remove_all(dir);
}

TEST(PlanCommand, NoPlanExits4WithOneLineAndThePartialPlan) {
  const fs::path dir = scratch("none");
  // The paper's task at μ = 0.05: its initial grasp does not hold the object.
  std::string text = read_file(kTasks / "ellipse_rotate_120.yaml");
  text.replace(text.find("mu: 0.3"), 7, "mu: 0.05");
  const fs::path task = dir / "task.yaml";
  std::ofstream(task) << text;
  const fs::path out = dir / "out";
  const ProcessResult r =
      run_process(FINGERGAIT_EXE, {"plan", task.string(), "--out", out.string()}, dir);
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("fingergait: no plan found: reached 0° of 120°: the initial grasp {1: u = "
                        "1.71, 2: u = 4.974} is not force-closure with mu = 0.05",
                        0),
            0u)
      << r.err;
  ASSERT_TRUE(fs::exists(out / "partial.yaml"));
  EXPECT_FALSE(fs::exists(out / "plan.yaml"));
  EXPECT_NO_THROW(record::load_scenario((out / "partial.yaml").string()));
  // No stage: the grasp held still (never a roll until an event), and the header says how
  // its replay ends, as `run` then ends it.
  const std::string partial = read_file(out / "partial.yaml");
  EXPECT_NE(partial.find("\n# `fingergait run` replays it until it fails at t = 0 "
                         "(force_closure): roll starts without force closure of the contacts {1: "
                         "u = 1.71, 2: u = 4.974}\n"),
            std::string::npos)
      << partial;
  EXPECT_NE(partial.find("  - roll: {rotation_deg: 0, center: [0, 0], translation: [0, 0], "
                         "duration: 0.5, rolling_weight: 0, until: end}\n"),
            std::string::npos)
      << partial;
  EXPECT_EQ(partial.find("until: event"), std::string::npos) << partial;
  const ProcessResult replay = run_process(
      FINGERGAIT_EXE,
      {"run", (out / "partial.yaml").string(), "--out", (dir / "replay").string(), "--no-frames"},
      dir);
  EXPECT_EQ(replay.exit_code, 3) << replay.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(out / "plan.json"));
  EXPECT_FALSE(j["found"].get<bool>());
  EXPECT_NE(j["blocked_by"].get<std::string>().find("not force-closure"), std::string::npos);
  fs::remove_all(dir);
}

// A partial plan that is no scenario `run` accepts says so in its header, in the loader's
// words, and `run` refuses it with them (exit 2): two short fingers on one side of a disk,
// parked where they fold onto themselves.
TEST(PlanCommand, APartialPlanRunRefusesSaysWhyInItsHeader) {
  const fs::path dir = scratch("refused");
  const fs::path task = dir / "task.yaml";
  std::ofstream(task) << "object: circle:2\nmu: 0.1\nhand:\n  tip_radius: 0.5\n  link_width: 0.2\n"
                         "  fingers:\n    - base: [5, 1.5, 180]\n      links: [1.2, 1.2, 0.5]\n"
                         "    - base: [5, -1.5, 180]\n      links: [1.2, 1.2, 0.5]\n"
                         "initial:\n  pose: [0, 0, 0]\ngoal:\n  rotation_deg: 90\n";
  const fs::path out = dir / "out";
  const ProcessResult r =
      run_process(FINGERGAIT_EXE, {"plan", task.string(), "--out", out.string()}, dir);
  ASSERT_EQ(r.exit_code, 4) << r.err;
  const std::string partial = read_file(out / "partial.yaml");
  const std::string says = "\n# `fingergait run` refuses it: ";
  const std::size_t at = partial.find(says);
  ASSERT_NE(at, std::string::npos) << partial.substr(0, 400);
  const std::string why =
      partial.substr(at + says.size(), partial.find('\n', at + 1) - at - says.size());
  const ProcessResult run =
      run_process(FINGERGAIT_EXE,
                  {"run", (out / "partial.yaml").string(), "--out", (dir / "run").string()}, dir);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(why), std::string::npos) << why << " / " << run.err;
  fs::remove_all(dir);
}

// SIGINT during the search (of the three-finger full turn, which searches for seconds): exit
// 130 with one line, and --out left as it was (here: absent), with no staging directory behind.
TEST(PlanCommand, SigintLeavesOutAsItWas) {
  const fs::path dir = scratch("sigint");
  const fs::path out = dir / "out";
  const test_support::StartedProcess child = test_support::start_process(
      FINGERGAIT_EXE,
      {"plan", (kTasks / "ellipse_rotate_360.yaml").string(), "--out", out.string()}, dir);
  ASSERT_GT(child.pid, 0);
  // The staging directory appears once the task is loaded and the search begins.
  const auto staged = [&] {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
    return false;
  };
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!staged() && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(staged());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(::kill(child.pid, SIGINT), 0);
  const ProcessResult r = test_support::finish_process(child, 120.0);
  EXPECT_EQ(r.exit_code, 130) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("interrupted by SIGINT during the search"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(staged());
  fs::remove_all(dir);
}

// A load the initial grasp cannot carry within the hand's limits (50 down on fingers that
// may press with at most 1 each): `plan` finds no plan (exit 4) and says which fingers and
// which limit; `run` of a roll from that grasp fails at its first row (exit 3, load_limit),
// naming the finger and the numbers. One line on standard error each.
TEST(PlanCommand, ALoadTheInitialGraspCannotCarryExits4AndItsRunExits3) {
  const fs::path dir = scratch("load");
  std::string task = read_file(kTasks / "disk_three_fingers_90.yaml");
  const auto put = [&](const std::string& after, const std::string& text) {
    const std::size_t at = task.find(after);
    ASSERT_NE(at, std::string::npos) << after;
    task.insert(at + after.size(), text);
  };
  put("mu: 0.7\n", "load: [{force: [0, -50], torque: 0}]\n");
  put("  link_width: 0.2\n", "  max_normal_force: 1\n");
  std::ofstream(dir / "task.yaml") << task;
  const ProcessResult p = run_process(
      FINGERGAIT_EXE, {"plan", (dir / "task.yaml").string(), "--out", (dir / "p").string()}, dir);
  EXPECT_EQ(p.exit_code, 4) << p.err;
  EXPECT_EQ(count_lines(p.err), 1) << p.err;
  EXPECT_NE(p.err.find("the initial grasp cannot carry the load: finger "), std::string::npos)
      << p.err;
  EXPECT_NE(p.err.find("above its max_normal_force 1 (load 1)"), std::string::npos) << p.err;

  std::string scenario =
      task.substr(0, task.find("goal:")) + "phases:\n  - roll: {rotation_deg: 10, duration: 1}\n";
  std::ofstream(dir / "scenario.yaml") << scenario;
  const ProcessResult r = run_process(
      FINGERGAIT_EXE,
      {"run", (dir / "scenario.yaml").string(), "--out", (dir / "r").string(), "--no-frames"}, dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("at t = 0 in phase 0 (load_limit)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("normal force"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("above its max_normal_force 1 (load 1)"), std::string::npos) << r.err;
  const nlohmann::json summary = nlohmann::json::parse(read_file(dir / "r" / "summary.json"));
  EXPECT_EQ(summary["failure"]["kind"], "load_limit");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fingergait
