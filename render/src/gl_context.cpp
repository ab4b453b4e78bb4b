#include "fingergait/render/gl_context.h"

#include "egl_extensions.h"
#include "osmesa_abi.h"

// glext.h adds the framebuffer-object types to osmesa_abi.h's <GL/gl.h>.
#include <GL/glext.h>
#define EGL_NO_X11
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "fingergait/core/error.h"

namespace fingergait::render {

namespace {

// ---- OSMesa, loaded at run time so that its absence leaves EGL usable -------------------

struct OsmesaLib {
  osmesa::CreateContextAttribsFn create_attribs = nullptr;
  osmesa::CreateContextExtFn create_ext = nullptr;
  osmesa::MakeCurrentFn make_current = nullptr;
  osmesa::GetCurrentContextFn get_current = nullptr;
  osmesa::DestroyContextFn destroy = nullptr;
  osmesa::GetProcAddressFn get_proc = nullptr;
  std::string error;  // why loading failed; empty when it worked
};

// libOSMesa's entry points, loaded once and never unloaded.
const OsmesaLib& osmesa_lib() {
  static const OsmesaLib lib = [] {
    OsmesaLib l;
    // FINGERGAIT_OSMESA_LIBRARY names another OSMesa build (or, in the tests, a missing one).
    const char* override_name = std::getenv("FINGERGAIT_OSMESA_LIBRARY");
    const std::string library = override_name != nullptr ? override_name : "libOSMesa.so.8";
    void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (handle == nullptr) {
      const char* e = dlerror();
      l.error = "dlopen(" + library + ") failed: " + (e != nullptr ? e : "?");
      return l;
    }
    const auto load = [&](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(handle, name));
      if (fn == nullptr && l.error.empty()) l.error = std::string("libOSMesa lacks ") + name;
    };
    load(l.create_attribs, "OSMesaCreateContextAttribs");
    load(l.create_ext, "OSMesaCreateContextExt");
    load(l.make_current, "OSMesaMakeCurrent");
    load(l.get_current, "OSMesaGetCurrentContext");
    load(l.destroy, "OSMesaDestroyContext");
    load(l.get_proc, "OSMesaGetProcAddress");
    return l;
  }();
  return lib;
}

// OSMesaDestroyContext, unbinding the context first if it is current on this thread.
struct OsmesaContextFree {
  void operator()(osmesa::Context* ctx) const {
    const OsmesaLib& lib = osmesa_lib();
    if (lib.get_current() == ctx) lib.make_current(nullptr, nullptr, 0, 0, 0);
    lib.destroy(ctx);
  }
};

// ---- EGL ---------------------------------------------------------------------------------

std::string egl_error(const char* call) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(eglGetError()));
  return std::string("GlContext: ") + call + " failed (EGL error " + code + ")";
}

using internal::has_extension;

// The surfaceless display, initialised; eglTerminate when the last holder lets go.
struct EglDisplay {
  EGLDisplay dpy = EGL_NO_DISPLAY;
  explicit EglDisplay(EGLDisplay d) : dpy(d) {}
  ~EglDisplay() { eglTerminate(dpy); }
  EglDisplay(const EglDisplay&) = delete;
  EglDisplay& operator=(const EglDisplay&) = delete;
};

// One display for the process: eglTerminate would end every context on it.
std::shared_ptr<EglDisplay> acquire_egl_display() {
  static std::mutex mutex;
  static std::weak_ptr<EglDisplay> shared;
  const std::lock_guard lock(mutex);
  if (auto d = shared.lock()) return d;

  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_platform_base") ||
      !has_extension(client, "EGL_MESA_platform_surfaceless")) {
    throw EnvironmentError(
        "GlContext: EGL offers no EGL_EXT_platform_base / EGL_MESA_platform_surfaceless");
  }
  const auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) {
    throw EnvironmentError("GlContext: eglGetProcAddress(eglGetPlatformDisplayEXT) is NULL");
  }
  const EGLDisplay dpy =
      get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (dpy == EGL_NO_DISPLAY) throw EnvironmentError(egl_error("eglGetPlatformDisplayEXT"));
  EGLint major = 0;
  EGLint minor = 0;
  if (eglInitialize(dpy, &major, &minor) != EGL_TRUE) {
    throw EnvironmentError(egl_error("eglInitialize"));
  }
  auto d = std::make_shared<EglDisplay>(dpy);
  shared = d;
  return d;
}

// ---- the GL functions this file calls, from the backend ------------------------------------

// GL 1.0 functions have no PFN types in glext.h: decltype of gl.h's prototypes.
struct GlFns {
  decltype(&::glGetString) GetString = nullptr;
  decltype(&::glGetError) GetError = nullptr;
  decltype(&::glFinish) Finish = nullptr;
  decltype(&::glPixelStorei) PixelStorei = nullptr;
  decltype(&::glReadPixels) ReadPixels = nullptr;
  PFNGLGENFRAMEBUFFERSPROC GenFramebuffers = nullptr;
  PFNGLBINDFRAMEBUFFERPROC BindFramebuffer = nullptr;
  PFNGLGENRENDERBUFFERSPROC GenRenderbuffers = nullptr;
  PFNGLBINDRENDERBUFFERPROC BindRenderbuffer = nullptr;
  PFNGLRENDERBUFFERSTORAGEPROC RenderbufferStorage = nullptr;
  PFNGLFRAMEBUFFERRENDERBUFFERPROC FramebufferRenderbuffer = nullptr;
  PFNGLCHECKFRAMEBUFFERSTATUSPROC CheckFramebufferStatus = nullptr;
};

}  // namespace

namespace {
// The GlContext last made current on this thread. OSMesa and Mesa's EGL share libglapi's
// current-context slot, so a backend's own "current context" query can still name a
// context after the other backend made one current; is_current asks this too.
thread_local const GlContext::Impl* tl_current = nullptr;
}  // namespace

namespace {
std::atomic<GlBackend> g_default_backend{GlBackend::automatic};
}  // namespace

void set_default_gl_backend(GlBackend backend) { g_default_backend.store(backend); }

GlBackend default_gl_backend() { return g_default_backend.load(); }

void preload_gl(GlBackend backend) noexcept {
  if (backend == GlBackend::automatic) backend = default_gl_backend();
  if (backend == GlBackend::egl) return;
  try {
    (void)osmesa_lib();  // its error, if any, is kept for create_osmesa
  } catch (...) {        // std::bad_alloc building the message
  }
}

const char* to_string(GlBackend backend) {
  switch (backend) {
    case GlBackend::osmesa:
      return "osmesa";
    case GlBackend::egl:
      return "egl";
    case GlBackend::automatic:
      break;
  }
  return "automatic";
}

std::optional<GlBackend> parse_gl_backend(std::string_view text) {
  if (text == "automatic") return GlBackend::automatic;
  if (text == "osmesa") return GlBackend::osmesa;
  if (text == "egl") return GlBackend::egl;
  return std::nullopt;
}

struct GlContext::Impl {
  GlBackend backend = GlBackend::osmesa;
  int width = 0;
  int height = 0;
  bool core = false;
  GlFns gl;

  // OSMesa: the buffer is declared before the context so that it outlives it.
  std::unique_ptr<unsigned char[]> buffer;
  std::unique_ptr<osmesa::Context, OsmesaContextFree> osmesa_ctx;

  // EGL: the display outlives the context (see ~Impl); the framebuffer object is made at
  // the first make_current and freed with the context.
  std::shared_ptr<EglDisplay> display;
  EGLContext egl = EGL_NO_CONTEXT;
  GLuint fbo = 0;
  GLuint colour = 0;
  GLuint depth_stencil = 0;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (tl_current == this) {
      release();
      tl_current = nullptr;
    }
    if (egl != EGL_NO_CONTEXT) {
      if (eglGetCurrentContext() == egl) {
        eglMakeCurrent(display->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      }
      eglDestroyContext(display->dpy, egl);
    }
  }

  // Unbinds this context's backend on this thread (whatever context of it is current).
  void release() const {
    if (backend == GlBackend::egl) {
      eglMakeCurrent(display->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    } else {
      osmesa_lib().make_current(nullptr, nullptr, 0, 0, 0);
    }
  }

  Proc proc(const char* name) const {
    if (backend == GlBackend::egl) return eglGetProcAddress(name);
    return osmesa_lib().get_proc(name);
  }

  void load_gl() {
    const auto load = [&](auto& fn, const char* name) {
      fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(proc(name));
      if (fn == nullptr) {
        throw EnvironmentError(std::string("GlContext: no GL function ") + name + " from " +
                               to_string(backend));
      }
    };
    load(gl.GetString, "glGetString");
    load(gl.GetError, "glGetError");
    load(gl.Finish, "glFinish");
    load(gl.PixelStorei, "glPixelStorei");
    load(gl.ReadPixels, "glReadPixels");
    load(gl.GenFramebuffers, "glGenFramebuffers");
    load(gl.BindFramebuffer, "glBindFramebuffer");
    load(gl.GenRenderbuffers, "glGenRenderbuffers");
    load(gl.BindRenderbuffer, "glBindRenderbuffer");
    load(gl.RenderbufferStorage, "glRenderbufferStorage");
    load(gl.FramebufferRenderbuffer, "glFramebufferRenderbuffer");
    load(gl.CheckFramebufferStatus, "glCheckFramebufferStatus");
  }

  void create_osmesa() {
    const OsmesaLib& lib = osmesa_lib();
    if (!lib.error.empty()) throw EnvironmentError("GlContext: " + lib.error);
    backend = GlBackend::osmesa;
    buffer = std::make_unique<unsigned char[]>(4 * static_cast<std::size_t>(width) *
                                               static_cast<std::size_t>(height));
    // A core profile 3.3 or newer first, a compatibility context otherwise.
    const int attribs[] = {osmesa::kFormat,
                           osmesa::kRgba,
                           osmesa::kDepthBits,
                           24,
                           osmesa::kStencilBits,
                           8,
                           osmesa::kAccumBits,
                           0,
                           osmesa::kProfile,
                           osmesa::kCoreProfile,
                           osmesa::kContextMajorVersion,
                           3,
                           osmesa::kContextMinorVersion,
                           3,
                           0};
    osmesa::ContextHandle ctx = lib.create_attribs(attribs, nullptr);
    core = ctx != nullptr;
    if (ctx == nullptr) ctx = lib.create_ext(osmesa::kRgba, 24, 8, 0, nullptr);
    if (ctx == nullptr) {
      throw EnvironmentError(
          "GlContext: OSMesaCreateContextAttribs and "
          "OSMesaCreateContextExt returned NULL");
    }
    osmesa_ctx.reset(ctx);
    load_gl();
  }

  void create_egl() {
    backend = GlBackend::egl;
    display = acquire_egl_display();
    const EGLDisplay dpy = display->dpy;
    if (!has_extension(eglQueryString(dpy, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
      throw EnvironmentError("GlContext: the EGL display lacks EGL_KHR_surfaceless_context");
    }
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) throw EnvironmentError(egl_error("eglBindAPI"));

    // Any surface type (none is needed), else a pbuffer-capable config.
    EGLConfig config = nullptr;
    EGLint count = 0;
    for (const EGLint surface_type : {EGLint{0}, EGLint{EGL_PBUFFER_BIT}}) {
      const EGLint attribs[] = {EGL_SURFACE_TYPE,
                                surface_type,
                                EGL_RENDERABLE_TYPE,
                                EGL_OPENGL_BIT,
                                EGL_RED_SIZE,
                                8,
                                EGL_GREEN_SIZE,
                                8,
                                EGL_BLUE_SIZE,
                                8,
                                EGL_ALPHA_SIZE,
                                8,
                                EGL_NONE};
      if (eglChooseConfig(dpy, attribs, &config, 1, &count) != EGL_TRUE) {
        throw EnvironmentError(egl_error("eglChooseConfig"));
      }
      if (count > 0) break;
    }
    if (count < 1) throw EnvironmentError("GlContext: eglChooseConfig found no RGBA8 config");

    const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                  3,
                                  EGL_CONTEXT_MINOR_VERSION,
                                  3,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                  EGL_NONE};
    egl = eglCreateContext(dpy, config, EGL_NO_CONTEXT, ctx_attribs);
    if (egl == EGL_NO_CONTEXT) throw EnvironmentError(egl_error("eglCreateContext (3.3 core)"));
    core = true;
    load_gl();
  }

  // The colour (RGBA8) and depth/stencil render target of an EGL context; it is current.
  void create_fbo() {
    gl.GenFramebuffers(1, &fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.GenRenderbuffers(1, &colour);
    gl.BindRenderbuffer(GL_RENDERBUFFER, colour);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    gl.GenRenderbuffers(1, &depth_stencil);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth_stencil);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                               depth_stencil);
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (const GLenum err = gl.GetError(); err != GL_NO_ERROR || status != GL_FRAMEBUFFER_COMPLETE) {
      throw EnvironmentError("GlContext: the EGL context's framebuffer object failed (GL error " +
                             std::to_string(err) + ", status " + std::to_string(status) + ")");
    }
  }
};

GlContext::GlContext(int width, int height, GlBackend backend) : impl_(std::make_unique<Impl>()) {
  if (width < 1 || height < 1 || width > GlContext::kMaxSide || height > GlContext::kMaxSide) {
    throw std::invalid_argument("GlContext: size " + std::to_string(width) + "x" +
                                std::to_string(height) + " outside 1.." +
                                std::to_string(GlContext::kMaxSide));
  }
  impl_->width = width;
  impl_->height = height;
  if (backend == GlBackend::automatic) backend = default_gl_backend();
  switch (backend) {
    case GlBackend::osmesa:
      impl_->create_osmesa();
      break;
    case GlBackend::egl:
      impl_->create_egl();
      break;
    case GlBackend::automatic:
      try {
        impl_->create_osmesa();
      } catch (const EnvironmentError& osmesa_error) {
        impl_ = std::make_unique<Impl>();
        impl_->width = width;
        impl_->height = height;
        try {
          impl_->create_egl();
        } catch (const EnvironmentError& egl_err) {
          throw EnvironmentError(std::string("GlContext: no backend: OSMesa: ") +
                                 osmesa_error.what() + "; EGL: " + egl_err.what());
        }
      }
      break;
  }
}

GlContext::~GlContext() = default;
GlContext::GlContext(GlContext&&) noexcept = default;
GlContext& GlContext::operator=(GlContext&&) noexcept = default;

// OSMesa and Mesa's EGL share libglapi's current-context slot, and glvnd's eglMakeCurrent
// returns early, binding nothing, when its context is already current. So a switch between
// backends first unbinds the other backend, and an EGL context that EGL still calls current
// after another context was made current here is unbound and bound again.
void GlContext::make_current() {
  Impl& s = *impl_;
  if (tl_current != nullptr && tl_current != &s && tl_current->backend != s.backend) {
    tl_current->release();
  }
  if (s.backend == GlBackend::osmesa) {
    tl_current = nullptr;
    if (!osmesa_lib().make_current(s.osmesa_ctx.get(), s.buffer.get(), GL_UNSIGNED_BYTE, s.width,
                                   s.height)) {
      throw EnvironmentError("GlContext: OSMesaMakeCurrent failed");
    }
    tl_current = &s;
    return;
  }
  if (tl_current != &s && eglGetCurrentContext() == s.egl) {
    if (eglMakeCurrent(s.display->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT) !=
        EGL_TRUE) {
      throw EnvironmentError(egl_error("eglMakeCurrent (release)"));
    }
  }
  tl_current = nullptr;
  if (eglMakeCurrent(s.display->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, s.egl) != EGL_TRUE) {
    throw EnvironmentError(egl_error("eglMakeCurrent (surfaceless)"));
  }
  tl_current = &s;
  if (s.fbo == 0) s.create_fbo();
  s.gl.BindFramebuffer(GL_FRAMEBUFFER, s.fbo);
}

bool GlContext::is_current() const {
  if (!impl_ || tl_current != impl_.get()) return false;
  if (impl_->backend == GlBackend::egl) {
    return impl_->egl != EGL_NO_CONTEXT && eglGetCurrentContext() == impl_->egl;
  }
  return impl_->osmesa_ctx && osmesa_lib().get_current() == impl_->osmesa_ctx.get();
}

GlBackend GlContext::backend() const { return impl_->backend; }

int GlContext::width() const { return impl_->width; }

int GlContext::height() const { return impl_->height; }

bool GlContext::is_core_profile() const { return impl_->core; }

GlContext::Proc GlContext::get_proc_address(const char* name) const { return impl_->proc(name); }

std::string GlContext::renderer() const {
  if (!is_current()) throw std::logic_error("GlContext::renderer: context not current");
  const auto* s = reinterpret_cast<const char*>(impl_->gl.GetString(GL_RENDERER));
  return s != nullptr ? std::string(s) : std::string();
}

std::string GlContext::version() const {
  if (!is_current()) throw std::logic_error("GlContext::version: context not current");
  const auto* s = reinterpret_cast<const char*>(impl_->gl.GetString(GL_VERSION));
  return s != nullptr ? std::string(s) : std::string();
}

ImageRgba8 GlContext::read_pixels() const {
  if (!is_current()) throw std::logic_error("GlContext::read_pixels: context not current");
  const GlFns& gl = impl_->gl;
  const int w = impl_->width;
  const int h = impl_->height;
  const std::size_t row = 4 * static_cast<std::size_t>(w);

  // Read GL's bottom-up rows.
  std::vector<std::uint8_t> bottom_up(row * static_cast<std::size_t>(h));
  gl.Finish();
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  if (const GLenum err = gl.GetError(); err != GL_NO_ERROR) {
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

}  // namespace fingergait::render
