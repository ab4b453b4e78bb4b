// The renderer's GL entry points and its GL error checks (private to fingergait::render).
//
// GL entry points come from the context's backend (GlContext::get_proc_address), never from
// symbols linked at build time: OSMesa's and EGL's GL functions dispatch to different
// current contexts. The thread-local pointers below carry the names of the GL functions and
// so hide gl.h's prototypes in namespace fingergait::render; the Renderer fills them from its
// table (bind_gl_functions) each time it makes its context current (and before every draw).
//
// Include this header before any other GL header: it asks glext.h for the prototypes whose
// types the pointers take.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include "fingergait/render/gl_context.h"

namespace fingergait::render {

#define FINGERGAIT_GL_FUNCTIONS(X)    \
  X(glAttachShader)                   \
  X(glBindBuffer)                     \
  X(glBindFramebuffer)                \
  X(glBindRenderbuffer)               \
  X(glBindTexture)                    \
  X(glBindVertexArray)                \
  X(glBlendFunc)                      \
  X(glBufferData)                     \
  X(glBufferSubData)                  \
  X(glCheckFramebufferStatus)         \
  X(glClear)                          \
  X(glClearColor)                     \
  X(glClearDepth)                     \
  X(glCompileShader)                  \
  X(glCreateProgram)                  \
  X(glCreateShader)                   \
  X(glDeleteShader)                   \
  X(glDepthFunc)                      \
  X(glDepthMask)                      \
  X(glDetachShader)                   \
  X(glDisable)                        \
  X(glDrawArrays)                     \
  X(glEnable)                         \
  X(glEnableVertexAttribArray)        \
  X(glFramebufferRenderbuffer)        \
  X(glFramebufferTexture2D)           \
  X(glGenBuffers)                     \
  X(glGenFramebuffers)                \
  X(glGenRenderbuffers)               \
  X(glGenTextures)                    \
  X(glGenVertexArrays)                \
  X(glGetError)                       \
  X(glGetFloatv)                      \
  X(glGetIntegerv)                    \
  X(glGetProgramInfoLog)              \
  X(glGetProgramiv)                   \
  X(glGetShaderInfoLog)               \
  X(glGetShaderiv)                    \
  X(glGetUniformLocation)             \
  X(glLinkProgram)                    \
  X(glPixelStorei)                    \
  X(glReadPixels)                     \
  X(glRenderbufferStorage)            \
  X(glRenderbufferStorageMultisample) \
  X(glShaderSource)                   \
  X(glTexImage2DMultisample)          \
  X(glUniform1i)                      \
  X(glUniform2f)                      \
  X(glUseProgram)                     \
  X(glVertexAttribPointer)            \
  X(glViewport)

// The functions this thread calls, bound from a Renderer's table (null until then).
#define X(name) extern thread_local constinit decltype(&::name) name;
FINGERGAIT_GL_FUNCTIONS(X)
#undef X

namespace internal {

// One context's GL functions.
struct GlFunctions {
#define X(name) decltype(&::name) name = nullptr;
  FINGERGAIT_GL_FUNCTIONS(X)
#undef X
};

// Every function of the list from context.get_proc_address. Throws EnvironmentError naming
// the first function the backend does not have.
GlFunctions load_gl_functions(const GlContext& context);

// Makes this thread's GL functions those of `fns`.
void bind_gl_functions(const GlFunctions& fns);

// Every GL step ends here: the first pending error (the rest are drained), named with the
// call, as a std::runtime_error.
void check_gl(const char* call);

// Throws EnvironmentError when the bound framebuffer (`which`, for the message) is not
// complete.
void check_framebuffer(const char* which);

}  // namespace internal
}  // namespace fingergait::render
