#include "fingergait/figures/frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>
#include <thread>

#include "fingergait/core/error.h"
#include "fingergait/figures/frame_scene.h"
#include "fingergait/render/png_writer.h"
#include "frame_encoders.h"

namespace fingergait::figures {

using render::ImageRgba8;
using render::Label;
using render::PngOptions;
using render::Renderer;
using render::RendererOptions;
using render::Scene;
using render::View;
using render::write_png;

namespace {

constexpr int kMaxFrames = 10000;
constexpr double kThumbWidth = 240.0;  // the contact sheet's target thumbnail width

// d wrapped to [−π, π].
double wrap_difference(double d) { return std::remainder(d, 2.0 * kPi); }

// The state between rows a and b at weight w ∈ [0, 1), as described in frames.h.
sim::TrajectoryRow interpolate(const sim::TrajectoryRow& a, const sim::TrajectoryRow& b, double t,
                               double w) {
  FINGERGAIT_DEMAND(w >= 0.0 && w <= 1.0 && a.t <= t && t <= b.t);
  sim::TrajectoryRow r = a;
  r.t = t;
  r.X_WO.p = a.X_WO.p + w * (b.X_WO.p - a.X_WO.p);
  r.X_WO.theta = a.X_WO.theta + w * (b.X_WO.theta - a.X_WO.theta);
  for (std::size_t i = 0; i < r.q.size() && i < b.q.size(); ++i)
    for (std::size_t j = 0; j < 3; ++j)
      r.q[i][j] = a.q[i][j] + w * wrap_difference(b.q[i][j] - a.q[i][j]);
  for (std::size_t i = 0; i < r.contacts.size() && i < b.contacts.size(); ++i) {
    if (!a.contacts[i].touching || !b.contacts[i].touching) continue;
    double u = a.contacts[i].u + w * wrap_difference(b.contacts[i].u - a.contacts[i].u);
    if (u < 0.0 || u >= kTwoPi) u = wrap_parameter(u);
    r.contacts[i].u = u;
  }
  if (a.kind == sim::PhaseKind::slide && b.kind == sim::PhaseKind::slide && a.phase == b.phase)
    for (std::size_t i = 0; i < r.slip.size() && i < b.slip.size(); ++i)
      r.slip[i] = (1.0 - w) * a.slip[i] + w * b.slip[i];
  return r;
}

std::string frame_name(int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", frame);
  return name;
}

// The number of a file named frame_<digits>.png, or −1.
long frame_number(const std::string& name) {
  constexpr std::string_view prefix = "frame_", suffix = ".png";
  if (name.size() <= prefix.size() + suffix.size() || !name.starts_with(prefix) ||
      !name.ends_with(suffix))
    return -1;
  const std::string digits =
      name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.size() > 9 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return -1;
  return std::stol(digits);
}

void check_options(const ExportOptions& o) {
  if (o.count < 1 || o.count > kMaxFrames)
    throw InputError("frames: the frame count must be 1 … " + std::to_string(kMaxFrames) +
                     ", got " + std::to_string(o.count));
  if (o.width < 1 || o.width > kMaxFrameSide || o.height < 1 || o.height > kMaxFrameSide)
    throw InputError("frames: the frame size must be 1 … " + std::to_string(kMaxFrameSide) +
                     " on each side, got " + std::to_string(o.width) + "x" +
                     std::to_string(o.height));
  if (o.threads < 0) throw InputError("frames: negative thread count");
  if (o.png_level < 0 || o.png_level > 9) throw InputError("frames: zlib level must be 0 … 9");
  if (!o.frame_files && !o.contact_sheet)
    throw InputError("frames: neither the frames nor the contact sheet asked for");
}

// Caption numbers drawn several to a drawing: the renderer's image is cut into boxes of
// thumb_width × caption, one number centred in each, filled row by row.
struct CaptionGrid {
  int per_row = 0, per_column = 0;
  int capacity = 0;  // numbers per drawing
  int batches = 0;   // drawings
};

CaptionGrid caption_grid(const SheetLayout& layout, int width, int height) {
  CaptionGrid g;
  g.per_row = width / layout.thumb_width;
  g.per_column = height / layout.caption;
  g.capacity = g.per_row * g.per_column;
  g.batches = g.capacity > 0 ? (layout.count + g.capacity - 1) / g.capacity : 0;
  return g;
}

// The top-left pixel of caption k's box in its drawing.
int caption_box_x(const SheetLayout& l, const CaptionGrid& g, int k) {
  return (k % g.capacity) % g.per_row * l.thumb_width;
}
int caption_box_y(const SheetLayout& l, const CaptionGrid& g, int k) {
  return (k % g.capacity) / g.per_row * l.caption;
}

// Drawing `batch` of the captions: black text on white (world units = pixels, y up), each
// centred in its box: texts[k], or the number k + 1 when there are no texts.
Scene caption_scene(const SheetLayout& l, const CaptionGrid& g, int batch,
                    const std::vector<std::string>& texts) {
  Scene scene;
  const int w = g.per_row * l.thumb_width, h = g.per_column * l.caption;
  scene.view = View{0.0, static_cast<double>(w), 0.0, static_cast<double>(h)};
  scene.background = kBackground;
  for (int k = batch * g.capacity; k < std::min(l.count, (batch + 1) * g.capacity); ++k) {
    const bool numbered = texts.empty();
    const std::string text = numbered ? std::to_string(k + 1) : texts[static_cast<std::size_t>(k)];
    const double n = static_cast<double>(text.size());
    // DejaVu Sans digits advance 0.636 em and mixed text about 0.6 em; the digits' height is
    // about 0.73 em. A text is as large as its strip allows, up to 0.6 of its height.
    const double advance = numbered ? 0.636 : 0.6;
    const double size =
        numbered ? 0.72 * l.caption
                 : std::min(0.6 * l.caption, 0.96 * l.thumb_width / (advance * std::max(1.0, n)));
    scene.items.push_back(
        Label{.x = caption_box_x(l, g, k) + 0.5 * l.thumb_width - 0.5 * advance * size * n,
              .y = caption_box_y(l, g, k) + 0.5 * l.caption + 0.36 * size,
              .text = text,
              .size = size,
              .color = kText});
  }
  return scene;
}

// The sheet from the thumbnails and the caption drawings.
ImageRgba8 assemble_sheet(const SheetLayout& l, const CaptionGrid& g,
                          const std::vector<ImageRgba8>& thumbs,
                          const std::vector<ImageRgba8>& captions) {
  ImageRgba8 sheet{
      l.width, l.height,
      std::vector<std::uint8_t>(
          4 * static_cast<std::size_t>(l.width) * static_cast<std::size_t>(l.height), 255)};
  const auto row_of = [](ImageRgba8& im, int x, int y) {
    return im.pixels.data() +
           4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(im.width) +
                static_cast<std::size_t>(x));
  };
  const auto put = [&](int x, int y, const std::uint8_t* rgba) {
    if (x >= 0 && y >= 0 && x < sheet.width && y < sheet.height)
      std::copy_n(rgba, 4, row_of(sheet, x, y));
  };
  const std::uint8_t grey[4] = {150, 150, 150, 255};
  for (int k = 0; k < l.count; ++k) {
    const ImageRgba8& t = thumbs[static_cast<std::size_t>(k)];
    if (t.width != l.thumb_width || t.height != l.thumb_height)
      throw std::invalid_argument("contact_sheet: thumbnail " + std::to_string(k + 1) +
                                  " has the wrong size");
    // The thumbnail, with a one-pixel grey frame around it.
    const int x0 = l.cell_x(k), y0 = l.cell_y(k);
    for (int y = 0; y < t.height; ++y)
      std::copy_n(
          t.pixels.data() + 4 * static_cast<std::size_t>(y) * static_cast<std::size_t>(t.width),
          4 * static_cast<std::size_t>(t.width), row_of(sheet, x0, y0 + y));
    for (int x = x0 - 1; x <= x0 + t.width; ++x) {
      put(x, y0 - 1, grey);
      put(x, y0 + t.height, grey);
    }
    for (int y = y0; y < y0 + t.height; ++y) {
      put(x0 - 1, y, grey);
      put(x0 + t.width, y, grey);
    }
    // Its number, cut out of its caption drawing, in the strip under it.
    if (g.capacity == 0) continue;
    const ImageRgba8& c = captions[static_cast<std::size_t>(k / g.capacity)];
    const int cx = caption_box_x(l, g, k), cy = caption_box_y(l, g, k);
    for (int y = 0; y < l.caption; ++y)
      std::copy_n(c.pixels.data() +
                      4 * (static_cast<std::size_t>(cy + y) * static_cast<std::size_t>(c.width) +
                           static_cast<std::size_t>(cx)),
                  4 * static_cast<std::size_t>(l.thumb_width),
                  row_of(sheet, x0, y0 + t.height + 1 + y));
  }
  return sheet;
}

}  // namespace

std::string sheet_caption_text(const sim::TrajectoryRow& row, int frame,
                               const sim::SlidePhase* slide) {
  char head[96];
  std::snprintf(head, sizeof head, "%d   t %.3f   %s", frame, row.t,
                std::string(sim::to_string(row.kind)).c_str());
  std::string text = head;
  if (slide != nullptr) text += " " + std::to_string(slide->finger + 1);
  text += "   ";
  text += row.fc ? "FC" : "not FC";
  if (row.fc && !row.modes.empty()) text += " " + sim::modes_string(row.modes);
  return text;
}

std::vector<FrameState> frame_states(const std::vector<sim::TrajectoryRow>& rows, int count) {
  if (count < 1)
    throw InputError("frames: the frame count must be at least 1, got " + std::to_string(count));
  if (rows.empty()) throw InputError("frames: the trajectory has no rows");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!std::isfinite(rows[i].t))
      throw InputError("frames: row " + std::to_string(i + 1) + " has a non-finite time");
    if (i > 0 && rows[i].t < rows[i - 1].t)
      throw InputError("frames: row " + std::to_string(i + 1) + "'s time goes back");
  }
  const double t_first = rows.front().t;
  const double t_last = rows.back().t;

  std::vector<FrameState> states;
  states.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    FrameState s;
    s.frame = k + 1;
    // The first and the last instant are the first and the last row.
    if (k == 0) {
      s.row = rows.front();
    } else if (k == count - 1) {
      s.row = rows.back();
    } else {
      // Row i, the last at or before t_k, and row i + 1, the first after it.
      const double t = t_first + (t_last - t_first) * k / (count - 1);
      const auto after =
          std::upper_bound(rows.begin(), rows.end(), t,
                           [](double tk, const sim::TrajectoryRow& r) { return tk < r.t; });
      FINGERGAIT_DEMAND(after != rows.begin());  // t ≥ t_first, the first row's time
      const std::size_t i = static_cast<std::size_t>(after - rows.begin()) - 1;
      if (i + 1 >= rows.size()) {
        s.row = rows.back();
        s.row.t = t;
      } else {
        const double w = (t - rows[i].t) / (rows[i + 1].t - rows[i].t);
        s.row = interpolate(rows[i], rows[i + 1], t, w);
      }
    }
    states.push_back(std::move(s));
  }
  return states;
}

ImageRgba8 box_downscale(const ImageRgba8& image, int factor) {
  if (factor < 1) throw std::invalid_argument("box_downscale: factor < 1");
  const int w = image.width / factor, h = image.height / factor;
  const std::size_t src_row = 4 * static_cast<std::size_t>(image.width);
  const std::size_t dst_row = 4 * static_cast<std::size_t>(w);
  ImageRgba8 out{w, h, std::vector<std::uint8_t>(dst_row * static_cast<std::size_t>(h))};
  const std::uint32_t n = static_cast<std::uint32_t>(factor) * static_cast<std::uint32_t>(factor);
  std::vector<std::uint32_t> columns(4 * static_cast<std::size_t>(w) *
                                     static_cast<std::size_t>(factor));
  for (int y = 0; y < h; ++y) {
    // Sum the block's rows, channel by channel (a contiguous pass), then each run of
    // `factor` pixels of that sum, and round the mean.
    std::fill(columns.begin(), columns.end(), 0u);
    for (int dy = 0; dy < factor; ++dy) {
      const std::uint8_t* src =
          image.pixels.data() + static_cast<std::size_t>(y * factor + dy) * src_row;
      for (std::size_t i = 0; i < columns.size(); ++i) columns[i] += src[i];
    }
    std::uint8_t* dst = out.pixels.data() + static_cast<std::size_t>(y) * dst_row;
    for (std::size_t x = 0; x < static_cast<std::size_t>(w); ++x)
      for (std::size_t c = 0; c < 4; ++c) {
        std::uint32_t sum = 0;
        for (std::size_t dx = 0; dx < static_cast<std::size_t>(factor); ++dx)
          sum += columns[4 * (x * static_cast<std::size_t>(factor) + dx) + c];
        dst[4 * x + c] = static_cast<std::uint8_t>((sum + n / 2) / n);
      }
  }
  return out;
}

SheetLayout sheet_layout(int frame_width, int frame_height, int count) {
  if (frame_width < 1 || frame_height < 1 || count < 1)
    throw std::invalid_argument("sheet_layout: empty frames or no frames");
  SheetLayout l;
  l.count = count;
  l.columns = count <= 64 ? std::min(count, 8) : static_cast<int>(std::ceil(std::sqrt(count)));
  l.rows = (count + l.columns - 1) / l.columns;
  l.factor = std::max(1, static_cast<int>(std::lround(frame_width / kThumbWidth)));
  // Grow the factor until the sheet fits (or a thumbnail is down to a pixel).
  for (;;) {
    l.thumb_width = std::max(1, frame_width / l.factor);
    l.thumb_height = std::max(1, frame_height / l.factor);
    l.caption = std::max(12, static_cast<int>(std::lround(0.12 * l.thumb_height)));
    l.gap = std::max(3, l.thumb_width / 30);
    l.width = l.gap + l.columns * (l.thumb_width + l.gap);
    l.height = l.gap + l.rows * (l.thumb_height + l.caption + l.gap);
    if ((l.width <= kMaxFrameSide && l.height <= kMaxFrameSide) ||
        (frame_width / l.factor <= 1 && frame_height / l.factor <= 1))
      break;
    ++l.factor;
  }
  return l;
}

ImageRgba8 contact_sheet(const SheetLayout& layout, const std::vector<ImageRgba8>& thumbs,
                         Renderer& renderer, const std::vector<std::string>& captions) {
  if (!captions.empty() && static_cast<int>(captions.size()) != layout.count)
    throw std::invalid_argument("contact_sheet: " + std::to_string(captions.size()) +
                                " captions for " + std::to_string(layout.count) + " cells");
  if (static_cast<int>(thumbs.size()) != layout.count)
    throw std::invalid_argument("contact_sheet: " + std::to_string(thumbs.size()) +
                                " thumbnails for " + std::to_string(layout.count) + " cells");
  const CaptionGrid grid = caption_grid(layout, renderer.width(), renderer.height());
  std::vector<ImageRgba8> drawn;
  for (int b = 0; b < grid.batches; ++b)
    drawn.push_back(renderer.draw(caption_scene(layout, grid, b, captions)));
  return assemble_sheet(layout, grid, thumbs, drawn);
}

namespace {

// Each frame's slide (nullptr but in a slide row), every row checked against the phases.
std::vector<const sim::SlidePhase*> frame_slides(const std::vector<sim::TrajectoryRow>& rows,
                                                 const std::vector<FrameState>& states,
                                                 const std::vector<sim::Phase>* phases) {
  std::vector<const sim::SlidePhase*> slides(states.size(), nullptr);
  if (phases != nullptr) {
    for (const sim::TrajectoryRow& row : rows) row_slide(row, *phases);
    for (std::size_t k = 0; k < states.size(); ++k) slides[k] = row_slide(states[k].row, *phases);
  }
  return slides;
}

// What an export draws: each frame's state and slide, in one view at one pixel scale, and
// the contact sheet's layout, its caption grid and captions (empty without the sheet).
struct ExportJob {
  std::vector<FrameState> states;
  std::vector<const sim::SlidePhase*> slides;
  View view;
  double pixel_scale = 1.0;
  SheetLayout layout;
  CaptionGrid grid;
  std::vector<std::string> texts;
};

ExportJob export_job(const sim::Model& model, const std::vector<sim::TrajectoryRow>& rows,
                     const std::vector<sim::Phase>* phases, const ExportOptions& options) {
  ExportJob job;
  job.states = frame_states(rows, options.count);
  job.slides = frame_slides(rows, job.states, phases);
  job.view = fit_view(model, rows);
  job.pixel_scale = options.height / 720.0;
  job.layout = sheet_layout(options.width, options.height, options.count);
  if (options.contact_sheet) {
    job.grid = caption_grid(job.layout, options.width, options.height);
    for (std::size_t k = 0; k < job.states.size(); ++k)
      job.texts.push_back(
          sheet_caption_text(job.states[k].row, job.states[k].frame, job.slides[k]));
  }
  return job;
}

// DIR/frames, created.
std::filesystem::path frames_directory(const std::filesystem::path& dir) {
  const std::filesystem::path frames_dir = dir / "frames";
  std::error_code ec;
  std::filesystem::create_directories(frames_dir, ec);
  if (ec || !std::filesystem::is_directory(frames_dir))
    throw InputError("frames: cannot create directory '" + frames_dir.string() + "'");
  return frames_dir;
}

// Progress over `units` steps, each step reported (under a lock) when it is done.
class ExportProgress {
 public:
  ExportProgress(int units, const FrameProgressFn& progress) : units_(units), progress_(progress) {}
  void advance() {
    const std::lock_guard lock(mutex_);
    ++done_;
    if (progress_) progress_(static_cast<double>(done_) / units_);
  }

 private:
  int units_;
  int done_ = 0;
  const FrameProgressFn& progress_;
  std::mutex mutex_;
};

// Threads in all: as many as asked for, or one per hardware thread; at most one per frame.
int export_threads(const ExportOptions& options) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  return std::min(options.count, options.threads > 0 ? options.threads : static_cast<int>(hw));
}

// The frames' thumbnails and the caption drawings, the contact sheet's parts.
struct SheetParts {
  std::vector<ImageRgba8> thumbs;
  std::vector<ImageRgba8> captions;
};

// One renderer draws the frames and then the caption batches on this thread; the
// encoders write each frame into frames_dir and downscale it into a thumbnail
// (frame_encoders.h).
SheetParts draw_frames(const sim::Model& model, const ExportJob& job, const ExportOptions& options,
                       const std::filesystem::path& frames_dir, const PngOptions& png, int threads,
                       ExportProgress& progress) {
  SheetParts parts{std::vector<ImageRgba8>(options.contact_sheet ? job.states.size() : 0),
                   std::vector<ImageRgba8>(static_cast<std::size_t>(job.grid.batches))};
  internal::FrameEncoders encoders(
      threads - 1,
      [&](int k, const ImageRgba8& image) {
        if (options.frame_files) write_png(frames_dir / frame_name(k + 1), image, png);
        if (options.contact_sheet)
          parts.thumbs[static_cast<std::size_t>(k)] = box_downscale(image, job.layout.factor);
        progress.advance();
      },
      4 * static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height));
  render::RendererThread* shared = options.renderer;
  std::optional<Renderer> own;
  if (shared == nullptr || shared->width() != options.width || shared->height() != options.height)
    own.emplace(RendererOptions{.width = options.width, .height = options.height});
  const auto draw = [&](const Scene& scene, ImageRgba8& image) {
    own ? own->draw(scene, image) : shared->draw(scene, image);
  };
  for (int k = 0; k < options.count; ++k) {
    const FrameState& s = job.states[static_cast<std::size_t>(k)];
    ImageRgba8& image = encoders.acquire();
    draw(frame_scene(model, s.row, FrameLabel{.frame = s.frame, .pixel_scale = job.pixel_scale},
                     job.view, job.slides[static_cast<std::size_t>(k)]),
         image);
    encoders.submit(k, image);
  }
  for (int b = 0; b < job.grid.batches; ++b)
    draw(caption_scene(job.layout, job.grid, b, job.texts),
         parts.captions[static_cast<std::size_t>(b)]);
  encoders.finish();
  return parts;
}

// Frames of an earlier, longer export would otherwise stay behind.
void remove_frames_beyond(const std::filesystem::path& frames_dir, int count) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(frames_dir, ec)) {
    const long n = frame_number(entry.path().filename().string());
    if (n > count) std::filesystem::remove(entry.path(), ec);
  }
}

// export_frames, each slide row with its slide when `phases` is given.
ExportResult export_phased(const sim::Model& model, const std::vector<sim::TrajectoryRow>& rows,
                           const std::vector<sim::Phase>* phases, const std::filesystem::path& dir,
                           const ExportOptions& options, const FrameProgressFn& progress_fn) {
  check_options(options);
  const ExportJob job = export_job(model, rows, phases, options);
  ExportResult result;
  result.frames = options.count;
  if (options.frame_files) result.frames_dir = frames_directory(dir);

  // Progress over the frames and the sheet.
  ExportProgress progress(options.count + (options.contact_sheet ? 1 : 0), progress_fn);
  const PngOptions png{.compression_level = options.png_level, .fast_filter = true};
  result.threads = export_threads(options);
  const SheetParts parts =
      draw_frames(model, job, options, result.frames_dir, png, result.threads, progress);
  if (options.frame_files) remove_frames_beyond(result.frames_dir, options.count);

  // The contact sheet.
  if (options.contact_sheet) {
    const ImageRgba8 sheet = assemble_sheet(job.layout, job.grid, parts.thumbs, parts.captions);
    result.contact_sheet = dir / "contact_sheet.png";
    result.sheet_width = sheet.width;
    result.sheet_height = sheet.height;
    write_png(result.contact_sheet, sheet, png);
    progress.advance();
  }
  return result;
}

}  // namespace

ExportResult export_frames(const sim::Model& model, const std::vector<sim::TrajectoryRow>& rows,
                           const std::filesystem::path& dir, const ExportOptions& options,
                           const FrameProgressFn& progress) {
  return export_phased(model, rows, nullptr, dir, options, progress);
}

ExportResult export_frames(const sim::Model& model, const std::vector<sim::TrajectoryRow>& rows,
                           const std::vector<sim::Phase>& phases, const std::filesystem::path& dir,
                           const ExportOptions& options, const FrameProgressFn& progress) {
  return export_phased(model, rows, &phases, dir, options, progress);
}

}  // namespace fingergait::figures
