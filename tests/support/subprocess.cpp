#include "support/subprocess.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace fingergait::test_support {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

StartedProcess start_process(const std::string& exe, const std::vector<std::string>& args,
                             const std::filesystem::path& scratch_dir,
                             const std::filesystem::path& input) {
  StartedProcess p;
  p.out_path = scratch_dir / ".stdout";
  p.err_path = scratch_dir / ".stderr";
  const std::string in_path = input.string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, in_path.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, p.out_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, p.err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::string program = exe;
  std::vector<std::string> storage = args;
  std::vector<char*> argv{program.data()};
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    ADD_FAILURE() << "cannot start " << exe << ": " << std::strerror(rc);
    return p;
  }
  p.pid = pid;
  return p;
}

ProcessResult finish_process(const StartedProcess& p, double limit) {
  ProcessResult r;
  if (p.pid < 0) return r;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit);
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(p.pid, &status, limit > 0.0 ? WNOHANG : 0);
    if (done == p.pid) break;
    if (done < 0 && errno != EINTR) {
      ADD_FAILURE() << "waitpid failed: " << std::strerror(errno);
      return r;
    }
    if (limit > 0.0 && std::chrono::steady_clock::now() > until) {
      ::kill(p.pid, SIGKILL);
      ::waitpid(p.pid, &status, 0);
      ADD_FAILURE() << "the process did not end within " << limit << " s; killed";
      break;
    }
    if (limit > 0.0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(p.out_path);
  r.err = read_file(p.err_path);
  return r;
}

ProcessResult run_process(const std::string& exe, const std::vector<std::string>& args,
                          const std::filesystem::path& scratch_dir,
                          const std::filesystem::path& input) {
  return finish_process(start_process(exe, args, scratch_dir, input));
}

std::filesystem::path scratch_directory(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  ("fingergait_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

int count_lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace fingergait::test_support
