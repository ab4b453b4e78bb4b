// The subcommands of the fingergait program. Each add_* registers its options on the
// application and returns the function that runs it once the command line is parsed.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace fingergait::cli {

using Command = std::function<int()>;

Command add_fc_command(CLI::App& app);
Command add_atlas_command(CLI::App& app);
Command add_run_command(CLI::App& app);
Command add_compare_command(CLI::App& app);

}  // namespace fingergait::cli
