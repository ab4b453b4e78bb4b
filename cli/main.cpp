// The fingergait command-line program. Bad input of any kind ends with one line on
// standard error and exit code 2.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "commands.h"
#include "fingergait/core/error.h"

int main(int argc, char** argv) {
  namespace cli = fingergait::cli;
  CLI::App app{"fingergait: force closure, rolling manipulation and finger gaits of planar objects"};
  app.require_subcommand(1);
  const cli::Command commands[] = {cli::add_fc_command(app), cli::add_atlas_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::fputs(app.help("", CLI::AppFormatMode::All).c_str(), stdout);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "fingergait: %s\n", e.what());
    return 2;
  }
  try {
    for (const cli::Command& run : commands)
      if (const int rc = run(); rc >= 0) return rc;
  } catch (const fingergait::InputError& e) {
    std::fprintf(stderr, "fingergait: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fingergait: internal error: %s\n", e.what());
    return 1;
  }
  return 2;
}
