// Smooth closed convex planar curves: the boundary of the grasped object.
//
// A curve is p(u) = [x(u), y(u)]^T in the object frame O, u ∈ S¹ = [0, 2π), periodic,
// traversed counter-clockwise, with dp/du ≠ 0 everywhere. From it (section 2 of the paper):
//   unit tangent   t(u) = p'(u) / |p'(u)|
//   inward normal  n(u) = R(+90°) t(u) = [−t_y, t_x]   (the interior lies to the left of a
//                                                        counter-clockwise curve)
//   curvature      κ(u) = (x' y'' − y' x'') / |p'|³     (> 0 on a strictly convex arc)
//   arc length     s(u0, u1) = ∫_{u0}^{u1} |p'(u)| du
// Every constructor rejects non-finite or non-positive parameters and curves that are not
// convex with InputError.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fingergait/core/types.h"

namespace fingergait {

// p(u), p'(u) and p''(u) at one u.
struct CurveJet {
  Vec2 p;
  Vec2 d1;
  Vec2 d2;
};

class Curve {
 public:
  virtual ~Curve() = default;

  // p(u), p'(u), p''(u) in O. u may be any finite number; it is taken modulo 2π.
  virtual Vec2 point(double u) const = 0;
  virtual Vec2 d1(double u) const = 0;
  virtual Vec2 d2(double u) const = 0;
  // All three at once, equal bit for bit to point(u), d1(u) and d2(u): a curve whose three
  // share costly terms (a superellipse's powers) computes them once.
  virtual CurveJet jet(double u) const { return {point(u), d1(u), d2(u)}; }

  // The canonical SPEC string of the command line, e.g. "ellipse:4,2.5".
  const std::string& spec() const { return spec_; }

  Vec2 tangent(double u) const;
  Vec2 inward_normal(double u) const;
  double curvature(double u) const;
  double speed(double u) const { return d1(u).norm(); }

  // Arc length from u0 to u1 along increasing u (u1 ≥ u0; more than one turn allowed:
  // whole turns count one perimeter each). u1 < u0 gives −arc_length(u1, u0). Computed by
  // adaptive Gauss–Kronrod 7–15 quadrature of |p'|, split at breakpoints(), to ~1e-14
  // relative.
  double arc_length(double u0, double u1) const;
  double perimeter() const { return perimeter_; }
  // The u at arc length s from u0 along increasing u (the inverse of arc_length: the
  // result is not wrapped, arc_length(u0, result) == s). s < 0 walks backwards. Newton's
  // method on arc_length, safeguarded by bisection.
  double parameter_at_arc_length(double u0, double s) const;

  // ρ = max_u |p(u)|: the largest distance from O's origin to the boundary. It scales
  // moments into force units in the quantitative margin (force_closure.h).
  double max_radius() const { return max_radius_; }

  // The numbers that define the curve of its kind (spec() up to the colon): an ellipse's A
  // and B, a circle's R, a superellipse's A, B and P, a spline's points x0, y0, x1, y1, …
  // as given. Two curves are one (the same p(u) at every u: same_curve) when kind and
  // definition are equal; a points SPEC names its file, this its points as read.
  virtual std::vector<double> definition() const = 0;

 protected:
  explicit Curve(std::string spec) : spec_(std::move(spec)) {}
  // Called once by every concrete constructor when the curve is fully set up: checks
  // convexity (throws InputError naming the spec), caches the perimeter and ρ.
  // Convexity here is sampled (4096 points): κ ≥ 0 and the tangent turns exactly once.
  // ρ is the largest sampled |p| refined by golden-section search.
  void finish_construction();
  // The parameters in [0, 2π), sorted, where p'' or a higher derivative may jump (a
  // spline's knots, a superellipse's axes). Quadrature splits there. Read once, by
  // finish_construction.
  virtual std::vector<double> breakpoints() const { return {}; }

 private:
  // ∫ |p'(u)| du over [lo, hi] ⊆ [0, 2π].
  double integrate_speed(double lo, double hi) const;

  std::string spec_;
  std::vector<double> breakpoints_;
  double perimeter_ = 0.0;
  double max_radius_ = 0.0;
};

// Whether a and b are one curve: the same kind and definition (so that every query of the
// one is answered as of the other). Kinds differ where the sets traced coincide:
// circle:2 and ellipse:2,2 are two curves, as are an ellipse and the superellipse of P = 2,
// whose parameters u differ. One points file named by two paths is one curve.
bool same_curve(const Curve& a, const Curve& b);

// u modulo 2π, in [0, 2π). A non-finite u is a broken contract: std::invalid_argument.
double wrap_parameter(double u);

// p(u) = (a cos u, b sin u), a, b > 0: u is the ellipse's angle parameter as in the
// paper's Example 3.2.
std::shared_ptr<const Curve> make_ellipse(double a, double b);
// p(u) = (r cos u, r sin u), r > 0 (Example 6.1).
std::shared_ptr<const Curve> make_circle(double r);
// The superellipse |x/a|^p + |y/b|^p = 1 with 2 ≤ p ≤ 1000 (p < 2 has infinite curvature
// at the axes and is refused, and so is a larger p, a rectangle in all but name), parametrised by
// the polar angle u: p(u) = r(u) (cos u, sin u), r(u) = (|cos u / a|^p + |sin u / b|^p)^(−1/p).
std::shared_ptr<const Curve> make_superellipse(double a, double b, double p);
// The periodic cubic spline through points given counter-clockwise (at least 4, no two
// consecutive equal), with u proportional to the cumulative chord length and scaled to
// [0, 2π). `source` names the input (a file) in error messages and in spec().
// The spline is C² and periodic: knots t_i = 2π c_i / c_n (c_i the cumulative chord
// length), p(t_i) = P_i, one cubic per segment. Refused (InputError): non-finite points,
// coordinates above 1e6 in magnitude, repeated points, clockwise order, a polygon that
// does not turn left at every point or winds more than once, and a spline with
// x'y'' − y'x'' ≤ 0 anywhere (on a cubic segment that is a quadratic in u, so the check is
// exact).
std::shared_ptr<const Curve> make_point_spline(const std::vector<Vec2>& points,
                                               const std::string& source);
// Reads whitespace-separated "x y" lines (blank lines and '#' comments allowed) and builds
// the spline; errors name the file and the line. Refused besides: control bytes (a binary
// file), files over 16 MiB, coordinates above 1e6 in magnitude, a file without points.
std::shared_ptr<const Curve> read_point_spline(const std::string& path);
// The same for the text of a points file; `source` names it in messages and in spec()
// ("points:" + source), as the path does for read_point_spline.
std::shared_ptr<const Curve> parse_point_spline(std::string_view text, const std::string& source);

// Parses a SPEC: "ellipse:A,B", "circle:R", "superellipse:A,B,P", "points:FILE".
std::shared_ptr<const Curve> parse_object_spec(std::string_view spec);

}  // namespace fingergait
