// How the renderer draws its triangles (private to fingergait::render): the shader program,
// the vertex array and its dynamic buffer, the fixed GL state, and the draw calls of a
// frame's runs.
//
// GL objects belong to the context (no shared lists) and are freed with it.
#pragma once

#include <cstddef>
#include <vector>

#include "gl_functions.h"
#include "tessellator.h"

namespace fingergait::render::internal {

class GlPipeline {
 public:
  // The program for a width x height image, the vertex array and the fixed state, in the
  // current context (GL_MULTISAMPLE on when `multisampled`). Throws EnvironmentError when a
  // shader does not compile or the program does not link, std::runtime_error for a GL error.
  GlPipeline(int width, int height, bool multisampled);

  // The vertices uploaded at once (the buffer grown only when too small).
  void upload(const std::vector<Vertex>& vertices);

  // One draw call per run, into the bound draw framebuffer, with the run's blending and
  // depth test (both off again afterwards); runs of no vertices are skipped.
  void draw(const std::vector<Run>& runs);

 private:
  void link_program(int width, int height);
  void make_vertex_array();
  void set_fixed_state(int width, int height, bool multisampled);

  GLuint program_ = 0, vao_ = 0, vbo_ = 0;
  std::size_t vbo_capacity_ = 0;  // bytes
};

}  // namespace fingergait::render::internal
