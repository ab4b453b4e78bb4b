// Where the renderer draws and reads back (private to fingergait::render): the multisampled
// framebuffer the shapes are drawn into, the single-sample one that is resolved into and
// read back (drawn into directly when samples = 1), their depth buffer, the background's
// bytes, and the read-back's return to straight alpha.
//
// GL objects belong to the context (no shared lists) and are freed with it.
#pragma once

#include <cstdint>
#include <vector>

#include "fingergait/render/image.h"
#include "gl_functions.h"
#include "tessellator.h"

namespace fingergait::render::internal {

class FrameTarget {
 public:
  // The framebuffers of a width x height image with `samples` samples, in the current
  // context. Throws std::invalid_argument for samples outside 1 .. GL_MAX_SAMPLES,
  // EnvironmentError for an incomplete framebuffer, std::runtime_error for a GL error.
  FrameTarget(int width, int height, int samples);

  bool multisampled() const { return multisampled_; }

  // The depth buffer of the framebuffer drawn into, made (and cleared) when a scene first
  // has a translucent stroke: a frame of opaque shapes never needs it, and llvmpipe's
  // first touch of a 960 x 720 x 4-sample buffer costs tens of milliseconds.
  void ensure_depth();

  // The whole image the background: the bytes glClear leaves for the current clear colour
  // (background_pixel).
  void fill_background(ImageRgba8& image);

  // Binds the framebuffer drawn into (multisampled or not) and clears its colour.
  void begin_draw();

  // Multisampled: binds the read-back buffer as the draw framebuffer, for the resolve's
  // quads (GlPipeline::resolve, which fetches the samples from texture unit 0, where the
  // multisampled colour stays bound).
  void begin_resolve();

  // Multisampled: the tiles `rects` (resolved) read into the image; the rest of the image
  // is left as it is (the background).
  void read_tiles(const std::vector<Rect>& rects, ImageRgba8& image);

  // Single-sampled: the whole image read back.
  void read_all(ImageRgba8& image);

 private:
  std::uint32_t background_pixel();
  // True when the image is this target's size, its pixel buffer allocated.
  bool fits(const ImageRgba8& image) const;

  int width_ = 0, height_ = 0, samples_ = 1;
  bool multisampled_ = false;
  GLuint msaa_fbo_ = 0, msaa_colour_ = 0;  // the colour: a multisampled texture
  GLuint resolve_fbo_ = 0, resolve_colour_ = 0;
  GLuint depth_ = 0;  // of the framebuffer drawn into (ensure_depth); 0 until needed

  // The last background read back (background_pixel): its clear colour and its bytes.
  bool probed_ = false;
  GLfloat probed_colour_[4] = {};
  std::uint32_t probed_pixel_ = 0;
};

// Premultiplied bytes back to straight alpha, C = round(255 C' / A) (at most 255), where a
// pixel is neither transparent nor opaque: for a background that is not opaque.
void to_straight_alpha(ImageRgba8& image);

}  // namespace fingergait::render::internal
