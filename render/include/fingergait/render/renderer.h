// Drawing a Scene (scene.h) into an RGBA image offscreen, with OpenGL through OSMesa or EGL
// (RendererOptions::backend, gl_context.h).
//
// Shapes are tessellated into triangles and drawn into a multisampled framebuffer object
// (4 samples by default), resolved into a single-sample one (by a shader that gives
// glBlitFramebuffer's bytes) and read back, the touched tiles only; labels are rasterised with
// FreeType (DejaVu Sans from Debian's fonts-dejavu-core) and blended into the image. No display is
// needed. One Renderer owns one GL context and is used by one thread at a time; make one per thread
// to draw in parallel.
//
// Tessellation, in pixels. A FilledPolygon that is convex is split by recursive bisection
// into well-shaped triangles; any other is a fan from its first vertex (the contract:
// star-shaped about it). Outlines and Polylines are quads of the given width with butt
// ends, mitred where a joint turns so little that the miter passes the round join by at
// most 0.05 px, else joined by a round wedge. A Disk is a polygon with at least 24 sides
// whose sagitta is at most 0.05 px and whose area is exactly π r²; its outline is a closed
// stroke along it. Colours are clamped to [0, 1].
//
// Blending. Colours are straight alpha; the shader premultiplies them and blends "over"
// (glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA), equal in colour to SRC_ALPHA /
// ONE_MINUS_SRC_ALPHA and right in alpha too), and the image is turned back into straight
// alpha when the background is not opaque. Opaque shapes are drawn without blending.
//
// Speed. llvmpipe's multisample resolve costs about 6 ns a pixel, so only the 32 x 32
// tiles that some triangle's bounding box touches are resolved; the rest keep the
// background. A Fig. 8 frame (960 x 720, ~30 items) takes about 4 ms on one core with
// LP_NUM_THREADS=0; llvmpipe's own rasteriser threads (its default, one per core) cost more
// CPU than they save when frames are drawn in parallel.
//
// Determinism: the same scene gives the same bytes, on any Renderer of the same options.
#pragma once

#include <memory>
#include <string>

#include "fingergait/render/gl_context.h"
#include "fingergait/render/image.h"
#include "fingergait/render/scene.h"

namespace fingergait::render {

struct RendererOptions {
  int width = 960;
  int height = 720;
  int samples = 4;  // MSAA samples; 1 turns antialiasing off
  std::string font_path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";  // for labels
  // OSMesa or EGL surfaceless (gl_context.h); automatic: OSMesa when it works, else EGL.
  // Both give the same pixels for the same scene.
  GlBackend backend = GlBackend::automatic;
};

class Renderer {
 public:
  // Makes the context, the framebuffers, the shader and the vertex buffer, and loads the
  // font. Throws std::invalid_argument for a size outside 1..16384 or samples outside
  // 1..GL_MAX_SAMPLES, std::runtime_error when OSMesa/EGL, GL or FreeType fails (a missing
  // font included).
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  // The scene as an RGBA8 image, top row first, straight alpha. Shapes are drawn in order,
  // each blended once per pixel sample (a translucent polyline does not darken where its
  // segments overlap); labels are blended afterwards, in order, over every shape. Makes the
  // context current on this thread. Throws std::invalid_argument for a non-finite number,
  // a negative width or radius, or a bad view, std::runtime_error naming the GL call that
  // failed.
  ImageRgba8 draw(const Scene& scene);
  // The same into `image`, whose pixel buffer is reused (frame after frame, no allocation).
  void draw(const Scene& scene, ImageRgba8& image);

  // The advance width in pixels of text drawn as a Label of this size (no kerning), for
  // laying labels out; a glyph's ink may reach a pixel or two past either end.
  double label_width(const std::string& text, double size);

  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fingergait::render
