// A run directory is its own record (cli/run_command.cpp, cli/render_command.cpp):
// DIR/scenario.yaml, the resolved scenario, reproduces DIR/trajectory.csv byte for byte for
// every shipped scenario, and `render DIR` draws from scenario.yaml and trajectory.csv alone;
// `render --only` writes the figures it names and leaves the others as they were; a
// trajectory.csv of an older layout (tests/record/layouts, or a slide run's with the newer
// columns dropped) renders and views, its frames those of the current file where nothing drawn
// was missing from it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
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

// A run directory of `scenario_yaml` and a trajectory.csv of text `trajectory`.
fs::path run_directory(const fs::path& dir, const fs::path& scenario_yaml,
                       const std::string& trajectory) {
  fs::create_directories(dir);
  fs::copy_file(scenario_yaml, dir / "scenario.yaml");
  std::ofstream(dir / "trajectory.csv", std::ios::binary) << trajectory;
  return dir;
}

// The text of `csv` without the columns named in `drop`.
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

TEST(RunRecord, RenderAndViewReadATrajectoryOfAnOlderLayout) {
  const fs::path dir = scratch("layouts");
  const fs::path run = dir / "run";
  const ProcessResult r = fingergait(
      {"run", (kScenarios / "circle_roll.yaml").string(), "--out", run.string(), "--no-frames"},
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path source = FINGERGAIT_SOURCE_DIR;
  const std::vector<std::string> render = {"--size", "64x48", "--frames", "3"};
  const auto draw = [&](const fs::path& d) {
    std::vector<std::string> args = {"render", d.string()};
    args.insert(args.end(), render.begin(), render.end());
    const ProcessResult p = fingergait(args, dir);
    EXPECT_EQ(p.exit_code, 0) << d << p.err;
    const ProcessResult v =
        fingergait({"view", d.string(), "--out", (d / "view.html").string()}, dir);
    EXPECT_EQ(v.exit_code, 0) << d << v.err;
  };
  const fs::path current = run_directory(dir / "current", run / "scenario.yaml",
                                         read_file(source / "tests/golden/circle_roll.csv"));
  draw(current);
  for (const char* file :
       {"circle_roll_rolls.csv", "circle_roll_slip.csv", "circle_roll_mu_critical.csv"}) {
    SCOPED_TRACE(file);
    const fs::path old = run_directory(dir / file, run / "scenario.yaml",
                                       read_file(source / "tests/record/layouts" / file));
    draw(old);
    for (const char* figure : {"frames/frame_0001.png", "frames/frame_0003.png",
                               "contact_sheet.png", "cspace.png", "view.html"})
      EXPECT_EQ(read_file(old / figure), read_file(current / figure)) << figure;
  }

  // An old run directory as a version of the first layout wrote it, its scenario.yaml too.
  draw(run_directory(dir / "old_run", source / "tests/record/layouts/circle_roll_scenario.yaml",
                     read_file(source / "tests/record/layouts/circle_roll_rolls.csv")));

  // A slide run in the first layout: no vt or holding_force, so the slider's slip is not
  // known and not drawn; it renders.
  const fs::path slide = dir / "slide";
  const ProcessResult s = fingergait(
      {"run", (kScenarios / "ellipse_slide.yaml").string(), "--out", slide.string(), "--no-frames"},
      dir);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const std::string rolls = without_columns(read_file(slide / "trajectory.csv"),
                                            {"vt1", "vt2", "vt3", "holding_force", "mu_critical",
                                             "grip_force", "torque1", "torque2", "torque3"});
  const fs::path old_slide = run_directory(dir / "slide_rolls", slide / "scenario.yaml", rolls);
  draw(old_slide);
  EXPECT_TRUE(fs::exists(old_slide / "frames" / "frame_0003.png"));
  EXPECT_TRUE(fs::exists(old_slide / "contact_sheet.png"));
}

}  // namespace
}  // namespace fingergait
