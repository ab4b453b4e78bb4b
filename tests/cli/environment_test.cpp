// The environment tier of the command line (core/error.h: EnvironmentError, cli/errors.cpp):
// a machine that cannot give the program an OpenGL context, or a medium that takes no more
// output, ends it with one line "fingergait: environment: ..." and exit code 5 — never
// "internal error" (1) nor bad input (2) — and the output directory as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "support/file_size_limit.h"
#include "support/subprocess.h"
#include "support/test_paths.h"

namespace fingergait {
namespace {

namespace fs = std::filesystem;
using test_support::ProcessResult;
using test_support::run_process;

constexpr int kEnvironmentExit = 5;

const fs::path kScenario = fs::path(FINGERGAIT_SOURCE_DIR) / "scenarios" / "circle_roll.yaml";

ProcessResult fingergait(const std::vector<std::string>& args, const fs::path& dir) {
  return run_process(FINGERGAIT_EXE, args, dir);
}

// The names in `dir`, the scratch files of run_process (.stdout, .stderr) left out.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name != ".stdout" && name != ".stderr") out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Sets an environment variable for the children started while it lives.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (old_.has_value())
      ::setenv(name_.c_str(), old_->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

// Neither GL backend opens: OSMesa is a library that does not exist
// (FINGERGAIT_OSMESA_LIBRARY, render/gl_context.h) and glvnd's libEGL finds no vendor
// library (__EGL_VENDOR_LIBRARY_FILENAMES naming a file that does not exist), so `render`
// gets no context.
TEST(CliEnvironment, NoGlContextExitsWith5AndLeavesTheRunDirectory) {
  const fs::path dir = test_support::scratch_directory("cli_environment_gl");
  const fs::path run = dir / "run";
  const ProcessResult r =
      fingergait({"run", kScenario.string(), "--out", run.string(), "--no-frames"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> before = entries(run);

  const ScopedEnv no_osmesa("FINGERGAIT_OSMESA_LIBRARY", "libfingergait-no-such-osmesa.so");
  const ScopedEnv no_egl("__EGL_VENDOR_LIBRARY_FILENAMES",
                         (dir / "no-such-egl-vendor.json").c_str());
  const ProcessResult drawn =
      fingergait({"render", run.string(), "--size", "64x48", "--frames", "2"}, dir);
  EXPECT_EQ(drawn.exit_code, kEnvironmentExit) << drawn.err;
  EXPECT_EQ(test_support::count_lines(drawn.err), 1) << drawn.err;
  EXPECT_EQ(drawn.err.rfind("fingergait: environment: GlContext: no backend: OSMesa: ", 0), 0u)
      << drawn.err;
  EXPECT_NE(drawn.err.find("libfingergait-no-such-osmesa.so"), std::string::npos) << drawn.err;
  EXPECT_NE(drawn.err.find("; EGL: "), std::string::npos) << drawn.err;
  EXPECT_EQ(drawn.err.find("internal error"), std::string::npos) << drawn.err;
  EXPECT_EQ(entries(run), before);
  EXPECT_EQ(entries(dir), std::vector<std::string>{"run"}) << "no staging directory left";
}

// The medium takes no more: a file size limit of 16 KiB (as `ulimit -f 16`; a full disk
// fails the same write with ENOSPC) is below trajectory.csv's size, so its write fails.
TEST(CliEnvironment, AFullMediumExitsWith5AndLeavesNoOutput) {
  const fs::path dir = test_support::scratch_directory("cli_environment_full");
  const fs::path out = dir / "out";
  ProcessResult r;
  {
    const test_support::FileSizeLimit limit(16 * 1024);
    r = fingergait({"run", kScenario.string(), "--out", out.string(), "--no-frames"}, dir);
  }
  EXPECT_EQ(r.exit_code, kEnvironmentExit) << r.err;
  EXPECT_EQ(test_support::count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("fingergait: environment: cannot write '", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("trajectory.csv': File too large\n"), std::string::npos) << r.err;
  EXPECT_TRUE(entries(dir).empty()) << "neither --out nor a staging directory";
}

}  // namespace
}  // namespace fingergait
