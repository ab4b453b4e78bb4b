// A compiled GL shader with an owner (private to fingergait::render; tests that call GL
// themselves use it too). Its GL functions are handed in, since where they come from
// differs: the renderer's from its context's backend (GlContext::get_proc_address), a
// test's linked from libOSMesa.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <stdexcept>
#include <string>

#include "fingergait/core/error.h"

namespace fingergait::render::internal {

// The GL functions a Shader calls.
struct ShaderGl {
  PFNGLCREATESHADERPROC create_shader = nullptr;
  PFNGLSHADERSOURCEPROC shader_source = nullptr;
  PFNGLCOMPILESHADERPROC compile_shader = nullptr;
  PFNGLGETSHADERIVPROC get_shader_iv = nullptr;
  PFNGLGETSHADERINFOLOGPROC get_shader_info_log = nullptr;
  PFNGLDELETESHADERPROC delete_shader = nullptr;
};

// A shader compiled from `source` in the current context, deleted on scope exit (a program
// keeps it alive while linked). Throws std::runtime_error when glCreateShader returns 0 or
// compiling fails (with the compiler's log).
class Shader {
 public:
  Shader(const ShaderGl& gl, GLenum type, const char* source)
      : delete_(gl.delete_shader), id_(gl.create_shader(type)) {
    if (id_ == 0) throw std::runtime_error("Renderer: glCreateShader returned 0");
    gl.shader_source(id_, 1, &source, nullptr);
    gl.compile_shader(id_);
    GLint ok = GL_FALSE;
    gl.get_shader_iv(id_, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
      char log[1024] = {};
      gl.get_shader_info_log(id_, sizeof log, nullptr, log);
      delete_(id_);
      throw EnvironmentError(std::string("Renderer: glCompileShader failed: ") + log);
    }
  }
  ~Shader() { delete_(id_); }
  Shader(const Shader&) = delete;
  Shader& operator=(const Shader&) = delete;
  GLuint id() const { return id_; }

 private:
  PFNGLDELETESHADERPROC delete_;
  GLuint id_;
};

}  // namespace fingergait::render::internal
