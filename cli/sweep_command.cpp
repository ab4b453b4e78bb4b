// fingergait sweep SWEEP.yaml --out DIR [--scheduler ADDRESS] [--workers N] [--resume]: handed,
// arguments unchanged, to `python3 -m fingergait.sweep` (python/fingergait/_sweep/), which
// runs the points on Dask; its exit code is the command's. The Python package must be
// importable by python3 (installed, or on PYTHONPATH).
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "fingergait/core/error.h"

namespace fingergait::cli {
namespace {

// The interpreter: $FINGERGAIT_PYTHON where set (the one the package was built for), else
// python3 on PATH.
int run_sweep(const std::vector<std::string>& args) {
  const char* chosen = std::getenv("FINGERGAIT_PYTHON");
  const std::string python = chosen != nullptr && *chosen != '\0' ? chosen : "python3";
  std::vector<std::string> argv{python, "-m", "fingergait.sweep"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c_argv;
  for (std::string& a : argv) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  ::execvp(python.c_str(), c_argv.data());
  // Only reached when the interpreter could not be started.
  throw EnvironmentError("sweep: " + python + " could not be started (" +
                         std::string(std::strerror(errno)) +
                         "); the sweep runs in the Python package (python3 -m fingergait.sweep; "
                         "FINGERGAIT_PYTHON names another interpreter)");
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<std::vector<std::string>>();
  CLI::App* s = app.add_subcommand(
      "sweep", "Plan, run or test every point of SWEEP.yaml on Dask (python3 -m fingergait.sweep)");
  s->prefix_command();  // everything after `sweep` goes to Python as it is,
  s->set_help_flag();   // --help too: the options are the Python command's
  return [s, args] { return s->parsed() ? run_sweep(s->remaining()) : -1; };
}

}  // namespace fingergait::cli
