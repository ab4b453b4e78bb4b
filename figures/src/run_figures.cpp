#include "fingergait/figures/run_figures.h"

#include <chrono>
#include <future>
#include <string>

#include "fingergait/core/atlas.h"
#include "fingergait/core/error.h"
#include "fingergait/figures/cspace_figure.h"
#include "fingergait/figures/frame_scene.h"
#include "fingergait/record/compare.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/render/png_writer.h"
#include "fingergait/render/renderer.h"
#include "fingergait/render/renderer_thread.h"

namespace fingergait::figures {

using render::ImageRgba8;
using render::PngOptions;
using render::Renderer;
using render::RendererOptions;
using render::write_png;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

RunFiguresWritten write_run_figures(const sim::Scenario& scenario,
                                    const std::vector<sim::TrajectoryRow>& rows,
                                    const std::filesystem::path& dir, const RunFigures& figures,
                                    const FrameProgressFn& progress) {
  const sim::Model& model = scenario.model;
  // Rows whose slides are not the scenario's are refused before anything is drawn.
  for (const sim::TrajectoryRow& row : rows) row_slide(row, scenario.phases);
  RunFiguresWritten written;
  // The caller's renderer, when it made one, for the frames, the sheet and Fig. 7 (a GL
  // context costs more to set up than they cost to draw); else the frames and Fig. 7 make
  // their own, drawing at once on their own threads.
  render::RendererThread* renderer = figures.renderer;
  // Fig. 7 on a thread of its own while the frames are drawn (its drawing takes its turn on
  // the renderer).
  std::future<void> cspace;
  if (figures.cspace && model.fingers.size() == 3 && !rows.empty())
    cspace = std::async(std::launch::async, [&] {
      const auto t0 = std::chrono::steady_clock::now();
      // Over the atlas of the model's curve and μ at kCspaceAtlasRes (cspace_figure.h).
      AtlasRequest request;
      request.fingers = 3;
      request.res = kCspaceAtlasRes;
      const Atlas atlas = compute_atlas(*model.curve, model.mu, request);
      const CspaceFigure fig = cspace_figure(*model.curve, model.mu, atlas, rows);
      const bool fits = renderer != nullptr && renderer->width() == fig.figure.width &&
                        renderer->height() == fig.figure.height;
      const ImageRgba8 image =
          fits ? renderer->draw(fig.figure.scene)
               : Renderer(RendererOptions{fig.figure.width, fig.figure.height, 4})
                     .draw(fig.figure.scene);
      write_png(dir / "cspace.png", image, PngOptions{.compression_level = 1, .fast_filter = true});
      written.cspace = true;
      written.gait_jumps = fig.jumps.size();
      written.cspace_wall_s = seconds_since(t0);
    });
  if (figures.frames || figures.sheet) {
    const auto t0 = std::chrono::steady_clock::now();
    ExportOptions options;
    options.count = figures.count;
    options.width = figures.width;
    options.height = figures.height;
    options.frame_files = figures.frames;
    options.contact_sheet = figures.sheet;
    options.renderer = renderer;
    written.exported = export_frames(model, rows, scenario.phases, dir, options, progress);
    written.export_wall_s = seconds_since(t0);
  }
  if (cspace.valid()) cspace.get();
  return written;
}

}  // namespace fingergait::figures
