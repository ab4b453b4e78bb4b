// The fingergait command-line program. Bad input of any kind ends with one line on
// standard error and exit code 2; an environment that fails it (no GL context, a disk that
// is full) with "environment: ..." and exit code 5; a bug with "internal error" and exit
// code 1 (errors.h).
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "commands.h"
#include "errors.h"

int main(int argc, char** argv) {
  namespace cli = fingergait::cli;
  // fingergait draws frames on all cores itself (one GL context per thread); llvmpipe's own
  // rasteriser threads would only compete with them. A value the user set is kept.
  ::setenv("LP_NUM_THREADS", "0", 0);
  // A file size limit (ulimit -f) makes a write past it fail with EFBIG, reported as the
  // environment (exit 5) with the staged outputs removed, rather than kill the program.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{
      "fingergait: force closure, rolling manipulation and finger gaits of planar objects"};
  app.require_subcommand(1);
  const cli::Command commands[] = {
      cli::add_fc_command(app),      cli::add_atlas_command(app),  cli::add_run_command(app),
      cli::add_compare_command(app), cli::add_render_command(app), cli::add_plan_command(app),
      cli::add_export_command(app),  cli::add_sweep_command(app),  cli::add_view_command(app)};
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      known |= sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      cli::print_error("unknown command '" + std::string(argv[1]) + "' (commands: " + names + ")");
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::fputs(app.help("", CLI::AppFormatMode::All).c_str(), stdout);
    return 0;
  } catch (const CLI::ParseError& e) {
    cli::print_error(e.what());
    return 2;
  }
  return cli::report_errors([&] {
    for (const cli::Command& run : commands)
      if (const int rc = run(); rc >= 0) return rc;
    return 2;
  });
}
