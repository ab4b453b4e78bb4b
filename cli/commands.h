// The subcommands of the fingergait program. Each add_* registers its options on the
// application and returns the function that runs it once the command line is parsed.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace fingergait::sim {
struct Model;
struct Scenario;
struct TrajectoryRow;
}  // namespace fingergait::sim

namespace fingergait::figures {
struct RunFigures;
}  // namespace fingergait::figures

namespace fingergait::cli {

using Command = std::function<int()>;

Command add_fc_command(CLI::App& app);
Command add_atlas_command(CLI::App& app);
Command add_run_command(CLI::App& app);
Command add_compare_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_plan_command(CLI::App& app);
Command add_export_command(CLI::App& app);
Command add_sweep_command(CLI::App& app);
Command add_view_command(CLI::App& app);

// The view page of the run in DIR (figures/view_page.h: write_view) written to OUT, and one
// line on standard output naming SHOWN for OUT (view_command.cpp).
void write_view_page(const std::string& dir, const std::string& out, const std::string& shown);

// --mujoco OUT of export, run and plan: model.xml and ctrl.csv of the rows
// (mjcf/mujoco_export.h) into `staging` (OUT's staging directory, output_dir.h), and one
// line on standard output naming `shown` (OUT).
void write_mujoco_export(const sim::Scenario& scenario, const std::vector<sim::TrajectoryRow>& rows,
                         const std::string& staging, const std::string& shown);

// The frame export shared by run and render (render_command.cpp).
struct FrameSize {
  int width = 960;
  int height = 720;
};
// "WxH", each side 1 … 8192; anything else is an InputError naming --size.
FrameSize parse_frame_size(const std::string& text);
// Draws the figures of a run into DIR (figures/run_figures.h: frames, contact sheet and
// cspace.png, those `figures` asks for) with a progress bar on standard error, and prints
// one line for the frames and the sheet and one for cspace.png, naming SHOWN (the output
// directory the files will be moved to) for DIR (where they are staged, output_dir.h). The
// scenario's phases mark the sliding finger of its slide rows.
void write_figures(const sim::Scenario& scenario, const std::vector<sim::TrajectoryRow>& rows,
                   const std::string& dir, const std::string& shown,
                   const figures::RunFigures& figures);

// What `run` writes besides trajectory.csv and summary.json.
struct RunOutputs {
  bool frames = true;  // frames, contact_sheet.png and cspace.png
  bool video = false;  // motion.mp4 and motion.gif
  bool view = true;    // view.html (figures/view_page.h), from the run directory's files
  FrameSize size;
  // --mujoco OUT: the export's staging directory and OUT (empty: no export).
  std::string mujoco_staging, mujoco_shown;
};
// What `run` then says: its exit code (0, 3 or 130) and the one line for standard error
// (empty for 0), to print once the outputs are committed.
struct RunWritten {
  int exit_code = 0;
  std::string line;
};
// Simulates `scenario` exactly as `fingergait run` does (SIGINT and SIGTERM end it at the
// next step, interrupt.h) and writes its outputs into `staging` (output_dir.h), printing
// the run's summary on standard output with `label` for the scenario and `shown` for the
// output directory. t0: when the command started (summary.json's wall_s).
RunWritten run_into(const sim::Scenario& scenario, const std::string& label,
                    const std::string& staging, const std::string& shown, const RunOutputs& outputs,
                    std::chrono::steady_clock::time_point t0);

}  // namespace fingergait::cli
