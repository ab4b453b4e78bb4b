#include "fingergait/render/renderer.h"

#include "fingergait/core/error.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "fingergait/render/gl_context.h"
#include "gl_shader.h"
#include "text.h"

namespace fingergait::render {

namespace {

// GL entry points come from the context's backend (GlContext::get_proc_address), never from
// symbols linked at build time: OSMesa's and EGL's GL functions dispatch to different
// current contexts. These thread-local pointers carry the names of the GL functions and so
// hide gl.h's prototypes in this namespace; Impl::bind_gl fills them from the Renderer's
// table each time it makes its context current (and before every draw).
#define FINGERGAIT_GL_FUNCTIONS(X)    \
  X(glAttachShader)                   \
  X(glBindBuffer)                     \
  X(glBindFramebuffer)                \
  X(glBindRenderbuffer)               \
  X(glBindVertexArray)                \
  X(glBlendFunc)                      \
  X(glBlitFramebuffer)                \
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
  X(glGenBuffers)                     \
  X(glGenFramebuffers)                \
  X(glGenRenderbuffers)               \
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
  X(glUniform2f)                      \
  X(glUseProgram)                     \
  X(glVertexAttribPointer)            \
  X(glViewport)

#define X(name) thread_local decltype(&::name) name = nullptr;
FINGERGAIT_GL_FUNCTIONS(X)
#undef X

struct GlFunctions {
#define X(name) decltype(&::name) name = nullptr;
  FINGERGAIT_GL_FUNCTIONS(X)
#undef X
};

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

// The options, once their image size is checked: 1 … GlContext::kMaxSide on each side.
const RendererOptions& checked_size(const RendererOptions& o) {
  constexpr int kMaxSide = GlContext::kMaxSide;
  if (o.width < 1 || o.height < 1 || o.width > kMaxSide || o.height > kMaxSide) {
    throw std::invalid_argument("Renderer: size " + std::to_string(o.width) + "x" +
                                std::to_string(o.height) + " outside 1.." +
                                std::to_string(kMaxSide));
  }
  return o;
}

// One vertex: pixel position, NDC depth of its layer, straight-alpha colour.
struct Vertex {
  float x, y, z;
  float r, g, b, a;
};
static_assert(sizeof(Vertex) == 7 * sizeof(float));

// Depth layers between clears of the depth buffer: layer k (from 1) sits at NDC depth
// 1 - k 2^-19, exact in float and 2^-20 apart in window depth, 16 steps of the 24-bit
// depth buffer.
constexpr int kLayersPerBatch = 1 << 19;
constexpr double kLayerStep = 1.0 / (1 << 19);
constexpr int kMaxSegments = 4096;
constexpr double kJoinTolerance = 0.05;  // pixels
constexpr double kDiskTolerance = 0.05;  // pixels
// Pixel coordinates beyond this are refused: float vertices lose whole pixels there.
constexpr double kMaxPixel = 1e7;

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

// Every GL step ends here: the first pending error, named with the call, as an exception.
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

// Contract checks on the scene's numbers.
[[noreturn]] void bad_item(std::size_t index, const char* kind, const std::string& what) {
  throw std::invalid_argument("Renderer::draw: item " + std::to_string(index) + " (" + kind +
                              "): " + what);
}

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

bool finite(const Color& c) {
  return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

void check_points(const std::vector<Vec2>& points, std::size_t index, const char* kind) {
  for (const Vec2& p : points) {
    if (!finite(p)) bad_item(index, kind, "a point is not finite");
  }
}

void check_colour(const Color& c, std::size_t index, const char* kind) {
  if (!finite(c)) bad_item(index, kind, "a colour component is not finite");
}

void check_width(double w, std::size_t index, const char* kind) {
  if (!std::isfinite(w) || w < 0.0) bad_item(index, kind, "a width is negative or not finite");
}

Color clamped(const Color& c) {
  return {std::clamp(c.r, 0.0f, 1.0f), std::clamp(c.g, 0.0f, 1.0f), std::clamp(c.b, 0.0f, 1.0f),
          std::clamp(c.a, 0.0f, 1.0f)};
}

// Sides of the polygon that stands for a disk of radius r pixels: at least 24, and enough
// that each side's sagitta r (1 - cos(π/n)) is at most kDiskTolerance px.
int disk_segments(double r_px) {
  const double n = r_px > kDiskTolerance ? kPi / std::acos(1.0 - kDiskTolerance / r_px) : 24.0;
  return static_cast<int>(std::clamp(std::ceil(n), 24.0, double{kMaxSegments}));
}

// True for a convex polygon that winds once (collinear vertices allowed).
bool is_convex(const std::vector<Vec2>& p) {
  const std::size_t n = p.size();
  if (n < 3) return false;
  int sign = 0;
  double total_turn = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e0 = p[(i + 1) % n] - p[i];
    const Vec2 e1 = p[(i + 2) % n] - p[(i + 1) % n];
    const double c = cross2(e0, e1);
    const double scale = e0.squaredNorm() + e1.squaredNorm();
    if (std::abs(c) > 1e-12 * scale) {
      const int si = c > 0.0 ? 1 : -1;
      if (sign != 0 && si != sign) return false;
      sign = si;
    }
    if (scale > 0.0) total_turn += std::atan2(c, e0.dot(e1));
  }
  return sign != 0 && std::abs(std::abs(total_turn) - 2.0 * kPi) < 1e-6;
}

// Pixel rectangle [x0, x1) × [y0, y1), rows from the image's top (which is GL's row 0).
struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Which kTile × kTile tiles of the image the scene's triangles touch (by bounding box,
// grown by a pixel): only those are resolved out of the multisampled buffer (its resolve
// costs llvmpipe about 6 ns a pixel) and read back; the rest of the image is the background.
class TileMask {
 public:
  static constexpr int kTile = 32;

  void reset(int width, int height) {
    width_ = width;
    height_ = height;
    nx_ = (width + kTile - 1) / kTile;
    ny_ = (height + kTile - 1) / kTile;
    dirty_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0);
  }

  void mark(double x_min, double y_min, double x_max, double y_max) {
    if (!(x_max >= -1.0 && y_max >= -1.0 && x_min <= width_ + 1.0 && y_min <= height_ + 1.0)) {
      return;
    }
    const int tx0 = tile(x_min - 1.0, nx_), tx1 = tile(x_max + 1.0, nx_);
    const int ty0 = tile(y_min - 1.0, ny_), ty1 = tile(y_max + 1.0, ny_);
    for (int ty = ty0; ty <= ty1; ++ty) {
      std::uint8_t* row = dirty_.data() + static_cast<std::ptrdiff_t>(ty) * nx_;
      std::fill(row + tx0, row + tx1 + 1, std::uint8_t{1});
    }
  }

  // The dirty tiles as rectangles: runs along each row of tiles, each extending the
  // rectangle above it when that spans the same columns.
  void rects(std::vector<Rect>& out) {
    out.clear();
    open_.clear();
    for (int ty = 0; ty < ny_; ++ty) {
      next_.clear();
      const std::uint8_t* row = dirty_.data() + static_cast<std::ptrdiff_t>(ty) * nx_;
      for (int tx = 0; tx < nx_; ++tx) {
        if (!row[tx]) continue;
        int end = tx;
        while (end < nx_ && row[end]) ++end;
        Rect r{tx * kTile, ty * kTile, std::min(end * kTile, width_),
               std::min((ty + 1) * kTile, height_)};
        for (Rect& above : open_) {
          if (above.x0 == r.x0 && above.x1 == r.x1) {
            r.y0 = above.y0;
            above.x1 = above.x0;  // taken
            break;
          }
        }
        next_.push_back(r);
        tx = end;
      }
      // Rectangles of the row above that were not extended are complete.
      for (const Rect& above : open_) {
        if (above.x1 > above.x0) out.push_back(above);
      }
      std::swap(open_, next_);
    }
    out.insert(out.end(), open_.begin(), open_.end());
  }

 private:
  int tile(double v, int n) const {
    return std::clamp(static_cast<int>(std::floor(v / kTile)), 0, n - 1);
  }

  int width_ = 0, height_ = 0, nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> dirty_;
  std::vector<Rect> open_, next_;
};

// One draw call: a range of vertices and the state it is drawn with.
struct Run {
  int first = 0;
  int count = 0;
  bool blend = false;        // translucent: "over" blending (opaque shapes just replace)
  bool depth = false;        // a translucent stroke: its own depth layer, the test GL_LESS
  bool clear_depth = false;  // the layers start again
};

// Turns shapes (in pixels) into triangles in one vertex array, split into runs of draw
// calls by state. Opaque shapes are drawn without blending (the same result, cheaper in
// llvmpipe). A translucent fill's triangles never overlap, so it blends without the depth
// test. A translucent stroke's quads and joins do overlap, so each such stroke gets a depth
// layer nearer than the last and the depth test GL_LESS: its triangles touch each sample
// once, so it blends once. Shapes are drawn in order, later ones covering earlier ones.
class Tessellator {
 public:
  // `layer` is the last depth layer used; it carries over from frame to frame (see Impl).
  Tessellator(std::vector<Vertex>& out, std::vector<Run>& runs, TileMask& mask, int& layer)
      : out_(out), runs_(runs), mask_(mask), layer_(layer) {}

  // Starts a shape in this colour, a stroke when `stroke`; returns false (and the shape is
  // skipped) for alpha 0.
  bool begin(const Color& colour, bool stroke) {
    colour_ = clamped(colour);
    if (!(colour_.a > 0.0f)) return false;
    const bool blend = colour_.a < 1.0f;
    const bool depth = blend && stroke;
    const bool overflow = depth && layer_ == kLayersPerBatch;
    if (runs_.empty() || runs_.back().blend != blend || runs_.back().depth != depth || overflow) {
      runs_.push_back(Run{static_cast<int>(out_.size()), 0, blend, depth, overflow});
    }
    if (overflow) layer_ = 0;
    z_ = 0.0f;
    if (depth) z_ = static_cast<float>(1.0 - (++layer_) * kLayerStep);
    return true;
  }

  // Vertices written since the last call go to the open run.
  void end() {
    if (!runs_.empty()) runs_.back().count = static_cast<int>(out_.size()) - runs_.back().first;
  }

  void triangle(const Vec2& a, const Vec2& b, const Vec2& c) {
    vertex(a);
    vertex(b);
    vertex(c);
    mask_.mark(std::min({a.x(), b.x(), c.x()}), std::min({a.y(), b.y(), c.y()}),
               std::max({a.x(), b.x(), c.x()}), std::max({a.y(), b.y(), c.y()}));
  }

  // A filled polygon: convex ones by recursive bisection (well-shaped triangles, which
  // llvmpipe rasterises much faster than a fan's slivers), others as the contract's fan
  // from vertex 0.
  void polygon(const std::vector<Vec2>& p) {
    const int n = static_cast<int>(p.size());
    if (n < 3) return;
    if (!is_convex(p)) {
      for (int i = 1; i + 1 < n; ++i) triangle(p[0], p[i], p[i + 1]);
      return;
    }
    const int a = n / 3, b = (2 * n) / 3;
    triangle(p[0], p[a], p[b]);
    bisect(p, 0, a);
    bisect(p, a, b);
    bisect(p, b, n);
  }

  // A polygon of n vertices around c whose area is π r² (its circumradius is enlarged
  // by sqrt(2π / (n sin(2π/n))) over r), written into ring.
  static void circle(const Vec2& c, double r, int n, std::vector<Vec2>& ring) {
    const double step = 2.0 * kPi / n;
    const double big_r = r * std::sqrt(step / std::sin(step));
    ring.resize(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      ring[static_cast<std::size_t>(k)] = c + big_r * Vec2(std::cos(k * step), std::sin(k * step));
    }
  }

  // A stroke of the given width with butt ends. At a joint that turns little (the miter
  // overshoots the round join by at most kJoinTolerance px, and its inner corner stays
  // within half of each segment) the two quads meet at the miter; elsewhere each segment
  // ends square and a round wedge, an arc within kJoinTolerance px of the circle of
  // radius w/2, fills the gap on the outer side of the turn.
  void stroke(const std::vector<Vec2>& points, double width, bool closed) {
    if (!(width > 0.0)) return;
    // Drop repeated points (and a closing point equal to the first).
    pts_.clear();
    for (const Vec2& p : points) {
      if (pts_.empty() || (p - pts_.back()).squaredNorm() > 1e-18) pts_.push_back(p);
    }
    if (closed && pts_.size() > 2 && (pts_.front() - pts_.back()).squaredNorm() <= 1e-18) {
      pts_.pop_back();
    }
    const std::size_t n = pts_.size();
    if (n < 2) return;
    const bool loop = closed && n > 2;
    const std::size_t segments = loop ? n : n - 1;
    const double h = 0.5 * width;

    // Unit directions and lengths of the segments.
    dirs_.resize(segments);
    lengths_.resize(segments);
    for (std::size_t i = 0; i < segments; ++i) {
      const Vec2 d = pts_[(i + 1) % n] - pts_[i];
      lengths_[i] = d.norm();
      dirs_[i] = d / lengths_[i];
    }

    // Each point's turn and left offset: the miter at a mitred joint, else the normal of
    // the segment that leaves it (ends and round joints have no shared offset).
    turns_.assign(n, 0.0);
    mitred_.assign(n, 0);
    offsets_.resize(n);
    const double min_cos_half = h / (h + kJoinTolerance);
    for (std::size_t j = 0; j < n; ++j) {
      const bool joint = loop || (j > 0 && j + 1 < n);
      if (!joint) continue;
      const std::size_t in = (j + segments - 1) % segments, out = j % segments;
      const Vec2 n_in = left_normal(dirs_[in]), n_out = left_normal(dirs_[out]);
      turns_[j] = std::atan2(cross2(dirs_[in], dirs_[out]), dirs_[in].dot(dirs_[out]));
      const double cos_half = std::cos(0.5 * turns_[j]);
      const double inner = h * std::abs(std::tan(0.5 * turns_[j]));
      if (cos_half >= min_cos_half && inner <= 0.5 * std::min(lengths_[in], lengths_[out])) {
        mitred_[j] = 1;
        offsets_[j] = (n_in + n_out) * (h / (1.0 + n_in.dot(n_out)));
      }
    }

    // One quad per segment, from its start's offset to its end's.
    for (std::size_t i = 0; i < segments; ++i) {
      const std::size_t j0 = i, j1 = (i + 1) % n;
      const Vec2 off = h * left_normal(dirs_[i]);
      const Vec2 o0 = mitred_[j0] ? offsets_[j0] : off;
      const Vec2 o1 = mitred_[j1] ? offsets_[j1] : off;
      const Vec2& a = pts_[j0];
      const Vec2& b = pts_[j1];
      triangle(a + o0, b + o1, b - o1);
      triangle(a + o0, b - o1, a - o0);
    }

    // Round joins: a fan about the joint from one segment's outer corner to the next's.
    const double max_step =
        std::min(h > kJoinTolerance ? 2.0 * std::acos(1.0 - kJoinTolerance / h) : kPi, kPi / 2);
    for (std::size_t j = 0; j < n; ++j) {
      const double turn = turns_[j];
      if (mitred_[j] || std::abs(turn) < 1e-12) continue;
      // A left turn (positive) opens the right side, a right turn the left side.
      const Vec2 start = (turn > 0.0 ? -h : h) * left_normal(dirs_[(j + segments - 1) % segments]);
      const int k = static_cast<int>(std::ceil(std::abs(turn) / max_step));
      const double step = turn / k;
      const Vec2& p = pts_[j];
      Vec2 prev = p + start;
      for (int i = 1; i <= k; ++i) {
        const double c = std::cos(i * step), s = std::sin(i * step);
        const Vec2 next = p + Vec2(c * start.x() - s * start.y(), s * start.x() + c * start.y());
        triangle(p, prev, next);
        prev = next;
      }
    }
  }

 private:
  // The triangles of the convex chain p[i..j] (indices mod n) closed by the chord i–j.
  void bisect(const std::vector<Vec2>& p, int i, int j) {
    if (j - i < 2) return;
    const int n = static_cast<int>(p.size());
    const int m = (i + j) / 2;
    triangle(p[static_cast<std::size_t>(i % n)], p[static_cast<std::size_t>(m % n)],
             p[static_cast<std::size_t>(j % n)]);
    bisect(p, i, m);
    bisect(p, m, j);
  }

  void vertex(const Vec2& p) {
    out_.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), z_, colour_.r, colour_.g,
                    colour_.b, colour_.a});
  }

  static Vec2 left_normal(const Vec2& d) { return Vec2(-d.y(), d.x()); }

  std::vector<Vertex>& out_;
  std::vector<Run>& runs_;
  TileMask& mask_;
  std::vector<Vec2> pts_;
  std::vector<Vec2> dirs_;
  std::vector<double> lengths_;
  std::vector<double> turns_;
  std::vector<std::uint8_t> mitred_;
  std::vector<Vec2> offsets_;
  int& layer_;
  float z_ = 0.0f;
  Color colour_;
};

}  // namespace

// GL objects belong to the context (no shared lists) and are freed with it.
struct Renderer::Impl {
  RendererOptions options;
  GlContext gl;
  GlFunctions fns;
  internal::TextRasterizer text;
  bool multisampled = false;
  GLuint msaa_fbo = 0, msaa_colour = 0;
  GLuint resolve_fbo = 0, resolve_colour = 0;
  GLuint depth = 0;  // of the framebuffer drawn into (ensure_depth); 0 until needed
  GLuint program = 0, vao = 0, vbo = 0;
  std::size_t vbo_capacity = 0;  // bytes

  // The depth buffer is cleared once and then only when the layers run out: each frame's
  // layers continue the last frame's, nearer than anything left in the buffer, so the
  // buffer needs no clearing per frame and the image does not depend on where they start.
  int layer = 0;

  // The last background read back (background_pixel): its clear colour and its bytes.
  bool probed = false;
  GLfloat probed_colour[4] = {};
  std::uint32_t probed_pixel = 0;

  // Reused every frame: the scene's triangles and draw calls, the tiles they touch,
  // pixel-space scratch and the labels.
  std::vector<Vertex> vertices;
  std::vector<Run> runs;
  TileMask mask;
  std::vector<Rect> rects;
  std::vector<Vec2> scratch;
  std::vector<const Label*> labels;

  explicit Impl(const RendererOptions& o)
      : options(checked_size(o)),
        gl(1, 1, o.backend),  // drawn into framebuffer objects only (see setup)
        fns(load_gl_functions(gl)),
        text(o.font_path) {
    gl.make_current();
    bind_gl_functions(fns);
    setup();
  }

  void setup();
  void tessellate(const Scene& scene, const PixelMap& map);
  void ensure_depth();
  void upload_and_draw_runs();
  void draw_multisampled(ImageRgba8& image);
  void draw_single_sampled(ImageRgba8& image);
  std::uint32_t background_pixel();
};

void Renderer::Impl::setup() {
  const int w = options.width;
  const int h = options.height;

  // The sample count: 1 (no multisampling) up to what the implementation offers.
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  check_gl("glGetIntegerv(GL_MAX_SAMPLES)");
  if (options.samples < 1 || options.samples > max_samples) {
    throw std::invalid_argument("Renderer: samples = " + std::to_string(options.samples) +
                                " outside 1.." + std::to_string(max_samples));
  }
  multisampled = options.samples > 1;

  // The single-sample framebuffer that is read back (and drawn into when samples = 1).
  glGenFramebuffers(1, &resolve_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
  glGenRenderbuffers(1, &resolve_colour);
  glBindRenderbuffer(GL_RENDERBUFFER, resolve_colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_colour);
  check_gl("glRenderbufferStorage (resolve framebuffer)");
  check_framebuffer("resolve");

  // The multisampled framebuffer the shapes are drawn into.
  if (multisampled) {
    glGenFramebuffers(1, &msaa_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
    glGenRenderbuffers(1, &msaa_colour);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_colour);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, options.samples, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_colour);
    check_gl("glRenderbufferStorageMultisample");
    check_framebuffer("multisampled");
  }

  // The shader program.
  {
    const internal::ShaderGl shader_gl{glCreateShader, glShaderSource,     glCompileShader,
                                       glGetShaderiv,  glGetShaderInfoLog, glDeleteShader};
    const internal::Shader vs(shader_gl, GL_VERTEX_SHADER, kVertexShader);
    const internal::Shader fs(shader_gl, GL_FRAGMENT_SHADER, kFragmentShader);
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
  glUniform2f(to_ndc, static_cast<float>(2.0 / w), static_cast<float>(2.0 / h));
  check_gl("glLinkProgram / glUniform2f");

  // The vertex array and its dynamic buffer.
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, x)));
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                        reinterpret_cast<const void*>(offsetof(Vertex, r)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  check_gl("glVertexAttribPointer");

  // Fixed state: premultiplied "over" blending and GL_LESS when they are on (per run), no
  // culling.
  glViewport(0, 0, w, h);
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

// The depth buffer of the framebuffer drawn into, made (and cleared) when a scene first
// has a translucent stroke: a frame of opaque shapes never needs it, and llvmpipe's
// first touch of a 960 x 720 x 4-sample buffer costs tens of milliseconds.
void Renderer::Impl::ensure_depth() {
  if (depth != 0) return;
  const int w = options.width;
  const int h = options.height;
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled ? msaa_fbo : resolve_fbo);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  if (multisampled) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, options.samples, GL_DEPTH_COMPONENT24, w, h);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  }
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  check_gl("glRenderbufferStorage (depth)");
  check_framebuffer(multisampled ? "multisampled" : "resolve");
  glClear(GL_DEPTH_BUFFER_BIT);
  check_gl("glClear (depth)");
}

void Renderer::Impl::tessellate(const Scene& scene, const PixelMap& map) {
  vertices.clear();
  runs.clear();
  labels.clear();
  mask.reset(options.width, options.height);
  Tessellator t(vertices, runs, mask, layer);
  const auto to_pixels = [&](const std::vector<Vec2>& world, std::size_t index, const char* kind) {
    scratch.resize(world.size());
    for (std::size_t i = 0; i < world.size(); ++i) {
      scratch[i] = map.to_pixel(world[i]);
      if (!(scratch[i].cwiseAbs().maxCoeff() <= kMaxPixel)) {
        bad_item(index, kind, "a point lies more than 1e7 px outside the image");
      }
    }
  };

  for (std::size_t index = 0; index < scene.items.size(); ++index) {
    const Item& item = scene.items[index];
    if (const auto* poly = std::get_if<FilledPolygon>(&item)) {
      // The fill, then the outline as a closed stroke centred on the edge.
      check_points(poly->points, index, "FilledPolygon");
      check_colour(poly->fill, index, "FilledPolygon");
      check_colour(poly->outline, index, "FilledPolygon");
      check_width(poly->outline_width, index, "FilledPolygon");
      to_pixels(poly->points, index, "FilledPolygon");
      if (scratch.size() >= 3 && t.begin(poly->fill, false)) t.polygon(scratch);
      t.end();
      if (poly->outline_width > 0.0 && t.begin(poly->outline, true)) {
        t.stroke(scratch, poly->outline_width, true);
      }
      t.end();
    } else if (const auto* line = std::get_if<Polyline>(&item)) {
      check_points(line->points, index, "Polyline");
      check_colour(line->color, index, "Polyline");
      check_width(line->width, index, "Polyline");
      to_pixels(line->points, index, "Polyline");
      if (line->width > 0.0 && t.begin(line->color, true)) {
        t.stroke(scratch, line->width, line->closed);
      }
      t.end();
    } else if (const auto* disk = std::get_if<Disk>(&item)) {
      // A polygon of disk_segments(r) sides with the disk's exact area, then its outline.
      if (!finite(disk->centre)) bad_item(index, "Disk", "the centre is not finite");
      if (!std::isfinite(disk->radius) || disk->radius < 0.0) {
        bad_item(index, "Disk", "the radius is negative or not finite");
      }
      check_colour(disk->fill, index, "Disk");
      check_colour(disk->outline, index, "Disk");
      check_width(disk->outline_width, index, "Disk");
      const double r_px = disk->radius * map.scale;
      const Vec2 c = map.to_pixel(disk->centre);
      if (!(r_px + c.cwiseAbs().maxCoeff() <= kMaxPixel)) {
        bad_item(index, "Disk", "it reaches more than 1e7 px outside the image");
      }
      if (!(r_px > 0.0)) continue;
      Tessellator::circle(c, r_px, disk_segments(r_px), scratch);
      if (t.begin(disk->fill, false)) t.polygon(scratch);
      t.end();
      if (disk->outline_width > 0.0 && t.begin(disk->outline, true)) {
        t.stroke(scratch, disk->outline_width, true);
      }
      t.end();
    } else if (const auto* label = std::get_if<Label>(&item)) {
      check_colour(label->color, index, "Label");
      labels.push_back(label);
    }
  }
  mask.rects(rects);
}

// The triangles uploaded at once (the buffer grown only when too small) and drawn, one
// draw call per run: a handful for a frame. Into the bound draw framebuffer.
void Renderer::Impl::upload_and_draw_runs() {
  const std::size_t bytes = vertices.size() * sizeof(Vertex);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  if (bytes > vbo_capacity) {
    vbo_capacity = std::max(bytes, 2 * vbo_capacity);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vbo_capacity), nullptr, GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), vertices.data());
  check_gl("glBufferSubData");

  if (std::any_of(runs.begin(), runs.end(), [](const Run& r) { return r.depth && r.count > 0; }))
    ensure_depth();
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

// The bytes glClear leaves in the read-back buffer for the current clear colour (GL's own
// float-to-unorm conversion), so that the image can be filled with the background on the
// CPU: the whole buffer cleared and one pixel read, once per colour (a scissored clear
// would cost llvmpipe a shader compilation).
std::uint32_t Renderer::Impl::background_pixel() {
  GLfloat c[4] = {};
  glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
  if (probed && std::equal(c, c + 4, probed_colour)) return probed_pixel;
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
  glClear(GL_COLOR_BUFFER_BIT);
  std::uint8_t px[4] = {};
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  check_gl("glReadPixels (the background)");
  std::copy(c, c + 4, probed_colour);
  std::memcpy(&probed_pixel, px, sizeof px);
  probed = true;
  return probed_pixel;
}

// Multisampled: the shapes are drawn, and only the touched tiles resolved and read back;
// the rest of the image is the background, filled on the CPU.
void Renderer::Impl::draw_multisampled(ImageRgba8& image) {
  const int w = options.width;
  const std::uint32_t bg = background_pixel();
  {
    auto* p = reinterpret_cast<std::uint32_t*>(image.pixels.data());
    std::fill(p, p + image.pixels.size() / 4, bg);
  }
  if (vertices.empty() || rects.empty()) return;  // every triangle is off the image

  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
  glClear(GL_COLOR_BUFFER_BIT);
  check_gl("glClear");
  upload_and_draw_runs();

  // Resolve the touched tiles into the read-back buffer and read them (GL's row 0 is the
  // image's top row: see the vertex shader).
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
  for (const Rect& r : rects) {
    glBlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }
  check_gl("glBlitFramebuffer");
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, w);
  for (const Rect& r : rects) {
    std::uint8_t* first = image.pixels.data() + 4 * (static_cast<std::size_t>(r.y0) * w + r.x0);
    glReadPixels(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0, GL_RGBA, GL_UNSIGNED_BYTE, first);
  }
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  check_gl("glReadPixels");
}

// Single-sampled: the whole image is cleared, drawn and read back.
void Renderer::Impl::draw_single_sampled(ImageRgba8& image) {
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
  glClear(GL_COLOR_BUFFER_BIT);
  check_gl("glClear");
  if (!vertices.empty() && !rects.empty()) upload_and_draw_runs();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, options.width, options.height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
  check_gl("glReadPixels");
}

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>(options)) {}

Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

int Renderer::width() const { return impl_->options.width; }

int Renderer::height() const { return impl_->options.height; }

double Renderer::label_width(const std::string& text, double size) {
  return impl_->text.advance(text, size);
}

ImageRgba8 Renderer::draw(const Scene& scene) {
  ImageRgba8 image;
  draw(scene, image);
  return image;
}

void Renderer::draw(const Scene& scene, ImageRgba8& image) {
  Impl& s = *impl_;
  const int w = s.options.width;
  const int h = s.options.height;
  const PixelMap map = pixel_map(scene.view, w, h);
  if (!finite(scene.background)) {
    throw std::invalid_argument("Renderer::draw: the background colour is not finite");
  }
  s.tessellate(scene, map);
  if (!s.gl.is_current()) s.gl.make_current();
  bind_gl_functions(s.fns);  // another Renderer on this thread may have bound its own

  const Color bg = clamped(scene.background);
  glClearColor(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);
  image.width = w;
  image.height = h;
  image.pixels.resize(4 * static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  if (s.multisampled) {
    s.draw_multisampled(image);
  } else {
    s.draw_single_sampled(image);
  }

  // Straight alpha again where the background let some through.
  if (bg.a < 1.0f) {
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
      std::uint8_t* p = image.pixels.data() + i;
      if (p[3] == 0 || p[3] == 255) continue;
      for (int c = 0; c < 3; ++c) {
        p[c] = static_cast<std::uint8_t>(std::min(255, (p[c] * 255 + p[3] / 2) / p[3]));
      }
    }
  }

  // Labels last, in order.
  for (const Label* label : s.labels) s.text.draw(*label, image);
}

}  // namespace fingergait::render
