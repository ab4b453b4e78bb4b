// The Renderer (renderer.h): its context, GL functions and font, and a frame's steps — the
// scene batched (scene_batch.h), the background, the runs drawn (gl_pipeline.h) into the
// frame target and read back (frame_target.h), straight alpha again, then the labels.
#include "fingergait/render/renderer.h"

#include <algorithm>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/render/gl_context.h"
#include "frame_target.h"
#include "gl_functions.h"
#include "gl_pipeline.h"
#include "scene_batch.h"
#include "text.h"

namespace fingergait::render {

namespace {

// The options, once their image size is checked: 1 … GlContext::kMaxSide on each side.
const RendererOptions& checked_size(const RendererOptions& o) {
  constexpr int kMaxSide = GlContext::kMaxSide;
  if (o.width < 1 || o.height < 1 || o.width > kMaxSide || o.height > kMaxSide) {
    throw std::invalid_argument("Renderer: size " + std::to_string(o.width) + "x" +
                                std::to_string(o.height) + " outside 1.." +
                                std::to_string(kMaxSide));
  }
  return o;
}

}  // namespace

struct Renderer::Impl {
  RendererOptions options;
  GlContext gl;
  internal::GlFunctions fns;
  internal::TextRasterizer text;
  // Made once the context is current and its functions bound (the constructor's body).
  std::optional<internal::FrameTarget> target;
  std::optional<internal::GlPipeline> pipeline;
  internal::SceneBatch batch;                // reused every frame
  int resolve_first = 0, resolve_count = 0;  // the resolve's quads in the uploaded vertices

  explicit Impl(const RendererOptions& o)
      : options(checked_size(o)),
        gl(1, 1, o.backend),  // drawn into framebuffer objects only (the frame target)
        fns(internal::load_gl_functions(gl)),
        text(o.font_path) {
    gl.make_current();
    internal::bind_gl_functions(fns);
    target.emplace(options.width, options.height, options.samples);
    pipeline.emplace(options.width, options.height, target->multisampled() ? options.samples : 1);
  }

  void draw_runs();
  void draw_multisampled(ImageRgba8& image);
  void draw_single_sampled(ImageRgba8& image);
};

// The batch's triangles uploaded and drawn, one draw call per run (a handful for a frame),
// into the bound draw framebuffer; its depth buffer made first if a run needs it.
void Renderer::Impl::draw_runs() {
  const auto shapes = static_cast<int>(batch.vertices.size());
  if (target->multisampled())
    internal::GlPipeline::append_resolve_quads(batch.rects, batch.vertices);
  pipeline->upload(batch.vertices);
  resolve_first = shapes;
  resolve_count = static_cast<int>(batch.vertices.size()) - shapes;
  const auto needs_depth = [](const internal::Run& r) { return r.depth && r.count > 0; };
  if (std::any_of(batch.runs.begin(), batch.runs.end(), needs_depth)) target->ensure_depth();
  pipeline->draw(batch.runs);
}

// Multisampled: the shapes are drawn, and only the touched tiles resolved and read back;
// the rest of the image is the background, filled on the CPU.
void Renderer::Impl::draw_multisampled(ImageRgba8& image) {
  target->fill_background(image);
  if (batch.vertices.empty() || batch.rects.empty()) return;  // every triangle is off the image
  target->begin_draw();
  draw_runs();
  target->begin_resolve();
  pipeline->resolve(resolve_first, resolve_count);
  target->read_tiles(batch.rects, image);
}

// Single-sampled: the whole image is cleared, drawn and read back.
void Renderer::Impl::draw_single_sampled(ImageRgba8& image) {
  target->begin_draw();
  if (!batch.vertices.empty() && !batch.rects.empty()) draw_runs();
  target->read_all(image);
}

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>(options)) {}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

int Renderer::width() const { return impl_->options.width; }

int Renderer::height() const { return impl_->options.height; }

double Renderer::label_width(const std::string& text, double size) {
  return impl_->text.advance(text, size);
}

ImageRgba8 Renderer::draw(const Scene& scene) {
  ImageRgba8 image;
  draw(scene, image);
  return image;
}

void Renderer::draw(const Scene& scene, ImageRgba8& image) {
  Impl& s = *impl_;
  const int w = s.options.width;
  const int h = s.options.height;
  const PixelMap map = pixel_map(scene.view, w, h);
  if (!internal::finite(scene.background)) {
    throw std::invalid_argument("Renderer::draw: the background colour is not finite");
  }
  internal::batch_scene(scene, map, w, h, s.batch);
  if (!s.gl.is_current()) s.gl.make_current();
  internal::bind_gl_functions(s.fns);  // another Renderer on this thread may have bound its own

  // The premultiplied background as the clear colour.
  const Color bg = internal::clamped(scene.background);
  glClearColor(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);
  image.width = w;
  image.height = h;
  image.pixels.resize(4 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  if (s.target->multisampled()) {
    s.draw_multisampled(image);
  } else {
    s.draw_single_sampled(image);
  }

  // Straight alpha again where the background let some through.
  if (bg.a < 1.0f) internal::to_straight_alpha(image);

  // Labels last, in order.
  for (const Label* label : s.batch.labels) s.text.draw(*label, image);
}

}  // namespace fingergait::render
