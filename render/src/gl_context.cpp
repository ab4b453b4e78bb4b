#include "fingergait/render/gl_context.h"

#include <GL/osmesa.h>
// osmesa.h includes <GL/gl.h>.

#include <cstring>
#include <stdexcept>
#include <string>

namespace fingergait {

namespace {

constexpr int kMaxSize = 16384;

// OSMesaDestroyContext, unbinding the context first if it is current on this thread.
struct ContextFree {
  void operator()(osmesa_context* ctx) const {
    if (OSMesaGetCurrentContext() == ctx) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};

std::string gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s != nullptr ? std::string(s) : std::string();
}

}  // namespace

// The buffer is declared before the context so that it outlives it.
struct GlContext::Impl {
  int width = 0;
  int height = 0;
  bool core = false;
  std::unique_ptr<unsigned char[]> buffer;
  std::unique_ptr<osmesa_context, ContextFree> ctx;
};

GlContext::GlContext(int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize) {
    throw std::invalid_argument("GlContext: size " + std::to_string(width) + "x" +
                                std::to_string(height) + " outside 1.." +
                                std::to_string(kMaxSize));
  }
  impl_->width = width;
  impl_->height = height;
  impl_->buffer = std::make_unique<unsigned char[]>(4 * static_cast<std::size_t>(width) *
                                                    static_cast<std::size_t>(height));

  // A core profile 3.3 or newer first, a compatibility context otherwise.
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  impl_->core = ctx != nullptr;
  if (ctx == nullptr) ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (ctx == nullptr) {
    throw std::runtime_error("GlContext: OSMesaCreateContextAttribs and "
                             "OSMesaCreateContextExt returned NULL");
  }
  impl_->ctx.reset(ctx);
}

GlContext::~GlContext() = default;
GlContext::GlContext(GlContext&&) noexcept = default;
GlContext& GlContext::operator=(GlContext&&) noexcept = default;

void GlContext::make_current() {
  if (!OSMesaMakeCurrent(impl_->ctx.get(), impl_->buffer.get(), GL_UNSIGNED_BYTE, impl_->width,
                         impl_->height)) {
    throw std::runtime_error("GlContext: OSMesaMakeCurrent failed");
  }
}

bool GlContext::is_current() const {
  return impl_ && impl_->ctx && OSMesaGetCurrentContext() == impl_->ctx.get();
}

int GlContext::width() const { return impl_->width; }

int GlContext::height() const { return impl_->height; }

bool GlContext::is_core_profile() const { return impl_->core; }

std::string GlContext::renderer() const {
  if (!is_current()) throw std::logic_error("GlContext::renderer: context not current");
  return gl_string(GL_RENDERER);
}

std::string GlContext::version() const {
  if (!is_current()) throw std::logic_error("GlContext::version: context not current");
  return gl_string(GL_VERSION);
}

ImageRgba8 GlContext::read_pixels() const {
  if (!is_current()) throw std::logic_error("GlContext::read_pixels: context not current");
  const int w = impl_->width;
  const int h = impl_->height;
  const std::size_t row = 4 * static_cast<std::size_t>(w);

  // Read GL's bottom-up rows.
  std::vector<std::uint8_t> bottom_up(row * static_cast<std::size_t>(h));
  glFinish();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  if (const GLenum err = glGetError(); err != GL_NO_ERROR) {
    throw std::runtime_error("GlContext::read_pixels: glReadPixels failed with GL error " +
                             std::to_string(err));
  }

  // Flip to top row first.
  ImageRgba8 image{w, h, std::vector<std::uint8_t>(bottom_up.size())};
  for (int y = 0; y < h; ++y) {
    std::memcpy(image.pixels.data() + row * static_cast<std::size_t>(y),
                bottom_up.data() + row * static_cast<std::size_t>(h - 1 - y), row);
  }
  return image;
}

}  // namespace fingergait
