// The subcommands of the fingergait program. Each add_* registers its options on the
// application and returns the function that runs it once the command line is parsed.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace fingergait::sim {
struct Model;
struct TrajectoryRow;
}  // namespace fingergait::sim

namespace fingergait::cli {

using Command = std::function<int()>;

Command add_fc_command(CLI::App& app);
Command add_atlas_command(CLI::App& app);
Command add_run_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_render_command(CLI::App& app);

// The frame export shared by run and render (render_command.cpp).
struct FrameSize {
  int width = 960;
  int height = 720;
};
// "WxH", each side 1 … 8192; anything else is an InputError naming --size.
FrameSize parse_frame_size(const std::string& text);
// Writes DIR/frames/frame_0001.png … and DIR/contact_sheet.png with a progress bar on
// standard error, and prints one line saying so, naming SHOWN (the output directory the
// files will be moved to) for DIR (where they are staged, output_dir.h).
void write_frames(const sim::Model& model, const std::vector<sim::TrajectoryRow>& rows,
                  const std::string& dir, const std::string& shown, int count,
                  const FrameSize& size);

}  // namespace fingergait::cli
