// The renderer's shader program, vertex array and GL state, and its draw calls
// (gl_pipeline.h).
#include "gl_pipeline.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>

#include "fingergait/core/error.h"
#include "gl_shader.h"

namespace fingergait::render::internal {
namespace {

// Pixels (x right, y down from the top) to NDC with GL's row 0 at the image's top row, so
// that glReadPixels delivers the image top row first with no flip. The fragment colour is
// premultiplied for glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA).
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_colour;
uniform vec2 u_to_ndc;
flat out vec4 v_colour;
void main() {
  gl_Position = vec4(a_position.xy * u_to_ndc - 1.0, a_position.z, 1.0);
  v_colour = vec4(a_colour.rgb * a_colour.a, a_colour.a);
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
flat in vec4 v_colour;
out vec4 f_colour;
void main() { f_colour = v_colour; }
)";

// The multisample resolve (resolve_shader): each pixel the mean of its samples, summed in order and
// divided by their count, as Mesa's blitter resolves for glBlitFramebuffer (u_simple_shaders.c,
// util_make_fs_msaa_resolve) — the same bytes, without the blitter's own shaders, whose
// variants llvmpipe compiles in every process. v_colour (1, 1, 1, 1 on the resolve's quads)
// makes its inputs those of kFragmentShader, so that llvmpipe's setup code for the main
// program serves it too.
// The resolve's fragment shader for `samples` samples: the count a constant and the
// division is by a constant, as in the blitter's shader.
std::string resolve_shader(int samples) {
  return std::string(R"(#version 330 core
flat in vec4 v_colour;
uniform sampler2DMS u_samples;
out vec4 f_colour;
const int kSamples = )") +
         std::to_string(samples) + R"(;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < kSamples; ++i) sum += texelFetch(u_samples, p, i);
  f_colour = sum / float(kSamples) * v_colour;
}
)";
}

}  // namespace

GlPipeline::GlPipeline(int width, int height, int samples) {
  program_ = link_program(kFragmentShader, width, height);
  if (samples > 1) {
    resolve_program_ = link_program(resolve_shader(samples).c_str(), width, height);
    glUseProgram(resolve_program_);
    glUniform1i(glGetUniformLocation(resolve_program_, "u_samples"), 0);
    check_gl("glUniform1i (u_samples)");
  }
  glUseProgram(program_);
  make_vertex_array();
  set_fixed_state(width, height, samples > 1);
}

// A program of kVertexShader and `fragment`, with u_to_ndc = (2 / width, 2 / height).
GLuint GlPipeline::link_program(const char* fragment, int width, int height) {
  GLuint program = 0;
  {
    const ShaderGl shader_gl{glCreateShader, glShaderSource,     glCompileShader,
                             glGetShaderiv,  glGetShaderInfoLog, glDeleteShader};
    const Shader vs(shader_gl, GL_VERTEX_SHADER, kVertexShader);
    const Shader fs(shader_gl, GL_FRAGMENT_SHADER, fragment);
    program = glCreateProgram();
    glAttachShader(program, vs.id());
    glAttachShader(program, fs.id());
    glLinkProgram(program);
    GLint linked = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    if (linked != GL_TRUE) {
      char log[1024] = {};
      glGetProgramInfoLog(program, sizeof log, nullptr, log);
      throw EnvironmentError(std::string("Renderer: glLinkProgram failed: ") + log);
    }
    glDetachShader(program, vs.id());
    glDetachShader(program, fs.id());
  }
  glUseProgram(program);
  const GLint to_ndc = glGetUniformLocation(program, "u_to_ndc");
  glUniform2f(to_ndc, static_cast<float>(2.0 / width), static_cast<float>(2.0 / height));
  check_gl("glLinkProgram / glUniform2f");
  return program;
}

// The vertex array and its dynamic buffer: attribute 0 the position (x, y, z), 1 the
// colour (r, g, b, a).
void GlPipeline::make_vertex_array() {
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, x)));
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, r)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  check_gl("glVertexAttribPointer");
}

// Fixed state: premultiplied "over" blending and GL_LESS when they are on (per run), no
// culling.
void GlPipeline::set_fixed_state(int width, int height, bool multisampled) {
  glViewport(0, 0, width, height);
  glDisable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  if (multisampled) glEnable(GL_MULTISAMPLE);
  glClearDepth(1.0);
  check_gl("Renderer setup (blend, depth and viewport state)");
}

void GlPipeline::upload(const std::vector<Vertex>& vertices) {
  const std::size_t bytes = vertices.size() * sizeof(Vertex);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  if (bytes > vbo_capacity_) {
    vbo_capacity_ = std::max(bytes, 2 * vbo_capacity_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vbo_capacity_), nullptr, GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), vertices.data());
  check_gl("glBufferSubData");
}

void GlPipeline::draw(const std::vector<Run>& runs) {
  bool blend_on = false, depth_on = false;
  for (const Run& run : runs) {
    if (run.count == 0) continue;
    if (run.clear_depth) glClear(GL_DEPTH_BUFFER_BIT);
    if (run.blend != blend_on) {
      blend_on = run.blend;
      blend_on ? glEnable(GL_BLEND) : glDisable(GL_BLEND);
    }
    if (run.depth != depth_on) {
      depth_on = run.depth;
      depth_on ? glEnable(GL_DEPTH_TEST) : glDisable(GL_DEPTH_TEST);
    }
    glDrawArrays(GL_TRIANGLES, run.first, run.count);
  }
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  check_gl("glDrawArrays");
}

void GlPipeline::resolve(int first, int count) {
  FINGERGAIT_DEMAND(resolve_program_ != 0);
  glUseProgram(resolve_program_);
  glDrawArrays(GL_TRIANGLES, first, count);
  glUseProgram(program_);
  check_gl("glDrawArrays (resolve)");
}

void GlPipeline::append_resolve_quads(const std::vector<Rect>& rects,
                                      std::vector<Vertex>& vertices) {
  for (const Rect& r : rects) {
    const auto x0 = static_cast<float>(r.x0), x1 = static_cast<float>(r.x1);
    const auto y0 = static_cast<float>(r.y0), y1 = static_cast<float>(r.y1);
    for (const auto& [x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}})
      vertices.push_back(Vertex{x, y, 0.0f, 1.0f, 1.0f, 1.0f, 1.0f});
  }
}

}  // namespace fingergait::render::internal
