// Frame sequences of a run, like the paper's Fig. 8: the states at fixed times, their
// images DIR/frames/frame_0001.png … and the contact sheet DIR/contact_sheet.png.
//
// Times. Frame k (k = 0 … count − 1, numbered k + 1 in files and labels) shows the run at
//   t_k = t_first + (t_last − t_first) · k / (count − 1)
// (t_0 = t_first, t_{count−1} = t_last exactly; count = 1 shows t_first alone), so the frames
// do not depend on where the integrator happened to step. The state at t_k is interpolated
// between row i, the last row with t_i ≤ t_k, and row i + 1: with w = (t_k − t_i)/(t_{i+1} − t_i),
//   x, y, θ       ← (1 − w) · row_i + w · row_{i+1}
//   q_ij          ← q_ij(row_i) + w · wrap(q_ij(row_{i+1}) − q_ij(row_i)), wrap to (−π, π]
//   u_i           ← the same with the difference wrapped, when contact i is in touch in both
//                   rows (and wrapped back to [0, 2π)); otherwise row i's u
//   v_t,i (slip)  ← (1 − w) · row_i + w · row_{i+1} when both rows are of the same slide
//                   phase (so the same finger slides in both); otherwise row i's
//   contacts, fc, modes, phase, kind, epsilon, clearance, residual, holding_force ← row i's
// The first and the last frame are the first and the last row, unchanged.
//
// Export. One Renderer (offscreen OpenGL, render/renderer.h), on the calling thread, draws
// frame_scene() of each state in the one view fit_view() of the whole run, a slide row with its
// slide (row_slide) when the scenario's phases are given; the other threads encode and write the
// frames as they come (a GL context costs more to set up than the frames cost to draw, so one is
// made). Each frame's pixels depend on its state alone, so the files are byte-identical whatever
// the number of threads. The contact sheet puts the frames, downscaled by an
// integer factor with a box filter, in a grid (8 columns up to 64 frames, ⌈√count⌉ beyond)
// with each frame's number in a caption strip under it; the renderer draws the caption
// numbers after the frames, and the sheet is put together on the CPU. Every PNG is written
// atomically (render/png_writer.h) at a low zlib level: lossless, and fast to encode.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

#include "fingergait/render/image.h"
#include "fingergait/render/renderer.h"
#include "fingergait/render/renderer_thread.h"
#include "fingergait/sim/model.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/trajectory.h"

namespace fingergait::figures {

struct FrameState {
  int frame = 1;           // its number, from 1
  sim::TrajectoryRow row;  // the interpolated state; row.t = t_k
};

// The states of `count` frames at the fixed times above. Throws InputError for count < 1,
// no rows, or row times that are not finite or decrease.
std::vector<FrameState> frame_states(const std::vector<sim::TrajectoryRow>& rows, int count);

// The progress of the export, fraction in [0, 1] (as core/atlas.h's ProgressFn). Called
// under a lock from the export's threads, with increasing fractions, 1 at the end.
using FrameProgressFn = std::function<void(double fraction)>;

struct ExportOptions {
  int count = 40;   // frames, 1 … 10000
  int width = 960;  // frame size in pixels, 1 … kMaxFrameSide
  int height = 720;
  int threads = 0;    // threads in all (one draws, the rest encode); 0: hardware_concurrency()
  int png_level = 1;  // zlib level of every PNG
  bool contact_sheet = true;
  bool frame_files = true;  // write DIR/frames/; false: the frames are drawn for the sheet only
  // Draw with this renderer, set up beforehand (renderer_thread.h), when it is of the frames'
  // size; else one is made here. Not owned.
  render::RendererThread* renderer = nullptr;
};

inline constexpr int kMaxFrameSide = 8192;

struct ExportResult {
  int frames = 0;
  int threads = 0;                      // threads actually used
  std::filesystem::path frames_dir;     // DIR/frames (empty when not written)
  std::filesystem::path contact_sheet;  // DIR/contact_sheet.png (empty when not written)
  int sheet_width = 0, sheet_height = 0;
};

// Writes DIR/frames/frame_0001.png … frame_NNNN.png (four digits, more beyond 9999) and
// DIR/contact_sheet.png, each unless switched off (frame_files, contact_sheet; not both);
// frame files of an earlier export numbered beyond count are removed. DIR must exist;
// DIR/frames is created when the frames are written. Throws InputError for bad options or
// rows (as frame_states), PngError for a file that cannot be written.
//
// `phases` are the phases of the scenario that produced the rows: each slide row is drawn
// with its slide, the sliding finger marked (frame_scene.h, step 5) and named in the label
// and the sheet's caption; InputError when a slide row's phase is not a slide of `phases`
// (row_slide), checked for every row before anything is drawn. Without `phases` a slide
// row is drawn as any other row.
ExportResult export_frames(const sim::Model& model, const std::vector<sim::TrajectoryRow>& rows,
                           const std::vector<sim::Phase>& phases, const std::filesystem::path& dir,
                           const ExportOptions& options = {}, const FrameProgressFn& progress = {});
ExportResult export_frames(const sim::Model& model, const std::vector<sim::TrajectoryRow>& rows,
                           const std::filesystem::path& dir, const ExportOptions& options = {},
                           const FrameProgressFn& progress = {});

// The grid of the contact sheet for `count` frames of frame_width × frame_height: the
// downscaling factor makes each thumbnail about 240 pixels wide (larger when the sheet
// would exceed kMaxFrameSide on a side), each cell a thumbnail, a caption strip under it
// and a gap.
struct SheetLayout {
  int count = 0;
  int columns = 0, rows = 0;
  int factor = 1;  // the box filter's factor
  int thumb_width = 0, thumb_height = 0;
  int caption = 0;            // caption strip height
  int gap = 0;                // between cells and at the sheet's edges
  int width = 0, height = 0;  // of the sheet
  // The top-left pixel of cell k (0-based), row-major.
  int cell_x(int k) const { return gap + (k % columns) * (thumb_width + gap); }
  int cell_y(int k) const { return gap + (k / columns) * (thumb_height + caption + gap); }
};
SheetLayout sheet_layout(int frame_width, int frame_height, int count);

// The contact sheet: white, each thumbnail (thumbs[k] of layout.thumb_width ×
// layout.thumb_height, from box_downscale) in cell k with a thin grey frame, and under it,
// centred in its caption strip, captions[k] (as large as the strip allows, up to 0.6 of its
// height) or, without captions, the number k + 1. The captions are drawn with `renderer` (of
// any size that holds at least one caption strip: several to a drawing, then cut out), the
// rest on the CPU. export_frames captions each frame with sheet_caption_text.
render::ImageRgba8 contact_sheet(const SheetLayout& layout,
                                 const std::vector<render::ImageRgba8>& thumbs,
                                 render::Renderer& renderer,
                                 const std::vector<std::string>& captions = {});

// A frame's caption on the contact sheet, legible where the frame's own label is shrunk
// with the thumbnail: "7   t 1.627   roll   FC 12 23" (number, time, phase kind, force
// closure and its modes); with `slide` given, the kind is followed by the sliding finger
// (from 1): "12   t 1.750   slide 1   FC 23".
std::string sheet_caption_text(const sim::TrajectoryRow& row, int frame,
                               const sim::SlidePhase* slide = nullptr);

// An image downscaled by an integer factor ≥ 1: each output pixel the mean of a
// factor × factor block (rounded to nearest), a last partial row or column dropped.
render::ImageRgba8 box_downscale(const render::ImageRgba8& image, int factor);

}  // namespace fingergait::figures
