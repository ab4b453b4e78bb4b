#include "fingergait/sim/interference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/sim/hand.h"

namespace fingergait::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kInitialSamples = 16;
constexpr double kMaxIntervalTurn = kPi / 4;  // tangent turn per interval
constexpr double kParallel = 1e-8;            // tangents this close (rad) share a line
constexpr double kMaxCapTurn = kPi / 2;       // tangent turn along one boundary cap
constexpr int kMaxCapEdges = 7;               // 8 vertices, Box2D's limit
constexpr int kMaxPieces = 4096;
constexpr int kMaxOutline = 6 * kMaxPieces;
constexpr int kArcSamples = 32;
constexpr int kMaxDepth = 48;

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

// A tangent sample of the curve: the parameter, the point and the unit tangent.
struct Tangent {
  double u = 0.0;
  Vec2 p = Vec2::Zero();
  Vec2 t = Vec2::Zero();
};

Tangent tangent_at(const Curve& curve, double u) {
  const CurveJet j = curve.jet(u);
  return Tangent{u, j.p, j.d1.normalized()};  // curve.point(u), curve.tangent(u)
}

// The signed angle from direction a to direction b, in (−π, π].
double turn(const Vec2& a, const Vec2& b) { return std::atan2(cross2(a, b), a.dot(b)); }

// The intersection of the tangent lines at a and b (not parallel).
Vec2 tangent_intersection(const Tangent& a, const Tangent& b) {
  const double s = cross2(b.p - a.p, b.t) / cross2(a.t, b.t);
  return a.p + s * a.t;
}

double point_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

// The Hausdorff distance between the arc [a.u, b.u] and the tangent segments a.p–v–b.p,
// by dense sampling (see the header): dist(v, arc), refined by golden-section search about
// the nearest sample, and the largest distance of an arc sample to the segments.
double interval_deviation(const Curve& curve, const Tangent& a, const Tangent& b, const Vec2& v) {
  std::array<Vec2, kArcSamples + 1> arc;
  const double du = (b.u - a.u) / kArcSamples;
  int nearest = 0;
  double nearest_d2 = kInf;
  double to_segments = 0.0;
  for (int j = 0; j <= kArcSamples; ++j) {
    arc[j] = j == 0 ? a.p : j == kArcSamples ? b.p : curve.point(a.u + j * du);
    const double d2 = (arc[j] - v).squaredNorm();
    if (d2 < nearest_d2) {
      nearest_d2 = d2;
      nearest = j;
    }
    to_segments = std::max(to_segments,
                           std::min(point_segment(arc[j], a.p, v), point_segment(arc[j], v, b.p)));
  }

  // Refine dist(v, arc) between the nearest sample's neighbours.
  double lo = a.u + std::max(nearest - 1, 0) * du;
  double hi = a.u + std::min(nearest + 1, kArcSamples) * du;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  auto f = [&](double u) { return (curve.point(u) - v).squaredNorm(); };
  double x1 = hi - g * (hi - lo);
  double x2 = lo + g * (hi - lo);
  double f1 = f(x1);
  double f2 = f(x2);
  for (int it = 0; it < 60 && hi - lo > 1e-15 * (1.0 + std::fabs(hi)); ++it) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    }
  }
  const double to_vertex = std::sqrt(std::min({nearest_d2, f1, f2}));
  return std::max(to_vertex, to_segments);
}

// Appends the tangent samples of [a, b) to out: a first, then those of the halves while
// the interval turns by more than kMaxIntervalTurn or deviates by more than tol.
void refine(const Curve& curve, const Tangent& a, const Tangent& b, double tol, int depth,
            std::vector<Tangent>& out) {
  const double th = turn(a.t, b.t);
  bool split = th > kMaxIntervalTurn;
  if (!split && th >= kParallel) {
    split = interval_deviation(curve, a, b, tangent_intersection(a, b)) > tol;
  }
  if (!split) {
    out.push_back(a);
    if (out.size() > static_cast<std::size_t>(kMaxOutline)) {
      throw std::invalid_argument("InterferenceChecker: curve_tolerance " + format_double(tol) +
                                  " needs more than " + std::to_string(kMaxPieces) + " pieces");
    }
    return;
  }
  if (depth >= kMaxDepth) {
    throw std::invalid_argument("InterferenceChecker: curve_tolerance " + format_double(tol) +
                                " cannot be met (interval too short)");
  }
  const Tangent m = tangent_at(curve, 0.5 * (a.u + b.u));
  refine(curve, a, m, tol, depth + 1, out);
  refine(curve, m, b, tol, depth + 1, out);
}

// The centre and radius of a circle holding all of the points: the better of the vertex
// centroid and the bounding box centre.
void bounding_circle(const std::vector<Vec2>& pts, Vec2& c, double& r) {
  Vec2 mean = Vec2::Zero();
  Vec2 lo = pts[0];
  Vec2 hi = pts[0];
  for (const Vec2& p : pts) {
    mean += p;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  mean /= static_cast<double>(pts.size());
  r = kInf;
  for (const Vec2& cand : {mean, Vec2(0.5 * (lo + hi))}) {
    double rc = 0.0;
    for (const Vec2& p : pts) rc = std::max(rc, (p - cand).norm());
    if (rc < r) {
      r = rc;
      c = cand;
    }
  }
}

// One body of a finger, expressed in O: its shape, its bounding circle, a point inside it
// and, for the tip, its radius (so |point_a − point_b| − radius_a − radius_b bounds the
// distance from above).
struct Body {
  PreparedShape shape;
  Vec2 centre = Vec2::Zero();  // of the bounding circle; inside the body
  double bound = 0.0;          // bounding circle radius
  double radius = 0.0;         // disk radius, 0 for a link
};

// Body `body` of finger `finger`: links 0, 1, 2 and the tip, 3.
BodyId body_id(int finger, int body) {
  return body == 3 ? BodyId::tip_of(finger) : BodyId::link_of(finger, body);
}

// The checker's argument checks on the hand: every finger's sizes positive and finite.
void check_fingers(const std::vector<FingerModel>& fingers) {
  for (std::size_t f = 0; f < fingers.size(); ++f) {
    const FingerModel& fm = fingers[f];
    const bool ok = fm.link_width > 0.0 && std::isfinite(fm.link_width) && fm.tip_radius > 0.0 &&
                    std::isfinite(fm.tip_radius) &&
                    std::all_of(fm.links.begin(), fm.links.end(),
                                [](double l) { return l > 0.0 && std::isfinite(l); }) &&
                    finite(fm.X_WB.p) && std::isfinite(fm.X_WB.theta);
    if (!ok) {
      throw std::invalid_argument("InterferenceChecker: finger " + std::to_string(f + 1) +
                                  " needs positive finite links, link_width and tip_radius");
    }
  }
}

// The tangents of the circumscribed polygon: samples by bisection from a uniform start, those
// whose tangent lines coincide (parallel tangents of a convex curve) merged.
std::vector<Tangent> outline_tangents(const Curve& curve, double tol) {
  std::vector<Tangent> samples;
  std::vector<Tangent> start;
  for (int i = 0; i <= kInitialSamples; ++i) {
    start.push_back(tangent_at(curve, kTwoPi * i / kInitialSamples));
  }
  for (int i = 0; i < kInitialSamples; ++i) refine(curve, start[i], start[i + 1], tol, 0, samples);
  std::vector<Tangent> kept{samples[0]};
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (turn(kept.back().t, samples[i].t) >= kParallel) kept.push_back(samples[i]);
  }
  while (kept.size() > 3 && turn(kept.back().t, kept.front().t) < kParallel) kept.pop_back();
  if (kept.size() < 3) {
    throw std::invalid_argument("InterferenceChecker: the curve has too few tangents");
  }
  return kept;
}

// The circumscribed polygon of the tangents, into `outline`; returns its largest deviation
// from the curve.
double circumscribe(const Curve& curve, const std::vector<Tangent>& kept,
                    std::vector<Vec2>& outline) {
  const std::size_t n = kept.size();
  double deviation = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Tangent& a = kept[i];
    Tangent b = kept[(i + 1) % n];
    if (i + 1 == n) b.u += kTwoPi;
    const double th = turn(a.t, b.t);
    if (!(th > 0.0) || th > kPi / 2) {
      throw std::invalid_argument("InterferenceChecker: the curve " + curve.spec() +
                                  " is not convex at u = " + format_double(a.u));
    }
    outline.push_back(tangent_intersection(a, b));
    deviation = std::max(deviation, interval_deviation(curve, a, b, outline.back()));
  }
  return deviation;
}

// The piece of the outline with the vertices `ids`, refused unless strictly convex.
ConvexPolygon piece_polygon(const std::vector<Vec2>& outline, const std::vector<int>& ids,
                            const Curve& curve) {
  ConvexPolygon poly;
  for (int id : ids) poly.p_BV.push_back(outline[id]);
  const std::size_t m = poly.p_BV.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2& p0 = poly.p_BV[i];
    const Vec2& p1 = poly.p_BV[(i + 1) % m];
    const Vec2& p2 = poly.p_BV[(i + 2) % m];
    if (!(cross2(p1 - p0, p2 - p1) > 0.0)) {
      throw std::invalid_argument("InterferenceChecker: a piece of " + curve.spec() +
                                  " is not strictly convex");
    }
  }
  return poly;
}

// The convex pieces of the outline (indices into it), each handed to add(ids, boundary): the
// boundary caps first, runs of at most kMaxCapEdges edges turning at most kMaxCapTurn, then
// the polygon of the caps' ends, split the same way, until eight vertices or fewer are left.
template <class AddPiece>
void split_outline(const std::vector<Vec2>& outline, AddPiece&& add) {
  std::vector<int> idx(outline.size());
  for (std::size_t i = 0; i < outline.size(); ++i) idx[i] = static_cast<int>(i);
  bool boundary = true;
  while (true) {
    const int m = static_cast<int>(idx.size());
    if (m <= 8) {
      if (m >= 3) add(idx, boundary);
      break;
    }
    // Runs of edges: [start, end] in positions of idx, end == m meaning idx[0].
    auto exterior = [&](int pos) {
      const Vec2& prev = outline[idx[(pos - 1 + m) % m]];
      const Vec2& here = outline[idx[pos % m]];
      const Vec2& next = outline[idx[(pos + 1) % m]];
      return turn(here - prev, next - here);
    };
    std::vector<std::pair<int, int>> runs;
    for (int s = 0; s < m;) {
      int e = s + 1;
      double run_turn = 0.0;
      while (e < m && e - s < kMaxCapEdges) {
        const double extra = exterior(e);
        if (e - s >= 2 && run_turn + extra > kMaxCapTurn) break;
        run_turn += extra;
        ++e;
      }
      runs.emplace_back(s, e);
      s = e;
    }
    // A last run of one edge joins the previous run or takes an edge from it.
    if (runs.size() >= 2 && runs.back().second - runs.back().first == 1) {
      auto& prev = runs[runs.size() - 2];
      if (prev.second - prev.first < kMaxCapEdges) {
        prev.second = m;
        runs.pop_back();
      } else {
        --prev.second;
        --runs.back().first;
      }
    }
    std::vector<int> inner;
    std::size_t pieces = 0;
    for (const auto& [s, e] : runs) {
      inner.push_back(idx[s]);
      if (e - s < 2) continue;
      std::vector<int> ids;
      for (int p = s; p <= e; ++p) ids.push_back(idx[p % m]);
      add(ids, boundary);
      ++pieces;
    }
    // Every boundary edge is in a cap.
    FINGERGAIT_DEMAND(!boundary || pieces == runs.size());
    idx = std::move(inner);
    boundary = false;
  }
}

}  // namespace

InterferenceChecker::InterferenceChecker(const Model& model) : InterferenceChecker(model, true) {}

InterferenceChecker::InterferenceChecker(const Model& model, bool cull)
    : fingers_(model.fingers), cull_(cull), self_interference_(model.self_interference) {
  if (!model.curve) throw std::invalid_argument("InterferenceChecker: the model has no curve");
  const double tol = model.curve_tolerance;
  if (!(tol > 0.0) || !std::isfinite(tol)) {
    throw std::invalid_argument("InterferenceChecker: curve_tolerance must be positive and finite");
  }
  check_fingers(fingers_);
  const Curve& curve = *model.curve;

  const std::vector<Tangent> kept = outline_tangents(curve, tol);
  const std::size_t n = kept.size();

  // The circumscribed polygon and its measured deviation.
  curve_deviation_ = circumscribe(curve, kept, outline_);
  if (!(curve_deviation_ <= tol)) {
    throw std::invalid_argument("InterferenceChecker: curve_tolerance " + format_double(tol) +
                                " cannot be met (deviation " + format_double(curve_deviation_) +
                                ")");
  }

  // Area centroid, the polar angles about it, and the inner and outer radii.
  double area2 = 0.0;
  Vec2 moment = Vec2::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p0 = outline_[i];
    const Vec2& p1 = outline_[(i + 1) % n];
    const double w = cross2(p0, p1);
    area2 += w;
    moment += w * (p0 + p1);
  }
  centroid_ = moment / (3.0 * area2);
  inner_radius_ = kInf;
  outer_radius_ = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 d = outline_[i] - centroid_;
    const Vec2 e = outline_[(i + 1) % n] - outline_[i];
    outer_radius_ = std::max(outer_radius_, d.norm());
    inner_radius_ = std::min(inner_radius_, cross2(e, -d) / e.norm());
    outline_angle_.push_back(i == 0 ? std::atan2(d.y(), d.x())
                                    : outline_angle_.back() + turn(outline_[i - 1] - centroid_, d));
  }

  // Boundary caps, then the inner polygons, recursively.
  auto add_piece = [&](const std::vector<int>& ids, bool boundary) {
    ConvexPolygon poly = piece_polygon(outline_, ids, curve);
    const std::size_t m = poly.p_BV.size();
    if (boundary) {
      Circle circle;
      bounding_circle(poly.p_BV, circle.c, circle.r);
      Vec2 mean = Vec2::Zero();
      for (const Vec2& p : poly.p_BV) mean += p;
      cap_circle_.push_back(circle);
      cap_inner_point_.push_back(mean / static_cast<double>(m));
      caps_.emplace_back(ConvexShape(poly));
      ++boundary_count_;
    }
    pieces_.push_back(std::move(poly));
  };
  split_outline(outline_, add_piece);
  if (pieces_.size() > static_cast<std::size_t>(kMaxPieces)) {
    throw std::invalid_argument("InterferenceChecker: curve_tolerance " + format_double(tol) +
                                " needs more than " + std::to_string(kMaxPieces) + " pieces");
  }
}

bool InterferenceChecker::inside_outline(const Vec2& p_O) const {
  const Vec2 d = p_O - centroid_;
  const double r2 = d.squaredNorm();
  if (r2 > outer_radius_ * outer_radius_) return false;
  if (r2 < inner_radius_ * inner_radius_) return true;
  // The wedge about the centroid that holds p, then the side of its edge.
  double a = std::atan2(d.y(), d.x());
  const double a0 = outline_angle_.front();
  while (a < a0) a += kTwoPi;
  while (a >= a0 + kTwoPi) a -= kTwoPi;
  const auto it = std::upper_bound(outline_angle_.begin(), outline_angle_.end(), a);
  const std::size_t k = static_cast<std::size_t>(it - outline_angle_.begin()) - 1;
  const Vec2& v0 = outline_[k];
  const Vec2& v1 = outline_[(k + 1) % outline_.size()];
  return cross2(v1 - v0, p_O - v0) >= 0.0;
}

ClearanceReport InterferenceChecker::check(const Pose2& X_WO,
                                           std::span<const std::array<double, 3>> q,
                                           const std::vector<bool>& touching) const {
  return run(-1, X_WO, q, touching);
}

ClearanceReport InterferenceChecker::check_finger(int finger, const Pose2& X_WO,
                                                  std::span<const std::array<double, 3>> q,
                                                  const std::vector<bool>& touching) const {
  if (finger < 0 || finger >= static_cast<int>(fingers_.size())) {
    throw std::invalid_argument("InterferenceChecker::check_finger: no finger " +
                                std::to_string(finger));
  }
  return run(finger, X_WO, q, touching);
}

// One check (run): the bodies in O, the rules of which pairs count, and the closest pair met.
struct InterferenceChecker::Query {
  const InterferenceChecker& checker;
  int only;  // the one finger involved, or −1 for all
  const std::vector<bool>& touching;
  std::vector<Body> bodies;
  ClearanceReport report;
  int best_a = -1;
  int best_b = 0;  // a body index, or −1 for the object

  bool involved(int f) const { return only < 0 || f == only; }
  // A body against the object: its finger involved, and not a tip touching it.
  bool object_pair(int b) const {
    return involved(b / 4) && !(b % 4 == 3 && touching[static_cast<std::size_t>(b / 4)]);
  }
  // Bodies of two different fingers, or (a < b) one of a finger's self pairs: link 1 (0)
  // against link 3 (2) or the tip (3), link 2 (1) against the tip.
  bool body_pair(int a, int b) const {
    if (a / 4 == b / 4) {
      const int ja = a % 4;
      const int jb = b % 4;
      const bool self = (ja == 0 && (jb == 2 || jb == 3)) || (ja == 1 && jb == 3);
      return checker.self_interference_ && involved(a / 4) && self;
    }
    return involved(a / 4) || involved(b / 4);
  }
  int body_count() const { return static_cast<int>(bodies.size()); }
  // Calls visit(a, b) for every body pair that counts (body_pair), a < b: for one finger only,
  // its bodies against the others' and its own self pairs, without passing over the rest.
  template <class Visit>
  void for_each_body_pair(Visit&& visit) const {
    const int nb = body_count();
    if (only < 0) {
      for (int a = 0; a < nb; ++a)
        for (int b = a + 1; b < nb; ++b)
          if (body_pair(a, b)) visit(a, b);
      return;
    }
    const int first = 4 * only;
    for (int a = 0; a < first; ++a)
      for (int b = first; b < first + 4; ++b) visit(a, b);
    for (int a = first; a < first + 4; ++a) {
      for (int b = a + 1; b < first + 4; ++b)
        if (body_pair(a, b)) visit(a, b);
      for (int b = first + 4; b < nb; ++b) visit(a, b);
    }
  }
  void record(double d, int a, int b) {
    if (d < report.clearance) {
      report.clearance = d;
      best_a = a;
      best_b = b;
    }
  }

  void place_bodies(const Pose2& X_WO, std::span<const std::array<double, 3>> q);
  void count_pairs_and_overlaps();
  void query_every_pair();
  void query_culled();
  void name_closest();
};

// Every finger's three links (boxes) and tip (a disk), in O, finger-major.
void InterferenceChecker::Query::place_bodies(const Pose2& X_WO,
                                              std::span<const std::array<double, 3>> q) {
  const Pose2 X_OW = inverse(X_WO);
  bodies.reserve(4 * checker.fingers_.size());
  for (std::size_t f = 0; f < checker.fingers_.size(); ++f) {
    const FingerModel& fm = checker.fingers_[f];
    const FingerKinematics k = forward_kinematics(fm, q[f]);
    for (int j = 0; j < 3; ++j) {
      const Vec2 mid_O = transform(X_OW, 0.5 * (k.joints[j] + k.joints[j + 1]));
      const double hx = 0.5 * fm.links[j];
      const double hy = 0.5 * fm.link_width;
      bodies.push_back(Body{PreparedShape::box(hx, hy, Pose2{mid_O, k.phi[j] + X_OW.theta}), mid_O,
                            std::hypot(hx, hy), 0.0});
    }
    const Vec2 c_O = transform(X_OW, k.tip_centre());
    bodies.push_back(Body{PreparedShape::disk(Vec2::Zero(), fm.tip_radius, Pose2{c_O, 0.0}), c_O,
                          fm.tip_radius, fm.tip_radius});
  }
}

// The pairs counted, and the bodies whose centre is inside the object (an overlap).
void InterferenceChecker::Query::count_pairs_and_overlaps() {
  const int nb = body_count();
  for (int b = 0; b < nb; ++b) {
    if (!object_pair(b)) continue;
    ++report.pairs;
    if (checker.inside_outline(bodies[b].centre)) record(0.0, b, -1);
  }
  for_each_body_pair([&](int, int) { ++report.pairs; });
}

// Every body–cap and body–body query (the reference the culled check must equal).
void InterferenceChecker::Query::query_every_pair() {
  const int nb = body_count();
  for (int b = 0; b < nb; ++b) {
    if (!object_pair(b)) continue;
    for (const PreparedShape& cap : checker.caps_) {
      ++report.queries;
      record(clearance(bodies[b].shape, cap), b, -1);
    }
  }
  for (int a = 0; a < nb; ++a) {
    for (int b = a + 1; b < nb; ++b) {
      if (!body_pair(a, b)) continue;
      ++report.queries;
      record(clearance(bodies[a].shape, bodies[b].shape), a, b);
    }
  }
}

// Lower bounds from bounding circles, the least upper bound from inner points; then the
// queries in order of the lower bound until no pair can be closer.
void InterferenceChecker::Query::query_culled() {
  struct Candidate {
    double lower;
    int a;
    int b;  // a body index, or −1 − k for cap k
  };
  const int nb = body_count();
  const int ncaps = static_cast<int>(checker.caps_.size());
  std::vector<Candidate> cands;
  cands.reserve(64);
  double upper = kInf;
  for (int b = 0; b < nb; ++b) {
    if (!object_pair(b)) continue;
    const Body& body = bodies[b];
    for (int k = 0; k < ncaps; ++k) {
      const Circle& circle = checker.cap_circle_[k];
      // A cap clearly farther than `upper` is passed over before the square root (by a
      // relative margin far above the rounding of the test after it, which decides the rest).
      const double reach = upper + body.bound + circle.r;
      if ((body.centre - circle.c).squaredNorm() > 1.000001 * reach * reach) continue;
      const double lower = (body.centre - circle.c).norm() - body.bound - circle.r;
      if (lower > upper) continue;
      upper = std::min(
          upper, std::max(0.0, (body.centre - checker.cap_inner_point_[k]).norm() - body.radius));
      cands.push_back(Candidate{lower, b, -1 - k});
    }
  }
  // The body pairs (a < b), in any order: `upper` ends as the least upper bound of them all
  // (a pair passed over has lower > upper, so its own upper bound is no less), and the
  // candidates kept are those with lower ≤ upper, sorted below.
  const auto body_body = [&](int a, int b) {
    const double d = (bodies[a].centre - bodies[b].centre).norm();
    const double lower = d - bodies[a].bound - bodies[b].bound;
    if (lower > upper) return;
    upper = std::min(upper, std::max(0.0, d - bodies[a].radius - bodies[b].radius));
    cands.push_back(Candidate{lower, a, b});
  };
  for_each_body_pair(body_body);
  std::erase_if(cands, [&](const Candidate& c) { return c.lower > upper; });
  std::sort(cands.begin(), cands.end(), [](const Candidate& x, const Candidate& y) {
    return x.lower != y.lower ? x.lower < y.lower : (x.a != y.a ? x.a < y.a : x.b < y.b);
  });
  for (const Candidate& c : cands) {
    if (c.lower >= report.clearance || report.clearance == 0.0) break;
    ++report.queries;
    const PreparedShape& other = c.b >= 0 ? bodies[c.b].shape : checker.caps_[-1 - c.b];
    record(clearance(bodies[c.a].shape, other), c.a, c.b >= 0 ? c.b : -1);
  }
}

// The closest pair by name; a self pair names the tip first: "finger 1 tip / finger 1 link 2".
void InterferenceChecker::Query::name_closest() {
  if (best_a < 0) return;
  if (best_b >= 0 && best_b / 4 == best_a / 4 && best_b % 4 == 3) std::swap(best_a, best_b);
  report.closest = BodyPair{body_id(best_a / 4, best_a % 4),
                            best_b < 0 ? BodyId::object() : body_id(best_b / 4, best_b % 4)};
}

ClearanceReport InterferenceChecker::run(int only, const Pose2& X_WO,
                                         std::span<const std::array<double, 3>> q,
                                         const std::vector<bool>& touching) const {
  if (q.size() != fingers_.size() || touching.size() != fingers_.size()) {
    throw std::invalid_argument(
        "InterferenceChecker: need one joint triple and one touching "
        "flag per finger (" +
        std::to_string(fingers_.size()) + ")");
  }
  if (!finite(X_WO.p) || !std::isfinite(X_WO.theta)) {
    throw std::invalid_argument("InterferenceChecker: non-finite object pose");
  }
  for (const auto& qi : q) {
    for (double v : qi) {
      if (!std::isfinite(v)) throw std::invalid_argument("InterferenceChecker: non-finite joint");
    }
  }
  Query query{*this, only, touching, {}, {}, -1, 0};
  query.report.clearance = kInf;
  query.place_bodies(X_WO, q);
  query.count_pairs_and_overlaps();
  if (!cull_)
    query.query_every_pair();
  else if (query.report.clearance > 0.0)
    query.query_culled();
  query.name_closest();
  return query.report;
}

}  // namespace fingergait::sim
