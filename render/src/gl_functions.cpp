// The renderer's GL entry points, loaded from a context and bound per thread, and its GL
// error checks (gl_functions.h).
#include "gl_functions.h"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "fingergait/core/error.h"

namespace fingergait::render {

#define X(name) constinit thread_local decltype(&::name) name = nullptr;
FINGERGAIT_GL_FUNCTIONS(X)
#undef X

namespace internal {
namespace {

const char* gl_error_name(GLenum err) {
  switch (err) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "unknown GL error";
  }
}

}  // namespace

GlFunctions load_gl_functions(const GlContext& context) {
  GlFunctions fns;
#define X(name)                                                                      \
  fns.name = reinterpret_cast<decltype(&::name)>(context.get_proc_address(#name));   \
  if (fns.name == nullptr) {                                                         \
    throw EnvironmentError(std::string("Renderer: no GL function " #name " from ") + \
                           to_string(context.backend()));                            \
  }
  FINGERGAIT_GL_FUNCTIONS(X)
#undef X
  return fns;
}

void bind_gl_functions(const GlFunctions& fns) {
#define X(name) name = fns.name;
  FINGERGAIT_GL_FUNCTIONS(X)
#undef X
}

void check_gl(const char* call) {
  const GLenum err = glGetError();
  if (err == GL_NO_ERROR) return;
  while (glGetError() != GL_NO_ERROR) {
  }
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", err);
  throw std::runtime_error(std::string("Renderer: ") + call + " failed with " + gl_error_name(err) +
                           " (" + code + ")");
}

void check_framebuffer(const char* which) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04X", status);
    throw EnvironmentError(std::string("Renderer: the ") + which +
                           " framebuffer is incomplete (glCheckFramebufferStatus " + code + ")");
  }
}

}  // namespace internal
}  // namespace fingergait::render
