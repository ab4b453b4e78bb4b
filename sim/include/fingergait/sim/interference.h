// Interference: the clearance between every pair of bodies that must not touch, by Box2D
// 2.4's GJK distance (clearance.h).
//
// Bodies (model.h). Finger i has four bodies: links 1, 2, 3, each the rectangle of
// link_width centred on the axis from joint j to joint j + 1, and the tip, the disk of
// tip_radius centred at the distal end of link 3. The object is the convex region bounded
// by the curve p_O(u).
//
// Pairs checked by check():
//   * every finger's links 1, 2, 3 and tip against the object, except the tip of a finger
//     that is touching (it touches the object at its contact by design);
//   * for every two different fingers, each of the 4 bodies of one against each of the 4 of
//     the other (16 pairs);
//   * only when model.self_interference is set, three pairs of every finger against itself:
//     its tip against its own link 1, its tip against its own link 2, and its link 1 against
//     its own link 3 (named "finger 1 tip / finger 1 link 2", "finger 1 link 1 / finger 1
//     link 3"). The other pairs of one finger are never checked: adjacent links share a
//     joint, link 2 shares one with each of links 1 and 3, and the tip is fixed to link 3;
//     the fold limit keeps adjacent links apart instead (model.h: kFoldLimit, hand.h:
//     joint_range).
// With n fingers and k touching tips that makes 4n − k body–object pairs,
// 16 n(n − 1)/2 body–body pairs and, with self-interference, 3n self pairs.
// check_finger(i) counts 4 − [touching i] body–object pairs, 16 (n − 1) body–body pairs and,
// with self-interference, finger i's 3 self pairs. The self pairs are culled and queried
// like the others; without self-interference nothing of them is computed.
//
// The object as convex pieces. The curve is convex, so the CIRCUMSCRIBED polygon whose
// edges lie on the tangent lines at parameters u_0 < … < u_{N−1} (vertex v_i = the
// intersection of the tangents at u_i and u_{i+1}) encloses it: clearances measured to the
// pieces are conservative, never larger than the true ones by more than Box2D's float error.
// The samples are chosen by bisection in u, starting from 16 uniform ones: an interval is
// halved while its tangent turns by more than π/4 or its deviation exceeds
// model.curve_tolerance. The deviation of an interval [u_i, u_{i+1}] is the Hausdorff
// distance between the arc and the two tangent segments p(u_i)–v_i–p(u_{i+1}), measured by
// dense sampling (32 points per arc, golden-section refinement): the larger of
//   dist(v_i, arc)  — the farthest boundary point from the curve: the distance to a convex
//                     set is a convex function, 0 at p(u_i), so along a tangent segment it
//                     is largest at v_i;
//   max over arc samples of the distance to the two segments.
// curve_deviation() is the largest over all intervals; the constructor throws
// std::invalid_argument when it cannot be brought within the tolerance with at most
// 4096 pieces. Consecutive samples whose tangents are parallel to within 1e-8 rad are
// merged (their tangent lines coincide), which keeps every vertex strictly convex.
//
// Box2D takes at most 8 vertices per polygon, so the polygon is cut into convex pieces:
//   * boundary caps: runs of up to 6 consecutive edges whose tangent turns by at most π/2
//     in all, closed by the chord between their end vertices (adjacent caps share an end
//     vertex). The caps hold every edge of the polygon and are thin, so their bounding
//     circles are tight;
//   * the inner polygon of the chords' end vertices, cut the same way, recursively, until
//     at most 8 vertices remain (the core piece).
// object_pieces() lists the boundary caps first (boundary_piece_count() of them), then the
// inner pieces; their union is the circumscribed polygon, the pieces overlap only on edges.
// check() queries Box2D only against the caps: a body whose centre lies outside the polygon
// is at the same distance from the polygon as from the caps (the closest point of a convex
// polygon to a point set outside it, or the crossing of its boundary, is on its boundary),
// and a body whose centre lies inside the polygon (an O(log N) angular search about the
// polygon's centroid) overlaps the object: clearance 0, found without a Box2D query.
//
// Culling. Every body and every cap has a bounding circle (a link: its midpoint and half
// its diagonal; the tip: itself; a cap: the midpoint of its chord and its farthest vertex).
// For a pair, |c_a − c_b| − r_a − r_b is a lower bound of its distance, and the distance
// between two points known to lie in the shapes (link midpoint, tip centre minus its
// radius, cap vertex centroid) an upper bound. Pairs whose lower bound exceeds the smallest
// upper bound are dropped, the rest are sorted by lower bound and queried in that order
// until the lower bound reaches the smallest distance found (or it is 0). The result is
// the same minimum as querying every pair (the tests compare with a checker that queries every
// pair: sim/src/interference_testing.h), up to Box2D's float roundoff, since only pairs that cannot
// be closer are skipped.
//
// Accuracy: Box2D computes in float about the first shape's origin (clearance.h): each
// distance carries an error of about 1e-6 relative to the size of the configuration. The
// distance to the true curve lies in [clearance, clearance + curve_deviation()] up to that
// error.
//
// Frames: X_WO is the object's pose; the pieces live in O and the bodies are expressed in O
// for the queries (distances do not depend on the frame).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fingergait/sim/clearance.h"
#include "fingergait/sim/event.h"
#include "fingergait/sim/model.h"

namespace fingergait::sim {

struct ClearanceReport {
  // The least distance over the checked pairs; 0 when two bodies overlap; +∞ when no pair
  // is checked.
  double clearance = 0.0;
  // The closest pair (event.h; as text "finger 2 link 3 / object", "finger 1 tip / finger 3
  // link 2", fingers and links numbered from 1 as in the trajectory columns); none when no
  // pair is checked.
  std::optional<BodyPair> closest;
  int queries = 0;  // Box2D distance calls (each body–cap or body–body query counts one)
  int pairs = 0;    // body–object plus body–body pairs checked, before culling
};

class InterferenceChecker {
 public:
  // Copies the hand geometry and builds the object's pieces once, in O. Throws
  // std::invalid_argument for a missing curve, a tolerance that is not positive and
  // finite, non-positive finger dimensions, or a tolerance that needs more than 4096
  // pieces.
  explicit InterferenceChecker(const Model& model);

  // Every pair listed at the top of this header. q holds one joint triple per finger and
  // touching one flag per finger (a touching finger's tip is not checked against the
  // object). Throws std::invalid_argument on a size mismatch or a non-finite number.
  ClearanceReport check(const Pose2& X_WO, std::span<const std::array<double, 3>> q,
                        const std::vector<bool>& touching) const;

  // Only the pairs that involve finger `finger` (0-based): its bodies against the object
  // (its tip skipped when touching[finger]), against every body of the other fingers and,
  // with model.self_interference, its own 3 self pairs. For the samples of a gait path.
  ClearanceReport check_finger(int finger, const Pose2& X_WO,
                               std::span<const std::array<double, 3>> q,
                               const std::vector<bool>& touching) const;

  // The stated bound: the Hausdorff distance between the true curve and the circumscribed
  // polygon's boundary, measured as described above; ≤ model.curve_tolerance.
  double curve_deviation() const { return curve_deviation_; }

  // The pieces in O (X_WB is the identity): boundary caps first, then inner pieces.
  const std::vector<ConvexPolygon>& object_pieces() const { return pieces_; }
  int boundary_piece_count() const { return boundary_count_; }
  // The circumscribed polygon's vertices in O, counter-clockwise.
  const std::vector<Vec2>& outline() const { return outline_; }

 private:
  struct Circle {
    Vec2 c = Vec2::Zero();
    double r = 0.0;
  };

  // One check's bodies, pair rules and closest pair (interference.cpp).
  struct Query;
  ClearanceReport run(int only_finger, const Pose2& X_WO, std::span<const std::array<double, 3>> q,
                      const std::vector<bool>& touching) const;
  bool inside_outline(const Vec2& p_O) const;

  std::vector<FingerModel> fingers_;
  // The reference that queries every body–cap and body–body pair, for tests.
  friend struct InterferenceTesting;
  InterferenceChecker(const Model& model, bool cull);

  bool cull_ = true;  // skip the pairs that bounding circles prove cannot be the closest
  bool self_interference_ = false;  // Model::self_interference: also the 3 self pairs per finger
  double curve_deviation_ = 0.0;
  std::vector<Vec2> outline_;
  Vec2 centroid_ = Vec2::Zero();
  std::vector<double> outline_angle_;  // polar angle of each outline vertex about centroid_,
                                       // increasing from outline_angle_[0]
  double inner_radius_ = 0.0;          // the disk about centroid_ inside the outline
  double outer_radius_ = 0.0;          // the disk about centroid_ holding the outline
  std::vector<ConvexPolygon> pieces_;
  std::vector<PreparedShape> caps_;  // the boundary caps as Box2D shapes (pose: identity)
  std::vector<Circle> cap_circle_;
  std::vector<Vec2> cap_inner_point_;  // a point of each cap (its vertex centroid)
  int boundary_count_ = 0;
};

}  // namespace fingergait::sim
