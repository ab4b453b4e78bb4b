// The renderer's framebuffers, their depth buffer and the read-back (frame_target.h).
#include "frame_target.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>

#include "fingergait/core/error.h"

namespace fingergait::render::internal {

FrameTarget::FrameTarget(int width, int height, int samples)
    : width_(width), height_(height), samples_(samples) {
  const int w = width_;
  const int h = height_;

  // The sample count: 1 (no multisampling) up to what the implementation offers.
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  check_gl("glGetIntegerv(GL_MAX_SAMPLES)");
  if (samples_ < 1 || samples_ > max_samples) {
    throw std::invalid_argument("Renderer: samples = " + std::to_string(samples_) + " outside 1.." +
                                std::to_string(max_samples));
  }
  multisampled_ = samples_ > 1;

  // The single-sample framebuffer that is read back (and drawn into when samples = 1).
  glGenFramebuffers(1, &resolve_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  glGenRenderbuffers(1, &resolve_colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, resolve_colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_colour_);
  check_gl("glRenderbufferStorage (resolve framebuffer)");
  check_framebuffer("resolve");
  FINGERGAIT_DEMAND(resolve_fbo_ != 0 && resolve_colour_ != 0);

  // The multisampled framebuffer the shapes are drawn into.
  if (multisampled_) {
    // A texture rather than a renderbuffer, so that the resolve's shader can fetch its
    // samples (GlPipeline::resolve); it stays bound to texture unit 0.
    glGenFramebuffers(1, &msaa_fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    glGenTextures(1, &msaa_colour_);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, msaa_colour_);
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples_, GL_RGBA8, w, h, GL_TRUE);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE,
                           msaa_colour_, 0);
    check_gl("glTexImage2DMultisample");
    check_framebuffer("multisampled");
    FINGERGAIT_DEMAND(msaa_fbo_ != 0 && msaa_colour_ != 0);
  }
}

void FrameTarget::ensure_depth() {
  if (depth_ != 0) return;
  const int w = width_;
  const int h = height_;
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled_ ? msaa_fbo_ : resolve_fbo_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  if (multisampled_) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, w, h);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  }
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  check_gl("glRenderbufferStorage (depth)");
  check_framebuffer(multisampled_ ? "multisampled" : "resolve");
  FINGERGAIT_DEMAND(depth_ != 0);
  glClear(GL_DEPTH_BUFFER_BIT);
  check_gl("glClear (depth)");
}

// The bytes glClear leaves in the read-back buffer for the current clear colour (GL's own
// float-to-unorm conversion), so that the image can be filled with the background on the
// CPU: the whole buffer cleared and one pixel read, once per colour (a scissored clear
// would cost llvmpipe a shader compilation).
std::uint32_t FrameTarget::background_pixel() {
  GLfloat c[4] = {};
  glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
  if (probed_ && std::equal(c, c + 4, probed_colour_)) return probed_pixel_;
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  glClear(GL_COLOR_BUFFER_BIT);
  std::uint8_t px[4] = {};
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  check_gl("glReadPixels (the background)");
  std::copy(c, c + 4, probed_colour_);
  std::memcpy(&probed_pixel_, px, sizeof px);
  probed_ = true;
  return probed_pixel_;
}

void FrameTarget::fill_background(ImageRgba8& image) {
  FINGERGAIT_DEMAND(fits(image));
  const std::uint32_t bg = background_pixel();
  auto* p = reinterpret_cast<std::uint32_t*>(image.pixels.data());
  std::fill(p, p + image.pixels.size() / 4, bg);
}

void FrameTarget::begin_draw() {
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled_ ? msaa_fbo_ : resolve_fbo_);
  glClear(GL_COLOR_BUFFER_BIT);
  check_gl("glClear");
}

void FrameTarget::begin_resolve() {
  FINGERGAIT_DEMAND(multisampled_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
}

// GL's row 0 is the image's top row (see the vertex shader, gl_pipeline.cpp), so the rows
// need no flip.
void FrameTarget::read_tiles(const std::vector<Rect>& rects, ImageRgba8& image) {
  FINGERGAIT_DEMAND(multisampled_ && fits(image));
  const int w = width_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, w);
  for (const Rect& r : rects) {
    FINGERGAIT_DEMAND(r.x0 >= 0 && r.x0 <= r.x1 && r.x1 <= w && r.y0 >= 0 && r.y0 <= r.y1 &&
                      r.y1 <= height_);
    std::uint8_t* first = image.pixels.data() + 4 * (static_cast<std::size_t>(r.y0) * w + r.x0);
    glReadPixels(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, GL_RGBA, GL_UNSIGNED_BYTE, first);
  }
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  check_gl("glReadPixels");
}

void FrameTarget::read_all(ImageRgba8& image) {
  FINGERGAIT_DEMAND(fits(image));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
  check_gl("glReadPixels");
}

bool FrameTarget::fits(const ImageRgba8& image) const {
  return image.width == width_ && image.height == height_ &&
         image.pixels.size() ==
             4 * static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
}

void to_straight_alpha(ImageRgba8& image) {
  for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
    std::uint8_t* p = image.pixels.data() + i;
    if (p[3] == 0 || p[3] == 255) continue;
    for (int c = 0; c < 3; ++c) {
      p[c] = static_cast<std::uint8_t>(std::min(255, (p[c] * 255 + p[3] / 2) / p[3]));
    }
  }
}

}  // namespace fingergait::render::internal
