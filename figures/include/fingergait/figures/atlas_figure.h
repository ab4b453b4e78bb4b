// The paper's C-space figures as scenes (render/scene.h), built from an atlas (core/atlas.h):
//   Fig. 2 — two fingers: the FC-regions of C_2 shaded on the u1–u2 square [0, 2π]² (the
//            torus with opposite edges identified), the four FC-curves of C_2 drawn from
//            their equations, axes in radians;
//   Fig. 4 — three fingers, a slice at fixed u3: the region types F12, F13, F23, F123 and
//            the gait transition regions (two FC-2 sets at once) in their own colours;
//   Fig. 6 — three fingers, the whole volume: the FC-2 contact regions in C_3, seen in an
//            orthographic 3-D view of the cube [0, 2π]³.
// Fig. 7, the contact trajectory of a run over Fig. 6's view, is cspace_figure.h's.
//
// Layout (every figure). World units are radians: u1 runs right, u2 up (Figs. 2, 4). The
// view is chosen with exactly the image's aspect ratio, so pixel_map(scene.view, width,
// height) maps world to pixels without widening, and cell (i1, i2) of an atlas at
// resolution N covers the world square [i1 h, (i1 + 1) h] × [i2 h, (i2 + 1) h], h = 2π/N,
// with its centre at cell_centre_world(i1, i2, N). Labels (titles, ticks, legend text) are
// placed outside the plotting square; legend swatches lie outside it too. Items in
// [cells_begin, cells_end) of scene.items are the shaded cells; everything after them
// (curves, frame, ticks, legend, labels) is overlay that may cover cells.
//
// FC-curves (Fig. 2). The curves are the zero sets of the C(4, 3) = 4 FC-surface functions
// of C_2 (core/fc_surface.h: fc_surfaces(2), evaluate), equations 4.1 and 4.2 with the
// contacts in either order. Every one of them also vanishes on the diagonal u1 = u2, which
// is not part of C_2 (Δ_12, two contacts at one point), so the function contoured is
//   g(u1, u2) = f(u1, u2) / sin((u2 − u1) / 2),
// which has f's zeros off the diagonal but not the diagonal's simple zero. g is sampled on
// the nodes of a G × G grid over [0, 2π]² (nodes on the diagonal, where g is 0/0, take
// the mean of their neighbours along u2), contoured by marching squares with linear
// interpolation (a saddle cell is split by the sign of its centre's mean value), each
// crossing refined on its grid edge by regula falsi on g through evaluate() to a relative
// residual near rounding, and the segments joined into polylines through shared edges. The
// scene draws each polyline through the fewest of its points (Douglas–Peucker) that keep
// it within 0.2 pixel of the contour.
//
// The 3-D view (Fig. 6). An orthographic camera at azimuth −55°, elevation 24° looks at the
// cube [0, 2π]³ (u3 up). The cells are subsampled into M³ voxels, one cell in k along each
// axis (k the smallest that keeps the faces within max_faces); a voxel is drawn when its
// value has a bit of 1, 2 or 4, coloured by atlas_cell_color (FC-3 cells are left out), and
// only its faces that look towards the viewer and have no drawn neighbour behind them are
// emitted, shaded by their axis. Painter's order: two voxels of one grid whose images
// overlap are separated by a grid plane, and the one on the viewer's side has the larger
// depth e · centre (e towards the viewer), so ascending depth draws back to front. For this
// figure [cells_begin, cells_end) holds the voxel faces.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fingergait/core/atlas.h"
#include "fingergait/core/curve.h"
#include "fingergait/core/fc_surface.h"
#include "fingergait/render/scene.h"

namespace fingergait::figures {

// Colours of the figures. Cells: the FC shade (Fig. 2) and the region types (Fig. 4, 6).
inline constexpr render::Color kAtlasBackground{1.0f, 1.0f, 1.0f, 1.0f};
inline constexpr render::Color kFcShade{0.66f, 0.76f, 0.90f, 1.0f};     // light blue-grey
inline constexpr render::Color kRegionF12{0.94f, 0.55f, 0.20f, 1.0f};   // orange
inline constexpr render::Color kRegionF13{0.35f, 0.70f, 0.35f, 1.0f};   // green
inline constexpr render::Color kRegionF23{0.38f, 0.55f, 0.90f, 1.0f};   // blue
inline constexpr render::Color kRegionF123{0.62f, 0.45f, 0.78f, 1.0f};  // purple
inline constexpr render::Color kRegionGait{0.78f, 0.16f, 0.22f, 1.0f};  // crimson: ≥ 2 FC-2 sets
inline constexpr render::Color kFigureInk{0.0f, 0.0f, 0.0f, 1.0f};      // frame, ticks, text

struct AtlasFigureOptions {
  int width = 960;  // the image the scene is laid out for, in pixels
  int height = 720;
  int curve_grid = 1024;         // G: the FC-curves' contouring grid (Fig. 2), ≥ 8
  std::size_t max_faces = 8000;  // Fig. 6: voxel faces drawn at most (cells subsampled)
};

// One FC-curve of C_2: the zero set of `surface`, as polylines in (u1, u2).
struct FcCurve {
  FcSurface surface;
  std::string legend;  // e.g. "(w1+ × w1−)·w2+ = 0  (4.1)"
  render::Color color;
  std::vector<std::vector<Vec2>> polylines;
};

// A figure and what tests need to find in it.
struct AtlasFigure {
  render::Scene scene;
  int width = 0, height = 0;                   // the image size it is laid out for
  std::size_t cells_begin = 0, cells_end = 0;  // the shaded cells in scene.items
  std::vector<FcCurve> curves;                 // Fig. 2 only
  int subsample = 1;                           // Fig. 6: every k-th cell along each axis
};

// The world position of the centre of cell (i1, i2) at resolution n: (u(i1), u(i2)) with
// u(i) = atlas_cell_u(i, n) = (i + 0.5) 2π / n.
Vec2 cell_centre_world(int i1, int i2, int n);

// The fill of a cell with this atlas value; alpha 0 for a cell that is not drawn.
// 2 fingers: kFcShade for 1. 3 fingers: kRegionF12/F13/F23 for 1/2/4, kRegionF123 for 8,
// kRegionGait for any value with two or more of the bits 1, 2, 4 (a gait transition
// region, Definition 6.2).
render::Color atlas_cell_color(int fingers, std::uint8_t value);

// The four FC-curves of C_2 for this curve and μ, contoured on a G × G grid as described
// above, coloured and named for the legend. Throws std::invalid_argument for G < 8 or μ
// not positive and finite.
std::vector<FcCurve> fc_curves_c2(const Curve& curve, double mu, int grid = 1024);

// The figure of an atlas computed by compute_atlas(curve, mu, request): Fig. 2 for two
// fingers, Fig. 4 for a three-finger slice, Fig. 6 for a three-finger volume. Throws
// std::invalid_argument when the atlas's shape does not fit the request, or for an image
// smaller than 320 × 240.
AtlasFigure atlas_figure(const Curve& curve, double mu, const AtlasRequest& request,
                         const Atlas& atlas, const AtlasFigureOptions& options = {});

// The world position in the 3-D view (Figs. 6, 7: scene coordinates) of the point
// (u1, u2, u3) of C_3.
Vec2 c3_project(const Vec3& u);

}  // namespace fingergait::figures
