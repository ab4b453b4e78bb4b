// A run directory is its own record (cli/run_command.cpp, cli/render_command.cpp):
// DIR/scenario.yaml, the resolved scenario, reproduces DIR/trajectory.csv byte for byte for
// every shipped scenario, and `render DIR` draws from scenario.yaml and trajectory.csv alone;
// `render --only` writes the figures it names and leaves the others as they were.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "support/subprocess.h"
#include "support/test_paths.h"

namespace fingergait {
namespace {

namespace fs = std::filesystem;
using test_support::ProcessResult;
using test_support::read_file;
using test_support::run_process;

const fs::path kScenarios = fs::path(FINGERGAIT_SOURCE_DIR) / "scenarios";

fs::path scratch(const std::string& name) {
  return test_support::scratch_directory("record_" + name);
}

std::vector<fs::path> shipped_scenarios() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kScenarios))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

ProcessResult fingergait(const std::vector<std::string>& args, const fs::path& dir) {
  return run_process(FINGERGAIT_EXE, args, dir);
}

TEST(RunRecord, TheRecordedScenarioReproducesTheTrajectoryOfEveryShippedScenario) {
  const std::vector<fs::path> scenarios = shipped_scenarios();
  ASSERT_GE(scenarios.size(), 3u);
  const fs::path dir = scratch("replay");
  for (const fs::path& scenario : scenarios) {
    SCOPED_TRACE(scenario.string());
    const fs::path a = dir / (scenario.stem().string() + "_a");
    const fs::path b = dir / (scenario.stem().string() + "_b");
    const ProcessResult first =
        fingergait({"run", scenario.string(), "--out", a.string(), "--no-frames"}, dir);
    ASSERT_EQ(first.exit_code, 0) << first.err;
    ASSERT_TRUE(fs::exists(a / "scenario.yaml"));
    const ProcessResult again = fingergait(
        {"run", (a / "scenario.yaml").string(), "--out", b.string(), "--no-frames"}, dir);
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(read_file(b / "trajectory.csv"), read_file(a / "trajectory.csv"));
    // Resolving a resolved scenario changes nothing.
    EXPECT_EQ(read_file(b / "scenario.yaml"), read_file(a / "scenario.yaml"));
  }
}

TEST(RunRecord, RenderNeedsOnlyTheScenarioAndTheTrajectory) {
  const fs::path dir = scratch("render");
  const fs::path run = dir / "run";
  const ProcessResult r = fingergait({"run", (kScenarios / "ellipse_rotate_120.yaml").string(),
                                      "--out", run.string(), "--no-frames"},
                                     dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // A directory with nothing else: render draws every figure from the two files.
  const fs::path bare = dir / "bare";
  fs::create_directories(bare);
  fs::copy_file(run / "scenario.yaml", bare / "scenario.yaml");
  fs::copy_file(run / "trajectory.csv", bare / "trajectory.csv");
  const ProcessResult drawn =
      fingergait({"render", bare.string(), "--size", "64x48", "--frames", "3"}, dir);
  ASSERT_EQ(drawn.exit_code, 0) << drawn.err;
  EXPECT_TRUE(fs::exists(bare / "frames" / "frame_0003.png"));
  EXPECT_TRUE(fs::exists(bare / "contact_sheet.png"));
  EXPECT_TRUE(fs::exists(bare / "cspace.png"));
  EXPECT_FALSE(fs::exists(bare / "summary.json"));
}

TEST(RunRecord, RenderOnlyWritesTheFiguresItNames) {
  const fs::path dir = scratch("only");
  const fs::path run = dir / "run";
  const ProcessResult r = fingergait({"run", (kScenarios / "ellipse_rotate_120.yaml").string(),
                                      "--out", run.string(), "--size", "64x48"},
                                     dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string frame = read_file(run / "frames" / "frame_0001.png");
  const std::string sheet = read_file(run / "contact_sheet.png");
  const std::string cspace = read_file(run / "cspace.png");

  // The sheet alone, at another size: the frames and Fig. 7 stay as they were.
  const ProcessResult only_sheet =
      fingergait({"render", run.string(), "--only", "sheet", "--size", "96x72"}, dir);
  ASSERT_EQ(only_sheet.exit_code, 0) << only_sheet.err;
  EXPECT_NE(read_file(run / "contact_sheet.png"), sheet);
  EXPECT_EQ(read_file(run / "frames" / "frame_0001.png"), frame);
  EXPECT_EQ(read_file(run / "cspace.png"), cspace);
  EXPECT_EQ(only_sheet.out.find("frames/frame_0001.png"), std::string::npos) << only_sheet.out;

  // The frames alone: the sheet just drawn stays; Fig. 7 is not drawn.
  fs::remove(run / "cspace.png");
  const std::string sheet2 = read_file(run / "contact_sheet.png");
  const ProcessResult only_frames =
      fingergait({"render", run.string(), "--only", "frames", "--size", "96x72"}, dir);
  ASSERT_EQ(only_frames.exit_code, 0) << only_frames.err;
  EXPECT_NE(read_file(run / "frames" / "frame_0001.png"), frame);
  EXPECT_EQ(read_file(run / "contact_sheet.png"), sheet2);
  EXPECT_FALSE(fs::exists(run / "cspace.png"));

  // Fig. 7 alone, and two of them given together.
  const ProcessResult only_cspace = fingergait({"render", run.string(), "--only", "cspace"}, dir);
  ASSERT_EQ(only_cspace.exit_code, 0) << only_cspace.err;
  EXPECT_EQ(read_file(run / "cspace.png"), cspace);
  const ProcessResult two = fingergait(
      {"render", run.string(), "--only", "sheet", "--only", "cspace", "--size", "64x48"}, dir);
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(read_file(run / "contact_sheet.png"), sheet);
}

}  // namespace
}  // namespace fingergait
