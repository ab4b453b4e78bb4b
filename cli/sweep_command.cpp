// fingergait sweep SWEEP.yaml --out DIR [--scheduler ADDRESS] [--workers N] [--resume]: handed,
// arguments unchanged, to `python3 -m fingergait.sweep` (python/fingergait/_sweep.py), which
// runs the points on Dask; its exit code is the command's. The Python package must be
// importable by python3 (installed, or on PYTHONPATH).
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "fingergait/core/error.h"

namespace fingergait::cli {
namespace {

int run_sweep(const std::vector<std::string>& args) {
  std::vector<std::string> argv{"python3", "-m", "fingergait.sweep"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c_argv;
  for (std::string& a : argv) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  ::execvp("python3", c_argv.data());
  // Only reached when python3 could not be started.
  throw EnvironmentError("sweep: python3 could not be started (" +
                         std::string(std::strerror(errno)) +
                         "); the sweep runs in the Python package (python3 -m fingergait.sweep)");
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<std::vector<std::string>>();
  CLI::App* s = app.add_subcommand(
      "sweep", "Plan, run or test every point of SWEEP.yaml on Dask (python3 -m fingergait.sweep)");
  s->prefix_command();  // everything after `sweep` goes to Python as it is
  return [s, args] { return s->parsed() ? run_sweep(s->remaining()) : -1; };
}

}  // namespace fingergait::cli
