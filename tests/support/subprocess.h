// Running a program from a test: its exit code and both outputs, for the tests that drive
// the fingergait command line (tests/cli, tests/golden).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace fingergait::test_support {

struct ProcessResult {
  int exit_code = -1;  // 128 + signal number when killed by a signal
  std::string out, err;
};

// Runs `exe` with `args` (no shell), standard input from `input`, standard output and
// error through files in `scratch_dir`. A failure to start or wait is a test failure.
ProcessResult run_process(const std::string& exe, const std::vector<std::string>& args,
                          const std::filesystem::path& scratch_dir,
                          const std::filesystem::path& input = "/dev/null");

// The whole file as bytes ("" when it cannot be read).
std::string read_file(const std::filesystem::path& path);

}  // namespace fingergait::test_support
