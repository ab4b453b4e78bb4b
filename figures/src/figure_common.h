// What the C-space figures share (private to fingergait::figures): the page that maps world
// to pixels, text and colour helpers, the square's layout and axes (Figs. 2, 4), the
// legend's rows, the title, and the 3-D view of the cube C_3 (Figs. 6, 7). The layout every
// figure follows is described in atlas_figure.h. One file a figure: fig2_two_fingers.cpp,
// fig4_slice.cpp, fig6_volume.cpp, fig7_cspace.cpp; atlas_figure.cpp picks Fig. 2, 4 or 6.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include "fingergait/core/atlas.h"
#include "fingergait/core/curve.h"
#include "fingergait/figures/atlas_figure.h"
#include "fingergait/render/scene.h"

namespace fingergait::figures::internal {

// Appends one item. Constructing the variant in place (rather than moving a temporary
// variant in) also keeps GCC 12's -Wmaybe-uninitialized quiet about the vector's growth.
template <class T>
void add(render::Scene& scene, T&& item) {
  scene.items.emplace_back(std::in_place_type<std::decay_t<T>>, std::forward<T>(item));
}

// The grey of the cube's back edges (Figs. 6, 7).
inline constexpr render::Color kBackEdge{0.55f, 0.55f, 0.58f, 1.0f};

// A digit 0–9 as a subscript ("₁").
std::string sub(int digit);
// x to 6 significant digits (%.6g).
std::string fmt(double x);
// A rough width of text in DejaVu Sans, in pixels: 0.6 em per glyph (UTF-8 code points).
// The labels are centred or right-aligned with it, and a few pixels off is harmless.
double text_width(const std::string& text, double size);
// c with r, g, b scaled by f.
render::Color shaded(render::Color c, float f);
// c with r, g, b mixed with white: x + f (1 − x).
render::Color lightened(render::Color c, float f);
// The axis-aligned rectangle [x0, x1] × [y0, y1] filled with `fill`, no outline.
render::FilledPolygon rect(double x0, double y0, double x1, double y1, render::Color fill);

// The figure's page: world ↔ pixels through pixel_map (the view has the image's aspect, so
// no widening), and helpers that add items in pixel coordinates.
class Page {
 public:
  Page(render::Scene& scene, int width, int height)
      : scene_(scene), width_(width), height_(height) {}

  // Sets the view so that the world rectangle [wx0, wx1] × [wy0, wy1] lands on the pixel
  // rectangle [px0, px1] × [py0, py1] (py0 the top), with equal scales: the world box is
  // fitted into the pixel box and centred in it.
  void fit(double wx0, double wx1, double wy0, double wy1, double px0, double px1, double py0,
           double py1);
  double scale() const { return map_.scale; }
  Vec2 px(const Vec2& world) const { return map_.to_pixel(world); }
  Vec2 world(double x, double y) const {
    return Vec2((x - map_.x0) / map_.scale, (map_.y0 - y) / map_.scale);
  }

  // Text with its baseline's left end at (x, y) pixels; centred on x; or its right end at x.
  void label(double x, double y, const std::string& text, double size,
             render::Color c = kFigureInk);
  void label_centred(double x, double y, const std::string& text, double size);
  void label_right(double x, double y, const std::string& text, double size);
  // A line from a to b and a rectangle [x0, x1] × [y0, y1] (y0 the top), in pixels.
  void line_px(const Vec2& a, const Vec2& b, render::Color c, double width);
  void rect_px(double x0, double y0, double x1, double y1, render::Color fill,
               render::Color outline = {0, 0, 0, 0});

 private:
  render::Scene& scene_;
  int width_, height_;
  render::PixelMap map_;
};

// Pixel layout of every figure, scaled with the image height (s = 1 at 720 pixels): the
// plotting square's left, top and side (Figs. 2, 4) and the legend's left edge.
struct SquareLayout {
  double s = 1.0;  // pixel scale
  double left = 0, top = 0, side = 0;
  double legend_x = 0;
};
SquareLayout square_layout(int width, int height);

// The frame of the square [0, 2π]², its ticks in radians and the axis names (Figs. 2, 4).
void square_axes(Page& page, render::Scene& scene, const SquareLayout& l, const std::string& x_name,
                 const std::string& y_name);

// Figs. 2, 4: fits the view to the square [0, 2π]² and shades the cells of the (N, N) atlas in
// it, each in atlas_cell_color(fingers, value); sets fig.cells_begin and cells_end. Each run
// of equal nonzero values in one row of the array (fixed i1, consecutive i2: contiguous in
// memory, a vertical strip in the figure) is one rectangle, and a run that repeats exactly
// in the next row extends it.
void square_cells(AtlasFigure& fig, Page& page, const SquareLayout& l, int fingers,
                  const Atlas& atlas);

// The title line at the top, centred; a text too long for the image at 20 px (scaled) is
// set smaller so that it stays within the image, 10 px (scaled) from either side.
void title(Page& page, const SquareLayout& l, int width, const std::string& text);

// The object and μ for a title: the spec, a points file by its name alone.
std::string object_text(const Curve& curve, double mu);

// The legend's rows, right of the plot: each at a baseline y (pixels) that the figure
// advances by `row` itself. A swatch is a filled box, a line a stroke; the text follows it.
struct Legend {
  Legend(Page& page, const SquareLayout& l);
  void swatch(double y, render::Color fill, const std::string& text) const;
  void line(double y, render::Color color, double width, const std::string& text) const;
  // A line of the note under the entries, in smaller type.
  void note(double y, const std::string& text) const;

  Page& page;
  const SquareLayout& l;
  const double size, row, sw;  // text size, row height and the swatch's width, in pixels
  const double top;            // the first row's baseline
};

// The FC-2 region types and the gait transition regions as Figs. 6 and 7 name them.
std::array<std::pair<std::uint8_t, std::string>, 4> fc2_region_entries();

// The orthographic view of C_3 (Figs. 6, 7): e points from the cube towards the viewer;
// right and up span the image plane.
struct Camera {
  Vec3 e, right, up;
  explicit Camera(double azimuth, double elevation);
  Vec2 project(const Vec3& p) const { return Vec2(right.dot(p), up.dot(p)); }
};
// Azimuth −55°, elevation 24°.
const Camera& c3_camera();

// The cube of C_3 with its voxels (Figs. 6, 7): fits the view to the projected cube, draws
// its back edges, the voxels (their colours mixed with white by `lighten`, 0 for none), the
// front edges and the axis ticks. Sets fig.cells_begin, cells_end and subsample.
void volume_body(AtlasFigure& fig, Page& page, const SquareLayout& l, const Atlas& atlas,
                 const AtlasFigureOptions& opt, float lighten);

// The figures of atlas_figure(), one file each; the atlas's shape is checked there.
void two_finger_figure(AtlasFigure& fig, const Curve& curve, double mu, const Atlas& atlas,
                       const AtlasFigureOptions& opt);  // Fig. 2: fig2_two_fingers.cpp
void slice_figure(AtlasFigure& fig, const Curve& curve, double mu, double u3, const Atlas& atlas,
                  const AtlasFigureOptions& opt);  // Fig. 4: fig4_slice.cpp
void volume_figure(AtlasFigure& fig, const Curve& curve, double mu, const Atlas& atlas,
                   const AtlasFigureOptions& opt);  // Fig. 6: fig6_volume.cpp

}  // namespace fingergait::figures::internal
