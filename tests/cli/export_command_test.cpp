// `fingergait export DIR --mujoco OUT` and `--mujoco OUT` on run and plan (cli/
// export_command.cpp): the three give the same two files byte for byte for the same run, the
// model names every joint, actuator and the keyframe of the protocol, ctrl.csv has one row
// per trajectory row in the actuators' order, and a failed export leaves OUT as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/subprocess.h"
#include "support/test_paths.h"

namespace fingergait {
namespace {

namespace fs = std::filesystem;
using test_support::ProcessResult;
using test_support::run_process;

const fs::path kScenarios = fs::path(FINGERGAIT_SOURCE_DIR) / "scenarios";

ProcessResult fingergait(const std::vector<std::string>& args, const fs::path& dir) {
  return run_process(FINGERGAIT_EXE, args, dir);
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(ExportCommand, RunAndExportWriteTheSameModelAndControls) {
  const fs::path dir = test_support::scratch_directory("export_same");
  const auto at = [&](const char* name) { return (dir / name).string(); };
  const std::string scenario = (kScenarios / "ellipse_slide.yaml").string();
  const ProcessResult run = fingergait(
      {"run", scenario, "--out", at("run"), "--no-frames", "--mujoco", at("run_mj")}, dir);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("wrote " + at("run_mj") + "/model.xml"), std::string::npos) << run.out;
  const ProcessResult exported =
      fingergait({"export", at("run"), "--mujoco", at("export_mj")}, dir);
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_EQ(exported.err, "");
  for (const char* file : {"model.xml", "ctrl.csv"}) {
    SCOPED_TRACE(file);
    EXPECT_EQ(read(dir / "run_mj" / file), read(dir / "export_mj" / file));
  }
  const std::string xml = read(dir / "export_mj" / "model.xml");
  for (const char* name :
       {"<body name=\"object\">", "name=\"object_x\" type=\"slide\"",
        "name=\"object_y\" type=\"slide\"", "name=\"object_theta\" type=\"hinge\"",
        "<key name=\"start\"", "collision=\"predefined\"", "cone=\"elliptic\"", "gravity=\"0 0 0\"",
        "<position name=\"finger3_q3\" joint=\"finger3_q3\"", "Replay protocol"})
    EXPECT_NE(xml.find(name), std::string::npos) << name;
  const std::string ctrl = read(dir / "export_mj" / "ctrl.csv");
  EXPECT_EQ(ctrl.substr(0, ctrl.find('\n')),
            "t,finger1_q1,finger1_q2,finger1_q3,finger2_q1,finger2_q2,finger2_q3,finger3_q1,"
            "finger3_q2,finger3_q3");
  EXPECT_EQ(lines(ctrl), lines(read(dir / "run" / "trajectory.csv")));
  // Again: byte-identical.
  ASSERT_EQ(fingergait({"export", at("run"), "--mujoco", at("again")}, dir).exit_code, 0);
  EXPECT_EQ(read(dir / "again" / "ctrl.csv"), ctrl);
}

TEST(ExportCommand, PlanWritesTheExportOfItsRun) {
  const fs::path dir = test_support::scratch_directory("export_plan");
  const auto at = [&](const char* name) { return (dir / name).string(); };
  const std::string task = (kScenarios / "tasks" / "ellipse_rotate_120.yaml").string();
  const ProcessResult plan = fingergait(
      {"plan", task, "--out", at("plan"), "--no-frames", "--mujoco", at("plan_mj")}, dir);
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const ProcessResult exported =
      fingergait({"export", at("plan"), "--mujoco", at("export_mj")}, dir);
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_EQ(read(dir / "plan_mj" / "ctrl.csv"), read(dir / "export_mj" / "ctrl.csv"));
  EXPECT_EQ(read(dir / "plan_mj" / "model.xml"), read(dir / "export_mj" / "model.xml"));
}

TEST(ExportCommand, AFailedExportLeavesItsOutputAsItWas) {
  const fs::path scratch = test_support::scratch_directory("export_failed");
  const fs::path dir = scratch / "work";
  fs::create_directories(dir / "run");
  std::ofstream(dir / "run" / "scenario.yaml") << "mu: 0.3\n";  // not a scenario
  fs::create_directories(dir / "mj");
  std::ofstream(dir / "mj" / "model.xml") << "old\n";
  const ProcessResult r =
      fingergait({"export", (dir / "run").string(), "--mujoco", (dir / "mj").string()}, scratch);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(read(dir / "mj" / "model.xml"), "old\n");
  EXPECT_FALSE(fs::exists(dir / "mj" / "ctrl.csv"));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 2u);  // run/ and mj/: no staging directory left behind
}

}  // namespace
}  // namespace fingergait
