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

// A started child process and the files its standard output and error go to.
struct StartedProcess {
  int pid = -1;  // -1: it could not be started (already a test failure)
  std::filesystem::path out_path, err_path;
};

// Starts `exe` with `args` (no shell), standard input from `input`, standard output and
// error into files in `scratch_dir`. A failure to start is a test failure.
StartedProcess start_process(const std::string& exe, const std::vector<std::string>& args,
                             const std::filesystem::path& scratch_dir,
                             const std::filesystem::path& input = "/dev/null");

// Waits for a started process, at most `limit` seconds (0: no limit); past the limit it is
// killed and that is a test failure.
ProcessResult finish_process(const StartedProcess& process, double limit = 0.0);

// start_process, then finish_process without a limit.
ProcessResult run_process(const std::string& exe, const std::vector<std::string>& args,
                          const std::filesystem::path& scratch_dir,
                          const std::filesystem::path& input = "/dev/null");

// The whole file as bytes ("" when it cannot be read).
std::string read_file(const std::filesystem::path& path);

// A fresh, empty scratch directory for one test: TMP/fingergait_NAME_PID.
std::filesystem::path scratch_directory(const std::string& name);

// The number of lines of a program's output ('\n' characters).
int count_lines(const std::string& text);

}  // namespace fingergait::test_support
