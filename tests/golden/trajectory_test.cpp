// Tests the scenarios of tests/golden/goldens.txt end to end: `fingergait run` twice gives
// byte-identical trajectory.csv, and `fingergait compare` finds it within tolerance of the
// committed golden tests/golden/NAME.csv.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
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

const fs::path kSource = FINGERGAIT_SOURCE_DIR;
const fs::path kGoldenDir = kSource / "tests" / "golden";

using test_support::read_file;

// The scenarios of goldens.txt: one path a line, '#' comments and blank lines skipped.
std::vector<std::string> golden_scenarios() {
  std::vector<std::string> scenarios;
  std::ifstream in(kGoldenDir / "goldens.txt");
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    scenarios.push_back(line.substr(first, line.find_last_not_of(" \t") + 1 - first));
  }
  return scenarios;
}

std::string stem(const std::string& scenario) { return fs::path(scenario).stem().string(); }

using Output = test_support::ProcessResult;

// Runs the built fingergait with `args`, standard output and error kept in `dir`.
Output fingergait(const std::vector<std::string>& args, const fs::path& dir) {
  return test_support::run_process(FINGERGAIT_EXE, args, dir);
}

// The first line where two texts differ, 1-based (0 when they are equal).
std::size_t first_different_line(const std::string& a, const std::string& b) {
  const auto [ia, ib] = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
  if (ia == a.end() && ib == b.end()) return 0;
  return 1 + static_cast<std::size_t>(std::count(a.begin(), ia, '\n'));
}

const char* const kRebless =
    "if the change is intended, re-bless with scripts/bless_goldens.sh (tests/golden/README.md)";

TEST(GoldenList, EveryScenarioAndGoldenExistsAndEveryGoldenIsListed) {
  const std::vector<std::string> scenarios = golden_scenarios();
  ASSERT_FALSE(scenarios.empty()) << "no scenario in " << kGoldenDir / "goldens.txt";
  std::set<std::string> listed;
  for (const std::string& s : scenarios) {
    EXPECT_TRUE(fs::is_regular_file(kSource / s)) << s << " is listed but does not exist";
    EXPECT_TRUE(fs::is_regular_file(kGoldenDir / (stem(s) + ".csv")))
        << "no golden for " << s << ": run scripts/bless_goldens.sh " << stem(s);
    EXPECT_TRUE(listed.insert(stem(s)).second) << "two scenarios named " << stem(s);
  }
  for (const fs::directory_entry& e : fs::directory_iterator(kGoldenDir)) {
    if (e.path().extension() != ".csv") continue;
    EXPECT_TRUE(listed.count(e.path().stem().string()))
        << e.path().filename() << " is a golden of no scenario in goldens.txt";
  }
}

class Golden : public testing::TestWithParam<std::string> {};

TEST_P(Golden, RunIsDeterministicAndWithinToleranceOfTheGolden) {
  const std::string scenario = GetParam();
  const fs::path work = fs::path(FINGERGAIT_GOLDEN_WORK_DIR) / stem(scenario);
  fs::remove_all(work);
  fs::create_directories(work);

  // Two runs of the scenario.
  std::string csv[2];
  for (int i = 0; i < 2; ++i) {
    const fs::path out = work / ("run" + std::to_string(i + 1));
    const Output r = fingergait(
        {"run", (kSource / scenario).string(), "--out", out.string(), "--no-frames"}, work);
    ASSERT_EQ(r.exit_code, 0) << "fingergait run " << scenario << ":\n" << r.out << r.err;
    csv[i] = read_file(out / "trajectory.csv");
    ASSERT_FALSE(csv[i].empty()) << out / "trajectory.csv";
  }

  // Determinism: the same bytes twice.
  EXPECT_TRUE(csv[0] == csv[1]) << scenario << ": two runs differ first at line "
                                << first_different_line(csv[0], csv[1]) << " of "
                                << work / "run1/trajectory.csv"
                                << " and " << work / "run2/trajectory.csv";

  // The golden, compared by the program that users run.
  const fs::path golden = kGoldenDir / (stem(scenario) + ".csv");
  ASSERT_TRUE(fs::is_regular_file(golden)) << "no golden " << golden;
  const Output c =
      fingergait({"compare", golden.string(), (work / "run1" / "trajectory.csv").string()}, work);
  EXPECT_EQ(c.exit_code, 0) << scenario << " against " << golden << ": " << c.out << c.err
                            << kRebless;
  EXPECT_EQ(c.err, "");
  EXPECT_TRUE(c.out.starts_with("identical") || c.out.starts_with("within tolerance")) << c.out;
  std::printf("%s: %s", stem(scenario).c_str(), c.out.c_str());
}

// The test of scenarios/NAME.yaml is Scenarios/Golden.RunIs…/NAME.
std::string test_name(const testing::TestParamInfo<std::string>& param) {
  std::string name = stem(param.param);
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Golden, testing::ValuesIn(golden_scenarios()), test_name);

}  // namespace
}  // namespace fingergait
