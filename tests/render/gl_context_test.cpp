// Tests the OSMesa context: no DISPLAY, core profile, a shader-drawn triangle read back.
#define GL_GLEXT_PROTOTYPES
#include "fingergait/render/gl_context.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "gl_shader.h"  // render/src: the renderer's Shader

namespace fingergait::render {
namespace {

using internal::Shader;

// The GL functions a Shader calls, linked from libOSMesa.
const render::internal::ShaderGl kShaderGl{&::glCreateShader,     &::glShaderSource,
                                           &::glCompileShader,    &::glGetShaderiv,
                                           &::glGetShaderInfoLog, &::glDeleteShader};

// Channel-wise comparison to within one step of 8-bit rounding.
void expect_colour(const std::array<std::uint8_t, 4>& got, int r, int g, int b, int a,
                   const char* where) {
  EXPECT_NEAR(got[0], r, 1) << where;
  EXPECT_NEAR(got[1], g, 1) << where;
  EXPECT_NEAR(got[2], b, 1) << where;
  EXPECT_NEAR(got[3], a, 1) << where;
}

TEST(GlContext, DrawsATriangleWithoutADisplay) {
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  GlContext gl(64, 48);
  gl.make_current();
  ASSERT_TRUE(gl.is_current());
  EXPECT_TRUE(gl.is_core_profile());
  std::printf("GL_RENDERER: %s\nGL_VERSION: %s\n", gl.renderer().c_str(), gl.version().c_str());

  // Clear to (0.2, 0.4, 0.6, 1).
  glViewport(0, 0, gl.width(), gl.height());
  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  // One orange triangle in the upper left quarter, by a GLSL 330 core shader pair.
  const Shader vs(kShaderGl, GL_VERTEX_SHADER,
                  "#version 330 core\n"
                  "layout(location = 0) in vec2 p;\n"
                  "void main() { gl_Position = vec4(p, 0.0, 1.0); }\n");
  const Shader fs(kShaderGl, GL_FRAGMENT_SHADER,
                  "#version 330 core\n"
                  "out vec4 colour;\n"
                  "void main() { colour = vec4(1.0, 0.5, 0.0, 1.0); }\n");
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs.id());
  glAttachShader(program, fs.id());
  glLinkProgram(program);
  GLint linked = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  ASSERT_EQ(linked, GL_TRUE);

  const float vertices[] = {-0.8f, 0.1f, 0.2f, 0.1f, -0.3f, 0.9f};
  GLuint vao = 0;
  GLuint vbo = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof vertices, vertices, GL_STATIC_DRAW);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr);
  glEnableVertexAttribArray(0);
  glUseProgram(program);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  // Read back, top row first.
  const ImageRgba8 image = gl.read_pixels();
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.height, 48);
  expect_colour(image.at(0, 0), 51, 102, 153, 255, "top-left corner");
  expect_colour(image.at(63, 47), 51, 102, 153, 255, "bottom-right corner");
  // Centroid (-0.3, 0.3667) in NDC: column 22.4, 15.2 rows from the top.
  expect_colour(image.at(22, 15), 255, 128, 0, 255, "triangle centroid");
  // The mirror row below the middle is background: the image is not upside down.
  expect_colour(image.at(22, 47 - 15), 51, 102, 153, 255, "mirrored centroid");

  glDeleteBuffers(1, &vbo);
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(program);
}

TEST(GlContext, RejectsBadSizesAndUnboundReads) {
  EXPECT_THROW(GlContext(0, 10), std::invalid_argument);
  EXPECT_THROW(GlContext(10, -1), std::invalid_argument);
  GlContext a(8, 8);
  GlContext b(8, 8);
  b.make_current();
  EXPECT_FALSE(a.is_current());
  EXPECT_THROW(a.read_pixels(), std::logic_error);
  // A moved-to context keeps its buffer and stays usable.
  GlContext c = std::move(b);
  c.make_current();
  glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  expect_colour(c.read_pixels().at(4, 4), 255, 0, 0, 255, "moved context");
}

}  // namespace
}  // namespace fingergait::render
