// Fig. 7 — the contact trajectory of a three-finger run in C_3 over its FC-2 regions, in
// Fig. 6's 3-D view (atlas_figure.h: same camera, layout and axes), drawn over an atlas of
// the run's curve and μ that the caller computes (core/atlas.h: compute_atlas, three fingers,
// the whole volume; run and render take kCspaceAtlasRes), its voxels mixed with white by
// `lighten` so the path stands out.
//
// The path. Row r's point is (u1, u2, u3) mod 2π, where a finger that is not touching
// holds the u of its last contact (before its first contact: the u of its first contact;
// a finger that never touches: 0). Consecutive points are joined by the shorter way round
// the torus along each coordinate; where that crosses a face of the cube the line is
// broken there and goes on from the opposite face. A finger that touches again at another
// u than the one it holds (it was lifted and placed elsewhere), or whose u changes by more
// than jump_threshold between two rows in touch, makes a gait jump: the segment from the
// previous point to the new one is drawn as separate dashes (each a Polyline item), with
// a hollow marker at the lift and a filled one at the new contact (Disk items). Every
// other segment is solid, joined into Polyline pieces coloured by the fingers in touch in
// both of its rows (a new piece where that set changes, at a jump or at a wrap).
//
// The legend, right of the cube: the kinds of piece present, the gait jumps, the region
// types; under it each roll (a piece along which two fingers or more touch) again, in a box
// of its own, magnified to fill it (in the cube a roll is a few pixels long), numbered in
// order with its magnification against the cube, as many as fit, three to a row.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "fingergait/core/atlas.h"
#include "fingergait/core/curve.h"
#include "fingergait/figures/atlas_figure.h"
#include "fingergait/sim/trajectory.h"

namespace fingergait::figures {

// N of the atlas that `fingergait run` and `render` draw Fig. 7 over.
inline constexpr int kCspaceAtlasRes = 64;

struct CspaceOptions {
  int width = 960;
  int height = 720;
  std::size_t max_faces = 8000;  // as AtlasFigureOptions
  float lighten = 0.7f;          // voxel colours mixed with white, 0 … 1
  double jump_threshold = 0.5;   // rad: a larger step of a touching finger's u is a jump
};

struct CspacePiece {
  std::size_t item = 0;      // its Polyline in scene.items
  unsigned touching = 0;     // bit i: finger i + 1 in touch along it
  std::vector<Vec3> points;  // its points in [0, 2π]³; the Polyline's are their c3_project
};

struct CspaceJump {
  int finger = 0;                        // 0-based: the finger that moved
  std::size_t row = 0;                   // the row where it touches again
  Vec3 from, to;                         // the lift point and the new point, in [0, 2π)³
  std::vector<std::size_t> dashes;       // Polyline items
  std::array<std::size_t, 2> markers{};  // Disk items at from and at to
};

struct CspaceFigure {
  AtlasFigure figure;  // scene, size, the voxel faces [cells_begin, cells_end), subsample
  std::vector<CspacePiece> pieces;
  std::vector<CspaceJump> jumps;
};

// `atlas`: compute_atlas(curve, mu, request) with request.fingers = 3 and no slice. Throws
// std::invalid_argument for an image smaller than 320 × 240, an atlas that is not an
// (N, N, N) volume, no rows, a row that does not have 3 contacts, or a non-finite u of a
// touching contact.
CspaceFigure cspace_figure(const Curve& curve, double mu, const Atlas& atlas,
                           const std::vector<sim::TrajectoryRow>& rows,
                           const CspaceOptions& options = {});

}  // namespace fingergait::figures
