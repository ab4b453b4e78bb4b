// `fingergait view` and the page `run` writes: view.html by default, none with --no-view,
// the same bytes from `view DIR` (and from a second run), --out elsewhere, one line on
// standard output. Bad input is tests/bad's (cases.txt, "view").
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/subprocess.h"
#include "support/test_paths.h"

namespace fingergait {
namespace {

namespace fs = std::filesystem;
using test_support::read_file;
using test_support::run_process;

TEST(ViewCommand, RunWritesThePageThatViewWritesAgain) {
  const fs::path dir = test_support::scratch_directory("view_command");
  const std::string scenario =
      (fs::path(FINGERGAIT_SOURCE_DIR) / "scenarios" / "circle_roll.yaml").string();
  const auto with = run_process(
      FINGERGAIT_EXE, {"run", scenario, "--out", (dir / "a").string(), "--no-frames"}, dir);
  ASSERT_EQ(with.exit_code, 0) << with.err;
  EXPECT_NE(with.out.find("wrote " + (dir / "a" / "view.html").string() + " ("), std::string::npos)
      << with.out;
  const auto without = run_process(
      FINGERGAIT_EXE, {"run", scenario, "--out", (dir / "b").string(), "--no-frames", "--no-view"},
      dir);
  ASSERT_EQ(without.exit_code, 0) << without.err;
  EXPECT_FALSE(fs::exists(dir / "b" / "view.html"));
  EXPECT_EQ(without.out.find("view.html"), std::string::npos) << without.out;

  const auto view = run_process(FINGERGAIT_EXE, {"view", (dir / "b").string()}, dir);
  ASSERT_EQ(view.exit_code, 0) << view.err;
  EXPECT_EQ(test_support::count_lines(view.out), 1) << view.out;
  EXPECT_TRUE(view.err.empty()) << view.err;
  const std::string page = read_file(dir / "a" / "view.html");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(read_file(dir / "b" / "view.html"), page);  // the same run, the same bytes

  const auto out = run_process(
      FINGERGAIT_EXE, {"view", (dir / "a").string(), "--out", (dir / "page.html").string()}, dir);
  ASSERT_EQ(out.exit_code, 0) << out.err;
  EXPECT_EQ(read_file(dir / "page.html"), page);
  // Nothing but the page and the run's directories (no temporary file left).
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().front() != '.') ++entries;  // not .stdout, .stderr
  EXPECT_EQ(entries, 3);                                         // a, b, page.html
}

}  // namespace
}  // namespace fingergait
