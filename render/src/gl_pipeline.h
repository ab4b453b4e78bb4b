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
  // current context; with samples > 1, GL_MULTISAMPLE on and the resolve's program for that
  // many samples. Throws EnvironmentError when a shader does not compile or a program does
  // not link, std::runtime_error for a GL error.
  GlPipeline(int width, int height, int samples);

  // The vertices uploaded at once (the buffer grown only when too small).
  void upload(const std::vector<Vertex>& vertices);

  // One draw call per run, into the bound draw framebuffer, with the run's blending and
  // depth test (both off again afterwards); runs of no vertices are skipped.
  void draw(const std::vector<Run>& runs);

  // Two triangles a rectangle (whole pixels), for resolve, appended to `vertices`.
  static void append_resolve_quads(const std::vector<Rect>& rects, std::vector<Vertex>& vertices);

  // The multisample resolve: the uploaded vertices [first, first + count) (resolve quads),
  // drawn into the bound draw framebuffer with each pixel the mean of its samples in the
  // multisampled texture on unit 0 (what glBlitFramebuffer's resolve gives, byte for byte;
  // see gl_pipeline.cpp). Only with samples > 1.
  void resolve(int first, int count);

 private:
  GLuint link_program(const char* fragment, int width, int height);
  void make_vertex_array();
  void set_fixed_state(int width, int height, bool multisampled);

  GLuint program_ = 0, resolve_program_ = 0, vao_ = 0, vbo_ = 0;
  std::size_t vbo_capacity_ = 0;  // bytes
};

}  // namespace fingergait::render::internal
