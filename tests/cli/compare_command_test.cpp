// `fingergait compare` as a program (cli/compare_command.cpp): in time, a run at another rtol
// agrees and says how closely, per column group; a changed roll parts in one line and exit 1;
// --json gives the same; --plot draws a PNG; a file of an older layout (tests/record/layouts)
// agrees with the current golden of its run and says which column it could not compare.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/subprocess.h"
#include "support/test_paths.h"

namespace fingergait {
namespace {

namespace fs = std::filesystem;
using test_support::ProcessResult;
using test_support::read_file;
using test_support::run_process;

const fs::path kScenarios = fs::path(FINGERGAIT_SOURCE_DIR) / "scenarios";

ProcessResult fingergait(const std::vector<std::string>& args, const fs::path& dir) {
  return run_process(FINGERGAIT_EXE, args, dir);
}

// scenarios/NAME.yaml run into dir/out, its resolved scenario edited by `edit` first.
fs::path run_edited(const fs::path& dir, const std::string& out, const std::string& from,
                    const std::string& to) {
  const fs::path first = dir / "golden";
  if (!fs::exists(first / "scenario.yaml")) {
    const ProcessResult r = fingergait({"run", (kScenarios / "ellipse_rotate_120.yaml").string(),
                                        "--out", first.string(), "--no-frames"},
                                       dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  std::string text = read_file(first / "scenario.yaml");
  if (!from.empty()) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  std::ofstream(dir / (out + ".yaml")) << text;
  const ProcessResult r = fingergait(
      {"run", (dir / (out + ".yaml")).string(), "--out", (dir / out).string(), "--no-frames"}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir / out / "trajectory.csv";
}

TEST(CompareCommand, AnotherRtolAgreesAndTheReportSaysHowClosely) {
  const fs::path dir = test_support::scratch_directory("compare_rtol");
  const fs::path golden = run_edited(dir, "same", "", "");
  const fs::path other = run_edited(dir, "rtol9", "rtol: 1e-10", "rtol: 1e-09");
  const ProcessResult r = fingergait({"compare", golden.string(), other.string()}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("within tolerance (", 0), 0u) << r.out;
  for (const char* group : {"events", "pose", "joints", "u ", "epsilon", "clearance"})
    EXPECT_NE(r.out.find("  " + std::string(group)), std::string::npos) << group << "\n" << r.out;

  const ProcessResult j = fingergait({"compare", golden.string(), other.string(), "--json"}, dir);
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const nlohmann::json report = nlohmann::json::parse(j.out);
  EXPECT_TRUE(report["agree"].get<bool>());
  EXPECT_TRUE(report["first_difference"].is_null());
  ASSERT_TRUE(report["groups"].is_array());
  EXPECT_GE(report["groups"].size(), 6u);
  EXPECT_NE(report["rows"][0].get<int>(), report["rows"][1].get<int>());

  // --plot draws the two: a PNG, and the same report.
  const fs::path png = dir / "plot.png";
  const ProcessResult p =
      fingergait({"compare", golden.string(), other.string(), "--plot", png.string()}, dir);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(p.out, r.out);
  EXPECT_EQ(read_file(png).substr(1, 3), "PNG");
}

TEST(CompareCommand, AChangedRollPartsInOneLineWithExit1) {
  const fs::path dir = test_support::scratch_directory("compare_part");
  const fs::path golden = run_edited(dir, "same", "", "");
  const fs::path changed = run_edited(dir, "changed", "rotation_deg: 24,", "rotation_deg: 24.001,");
  const ProcessResult r = fingergait({"compare", golden.string(), changed.string()}, dir);
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("trajectories part at t = 0.08", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("(interpolated)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("largest deviation per column group:"), std::string::npos) << r.out;
  const ProcessResult j = fingergait({"compare", golden.string(), changed.string(), "--json"}, dir);
  ASSERT_EQ(j.exit_code, 1) << j.err;
  const nlohmann::json report = nlohmann::json::parse(j.out);
  EXPECT_FALSE(report["agree"].get<bool>());
  EXPECT_LT(report["first_difference"]["t"].get<double>(), 1.0);
  EXPECT_FALSE(report["first_difference"]["event"].get<bool>());
}

TEST(CompareCommand, AFileOfAnOlderLayoutAgreesWithTheCurrentOneAndSaysWhatItLeftOut) {
  const fs::path dir = test_support::scratch_directory("compare_layouts");
  const fs::path source = FINGERGAIT_SOURCE_DIR;
  const std::string current = (source / "tests/golden/circle_roll.csv").string();
  const std::string rolls = (source / "tests/record/layouts/circle_roll_rolls.csv").string();
  const std::string before_loads =
      (source / "tests/record/layouts/circle_roll_mu_critical.csv").string();
  const ProcessResult r = fingergait({"compare", rolls, current}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("within tolerance (119 and 119 rows, 1 segments)\n"
                        "not compared (not recorded in an older trajectory.csv layout): "
                        "mu_critical\n",
                        0),
            0u)
      << r.out;
  const ProcessResult j = fingergait({"compare", current, rolls, "--json"}, dir);
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const nlohmann::json report = nlohmann::json::parse(j.out);
  EXPECT_TRUE(report["agree"].get<bool>());
  EXPECT_EQ(report["not_recorded"], nlohmann::json::array({"mu_critical"}));
  // mu_critical recorded, the load columns empty in both: the same cells.
  const ProcessResult same = fingergait({"compare", before_loads, current}, dir);
  ASSERT_EQ(same.exit_code, 0) << same.err;
  EXPECT_EQ(same.out, "identical (119 rows)\n");
}

}  // namespace
}  // namespace fingergait
