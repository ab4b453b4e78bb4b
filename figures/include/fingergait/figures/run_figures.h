// The figures of a run directory, as `fingergait run` and `fingergait render` draw them (and
// the Python package's Run.write and render): DIR/frames/frame_0001.png …, DIR/contact_sheet.png
// (frames.h: export_frames) and, for a hand of exactly three fingers, DIR/cspace.png (Fig. 7,
// cspace_figure.h, over the atlas at kCspaceAtlasRes), the last drawn on a thread of its own while
// the frames are exported. Every PNG is written atomically at zlib level 1 with the fast filter.
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

#include "fingergait/figures/frames.h"
#include "fingergait/sim/model.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/trajectory.h"

namespace fingergait::figures {

// Which figures to draw, and the frames' number and size.
struct RunFigures {
  int count = 40;  // frames, 1 … 10000
  int width = 960;
  int height = 720;
  bool frames = true;  // DIR/frames/
  bool sheet = true;   // DIR/contact_sheet.png
  bool cspace = true;  // DIR/cspace.png (three fingers only)
  // The renderer to draw them all with, set up beforehand beside other work (a command
  // starts it before it simulates: renderer_thread.h); null: made here. Not owned.
  render::RendererThread* renderer = nullptr;
};

struct RunFiguresWritten {
  ExportResult exported;  // frames and sheet; frames = 0 when neither was asked for
  double export_wall_s = 0.0;
  bool cspace = false;         // cspace.png written
  std::size_t gait_jumps = 0;  // the dashed jumps of Fig. 7
  double cspace_wall_s = 0.0;
};

// Draws into `dir` (which must exist) what `figures` asks for; `progress` is export_frames's.
// The scenario's model draws, its phases mark each slide row's sliding finger (export_frames
// with phases). Throws InputError for bad options or rows, or rows whose slides are not the
// scenario's (export_frames), PngError for a file that cannot be written, EnvironmentError when the
// medium or the GL context fails.
RunFiguresWritten write_run_figures(const sim::Scenario& scenario,
                                    const std::vector<sim::TrajectoryRow>& rows,
                                    const std::filesystem::path& dir, const RunFigures& figures,
                                    const FrameProgressFn& progress = {});

}  // namespace fingergait::figures
