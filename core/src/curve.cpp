// Curve: the differential geometry of section 2 (tangent, inward normal, curvature, arc
// length) and the closed-form shapes: ellipse, circle, superellipse.
#include "fingergait/core/curve.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <vector>

#include "fingergait/core/error.h"

namespace fingergait {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Gauss–Kronrod 7–15 rule on [−1, 1] (QUADPACK qk15): the Kronrod nodes ±x_j, j = 0..7
// (x_7 = 0) with weights w_j; the Gauss 7-point rule uses the odd nodes x_1, x_3, x_5, x_7.
constexpr std::array<double, 8> kKronrodNodes = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr std::array<double, 8> kKronrodWeights = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kGaussWeights = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

// Quadrature pieces are at most this long before adaptive refinement starts, so that a
// coincidental agreement of the two rules on a long piece cannot end the refinement early.
constexpr double kMaxInitialPiece = kPi / 8.0;
// A piece is accepted when the Kronrod and Gauss estimates agree to this relative size;
// the Kronrod estimate is then far more accurate still.
constexpr double kRelativeTolerance = 1e-14;
constexpr int kMaxDepth = 50;
// At most this many rule evaluations per initial piece: a smooth curve needs a few dozen,
// and a near-corner (a superellipse with a huge exponent) would otherwise split down to
// kMaxDepth everywhere, 2^50 pieces. Past the budget a piece's Kronrod estimate is taken.
constexpr int kMaxRulesPerPiece = 1 << 14;

// The largest superellipse exponent: at P = 1000 the corners' radius of curvature is
// already about 1e-3 of the size.
constexpr double kMaxSuperellipseExponent = 1000.0;

// Samples for the convexity check and the search for ρ.
constexpr int kSamples = 4096;

struct RulePair {
  double kronrod;
  double gauss;
};

RulePair gauss_kronrod_15(const Curve& curve, double lo, double hi) {
  const double half = 0.5 * (hi - lo);
  const double mid = 0.5 * (hi + lo);
  const double f_mid = curve.speed(mid);
  double kronrod = kKronrodWeights[7] * f_mid;
  double gauss = kGaussWeights[3] * f_mid;
  for (int j = 0; j < 7; ++j) {
    const double dx = half * kKronrodNodes[j];
    const double f = curve.speed(mid - dx) + curve.speed(mid + dx);
    kronrod += kKronrodWeights[j] * f;
    if (j % 2 == 1) gauss += kGaussWeights[j / 2] * f;
  }
  return {kronrod * half, gauss * half};
}

// `budget` counts down the rule evaluations left for the initial piece.
double adaptive_speed_integral(const Curve& curve, double lo, double hi, int depth, int& budget) {
  const RulePair rules = gauss_kronrod_15(curve, lo, hi);
  --budget;
  const double mid = 0.5 * (lo + hi);
  const bool converged =
      std::abs(rules.kronrod - rules.gauss) <= kRelativeTolerance * std::abs(rules.kronrod);
  if (converged || depth >= kMaxDepth || budget < 2 || !(lo < mid && mid < hi)) {
    return rules.kronrod;
  }
  const double left = adaptive_speed_integral(curve, lo, mid, depth + 1, budget);
  return left + adaptive_speed_integral(curve, mid, hi, depth + 1, budget);
}

std::string format_number(double x) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return std::string(buffer.data(), result.ptr);
}

void require_finite(double u, const char* what) {
  if (!std::isfinite(u)) {
    throw std::invalid_argument(std::string("fingergait::Curve: non-finite ") + what);
  }
}

// Throws InputError naming the spec unless x is finite and > 0.
void require_positive(const std::string& spec, const char* name, double x) {
  if (!(std::isfinite(x) && x > 0.0)) {
    throw InputError("object '" + spec + "': " + name + " must be finite and > 0 (got " +
                     format_number(x) + ")");
  }
}

// p(u) = (a cos u, b sin u).
class Ellipse final : public Curve {
 public:
  Ellipse(double a, double b)
      : Curve("ellipse:" + format_number(a) + "," + format_number(b)), a_(a), b_(b) {
    require_positive(spec(), "A", a_);
    require_positive(spec(), "B", b_);
    finish_construction();
  }

  Vec2 point(double u) const override { return {a_ * std::cos(u), b_ * std::sin(u)}; }
  Vec2 d1(double u) const override { return {-a_ * std::sin(u), b_ * std::cos(u)}; }
  Vec2 d2(double u) const override { return {-a_ * std::cos(u), -b_ * std::sin(u)}; }
  CurveJet jet(double u) const override {
    const double c = std::cos(u);
    const double s = std::sin(u);
    return {{a_ * c, b_ * s}, {-a_ * s, b_ * c}, {-a_ * c, -b_ * s}};
  }
  std::vector<double> definition() const override { return {a_, b_}; }

 private:
  double a_;
  double b_;
};

// p(u) = (r cos u, r sin u).
class Circle final : public Curve {
 public:
  explicit Circle(double r) : Curve("circle:" + format_number(r)), r_(r) {
    require_positive(spec(), "R", r_);
    finish_construction();
  }

  Vec2 point(double u) const override { return {r_ * std::cos(u), r_ * std::sin(u)}; }
  Vec2 d1(double u) const override { return {-r_ * std::sin(u), r_ * std::cos(u)}; }
  Vec2 d2(double u) const override { return {-r_ * std::cos(u), -r_ * std::sin(u)}; }
  CurveJet jet(double u) const override {
    const double c = std::cos(u);
    const double s = std::sin(u);
    return {{r_ * c, r_ * s}, {-r_ * s, r_ * c}, {-r_ * c, -r_ * s}};
  }
  std::vector<double> definition() const override { return {r_}; }

 private:
  double r_;
};

// p(u) = r(u) (cos u, sin u) with r = g^(−1/p), g(u) = |cos u / a|^p + |sin u / b|^p.
// With c = cos u, s = sin u and h = g' / (p g):
//   g' / p   = c s (|s|^(p−2) / b^p − |c|^(p−2) / a^p)
//   g'' / p  = |s|^(p−2) ((p−1) c² − s²) / b^p − |c|^(p−2) (c² − (p−1) s²) / a^p
//   r' = −r h,   r'' = r h² − r h',   h' = g'' / (p g) − p h²
//   p' = r' (c, s) + r (−s, c),   p'' = (r'' − r) (c, s) + 2 r' (−s, c).
// Every power is evaluated after dividing |c|/a and |s|/b by m = max(|c|/a, |s|/b), so
// that a large p neither overflows nor underflows.
class Superellipse final : public Curve {
 public:
  Superellipse(double a, double b, double p)
      : Curve("superellipse:" + format_number(a) + "," + format_number(b) + "," + format_number(p)),
        a_(a),
        b_(b),
        p_(p) {
    require_positive(spec(), "A", a_);
    require_positive(spec(), "B", b_);
    if (!(std::isfinite(p_) && p_ >= 2.0)) {
      throw InputError("object '" + spec() +
                       "': superellipse exponent P must be ≥ 2 (smaller P has infinite "
                       "curvature at the axes)");
    }
    if (p_ > kMaxSuperellipseExponent) {
      throw InputError("object '" + spec() + "': superellipse exponent P must be ≤ " +
                       format_number(kMaxSuperellipseExponent) +
                       " (a larger P is a rectangle with corners no curve model resolves)");
    }
    finish_construction();
  }

  Vec2 point(double u) const override {
    const Vec2 e = direction(u);
    return radial(e).r * e;
  }

  Vec2 d1(double u) const override {
    const Vec2 e = direction(u);
    const Radial q = radial(e);
    return q.r1 * e + q.r * perpendicular(e);
  }

  Vec2 d2(double u) const override {
    const Vec2 e = direction(u);
    const Radial q = radial(e);
    return (q.r2 - q.r) * e + 2.0 * q.r1 * perpendicular(e);
  }

  CurveJet jet(double u) const override {
    const Vec2 e = direction(u);
    const Vec2 e_perp = perpendicular(e);
    const Radial q = radial(e);
    return {q.r * e, q.r1 * e + q.r * e_perp, (q.r2 - q.r) * e + 2.0 * q.r1 * e_perp};
  }

  std::vector<double> definition() const override { return {a_, b_, p_}; }

 protected:
  std::vector<double> breakpoints() const override { return {0.0, 0.5 * kPi, kPi, 1.5 * kPi}; }

 private:
  struct Radial {
    double r;
    double r1;
    double r2;
  };

  // The radial direction e = (cos u, sin u), and e turned by 90°: cos and sin once a point.
  static Vec2 direction(double u) { return {std::cos(u), std::sin(u)}; }
  static Vec2 perpendicular(const Vec2& e) { return {-e.y(), e.x()}; }

  // x^(p−2) for x ∈ [0, 1], equal to std::pow(x, p − 2) bit for bit: one of the two scaled
  // terms is exactly 1. (x·x for P = 4 is not: glibc's pow(x, 2) differs from it in its
  // last bit at rare x.)
  double power_p_minus_2(double x) const {
    if (x == 1.0) return 1.0;
    return std::pow(x, p_ - 2.0);
  }

  // r(u) and its derivatives at the direction e of u.
  Radial radial(const Vec2& e) const {
    const double c = e.x();
    const double s = e.y();
    // Scale the two terms of g so that the larger is 1.
    const double xa = std::abs(c) / a_;
    const double yb = std::abs(s) / b_;
    const double m = std::max(xa, yb);
    const double x = xa / m;
    const double y = yb / m;
    const double xp2 = power_p_minus_2(x);
    const double yp2 = power_p_minus_2(y);
    const double g_scaled = x * x * xp2 + y * y * yp2;
    const double denominator = m * m * g_scaled;
    // r, h = g'/(p g), h' and the derivatives of r.
    const double r = 1.0 / (m * std::pow(g_scaled, 1.0 / p_));
    const double h = c * s * (yp2 / (b_ * b_) - xp2 / (a_ * a_)) / denominator;
    const double g2 = ((p_ - 1.0) * c * c - s * s) * yp2 / (b_ * b_) -
                      (c * c - (p_ - 1.0) * s * s) * xp2 / (a_ * a_);
    const double h1 = g2 / denominator - p_ * h * h;
    return {r, -r * h, r * h * h - r * h1};
  }

  double a_;
  double b_;
  double p_;
};

}  // namespace

bool same_curve(const Curve& a, const Curve& b) {
  if (&a == &b) return true;
  const auto kind = [](const Curve& c) {
    return std::string_view(c.spec()).substr(0, c.spec().find(':'));
  };
  return kind(a) == kind(b) && a.definition() == b.definition();
}

double wrap_parameter(double u) {
  require_finite(u, "curve parameter");
  double w = std::fmod(u, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  if (w >= kTwoPi) w = 0.0;
  FINGERGAIT_DEMAND(w >= 0.0 && w < kTwoPi);
  return w;
}

Vec2 Curve::tangent(double u) const { return d1(u).normalized(); }

Vec2 Curve::inward_normal(double u) const {
  const Vec2 t = tangent(u);
  return {-t.y(), t.x()};
}

double Curve::curvature(double u) const {
  const CurveJet j = jet(u);
  const double speed = j.d1.norm();
  return cross2(j.d1, j.d2) / (speed * speed * speed);
}

double Curve::integrate_speed(double lo, double hi) const {
  // Split [lo, hi] at the breakpoints inside it, then each piece into equal parts no
  // longer than kMaxInitialPiece, and refine each part adaptively.
  double total = 0.0;
  double start = lo;
  auto next = std::upper_bound(breakpoints_.begin(), breakpoints_.end(), lo);
  while (start < hi) {
    double end = hi;
    if (next != breakpoints_.end() && *next < hi) end = *next++;
    const int parts = std::max(1, static_cast<int>(std::ceil((end - start) / kMaxInitialPiece)));
    const double width = (end - start) / parts;
    for (int k = 0; k < parts; ++k) {
      const double a = start + k * width;
      const double b = k + 1 == parts ? end : start + (k + 1) * width;
      int budget = kMaxRulesPerPiece;
      total += adaptive_speed_integral(*this, a, b, 0, budget);
    }
    start = end;
  }
  return total;
}

double Curve::arc_length(double u0, double u1) const {
  require_finite(u0, "arc_length start");
  require_finite(u1, "arc_length end");
  if (u1 < u0) return -arc_length(u1, u0);
  // Whole turns count one perimeter each; the rest starts at u0 modulo 2π and may cross
  // 2π once.
  const double span = u1 - u0;
  double turns = std::floor(span / kTwoPi);
  double rest = span - turns * kTwoPi;
  if (rest < 0.0) rest = 0.0;
  if (rest >= kTwoPi) {
    turns += 1.0;
    rest = 0.0;
  }
  const double a = wrap_parameter(u0);
  const double b = a + rest;
  double length = turns * perimeter_;
  if (b <= kTwoPi) {
    length += integrate_speed(a, b);
  } else {
    length += integrate_speed(a, kTwoPi) + integrate_speed(0.0, b - kTwoPi);
  }
  return length;
}

double Curve::parameter_at_arc_length(double u0, double s) const {
  require_finite(u0, "parameter_at_arc_length start");
  require_finite(s, "parameter_at_arc_length length");
  // Walk in the direction of s's sign; whole perimeters are whole turns.
  const double sign = s < 0.0 ? -1.0 : 1.0;
  const double length = std::abs(s);
  double turns = std::floor(length / perimeter_);
  double rest = length - turns * perimeter_;
  if (rest < 0.0) rest = 0.0;
  if (rest >= perimeter_) {
    turns += 1.0;
    rest = 0.0;
  }
  // Solve L(δ) = rest for δ ∈ [0, 2π], L(δ) the arc length between u0 and u0 + sign δ,
  // by Newton's method inside a shrinking bracket, bisecting when Newton leaves it.
  // L is updated incrementally by the short arc between successive iterates.
  double lo = 0.0;
  double hi = kTwoPi;
  double delta = rest / perimeter_ * kTwoPi;
  double residual =
      rest > 0.0
          ? arc_length(std::min(u0, u0 + sign * delta), std::max(u0, u0 + sign * delta)) - rest
          : 0.0;
  for (int iteration = 0; iteration < 200 && residual != 0.0; ++iteration) {
    if (std::abs(residual) <= 4.0 * kEps * perimeter_) break;
    if (residual > 0.0) {
      hi = delta;
    } else {
      lo = delta;
    }
    double next = delta - residual / speed(u0 + sign * delta);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == delta) break;
    residual += sign * arc_length(u0 + sign * delta, u0 + sign * next);
    const double step = std::abs(next - delta);
    delta = next;
    if (step <= 2.0 * kEps * (std::abs(u0) + delta + 1.0)) break;
  }
  FINGERGAIT_DEMAND(delta >= 0.0 && delta <= kTwoPi);  // inside the bracket [lo, hi]
  return u0 + sign * (turns * kTwoPi + delta);
}

void Curve::finish_construction() {
  breakpoints_ = breakpoints();
  // integrate_speed walks them with upper_bound.
  FINGERGAIT_DEMAND(std::is_sorted(breakpoints_.begin(), breakpoints_.end()));
  const std::string prefix = "object '" + spec_ + "': ";

  // Sample p, p', p'' and refuse non-finite values or a vanishing p'.
  std::vector<Vec2> tangents(kSamples);
  std::vector<double> curvatures(kSamples);
  int farthest = 0;
  double farthest_r2 = -1.0;
  for (int i = 0; i < kSamples; ++i) {
    const double u = kTwoPi * i / kSamples;
    const Vec2 p = point(u);
    const Vec2 v = d1(u);
    const Vec2 a = d2(u);
    if (!p.allFinite() || !v.allFinite() || !a.allFinite()) {
      throw InputError(prefix + "the curve is not finite at u = " + format_number(u));
    }
    const double speed_u = v.norm();
    if (!(speed_u > 0.0)) {
      throw InputError(prefix + "the curve has dp/du = 0 at u = " + format_number(u));
    }
    tangents[i] = v / speed_u;
    curvatures[i] = cross2(v, a) / (speed_u * speed_u * speed_u);
    if (p.squaredNorm() > farthest_r2) {
      farthest_r2 = p.squaredNorm();
      farthest = i;
    }
  }

  // ρ: refine the farthest sample by golden-section search between its neighbours.
  {
    const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
    double lo = kTwoPi * (farthest - 1) / kSamples;
    double hi = kTwoPi * (farthest + 1) / kSamples;
    double x1 = hi - golden * (hi - lo);
    double x2 = lo + golden * (hi - lo);
    double f1 = point(x1).squaredNorm();
    double f2 = point(x2).squaredNorm();
    for (int iteration = 0; iteration < 200 && hi - lo > 4.0 * kEps * (std::abs(lo) + 1.0);
         ++iteration) {
      if (f1 > f2) {
        hi = x2;
        x2 = x1;
        f2 = f1;
        x1 = hi - golden * (hi - lo);
        f1 = point(x1).squaredNorm();
      } else {
        lo = x1;
        x1 = x2;
        f1 = f2;
        x2 = lo + golden * (hi - lo);
        f2 = point(x2).squaredNorm();
      }
    }
    max_radius_ = std::sqrt(std::max({farthest_r2, f1, f2}));
  }

  // Convexity: κ ≥ 0 at every sample (up to rounding, relative to 1/ρ) and the tangent
  // turns by exactly 2π, each step to the left.
  double turning = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double u = kTwoPi * i / kSamples;
    if (curvatures[i] * max_radius_ < -1e-9) {
      throw InputError(prefix + "the curve is not convex (curvature " +
                       format_number(curvatures[i]) + " at u = " + format_number(u) + ")");
    }
    const Vec2& t0 = tangents[i];
    const Vec2& t1 = tangents[(i + 1) % kSamples];
    const double step = std::atan2(cross2(t0, t1), t0.dot(t1));
    if (step < -1e-9) {
      throw InputError(
          prefix + "the curve is not convex (it turns right near u = " + format_number(u) + ")");
    }
    turning += step;
  }
  if (std::abs(turning - kTwoPi) > 1e-6) {
    throw InputError(prefix + "the curve is not a convex counter-clockwise loop (its " +
                     "tangent turns by " + format_number(turning) + " rad, not 2π)");
  }

  perimeter_ = integrate_speed(0.0, kTwoPi);
  FINGERGAIT_DEMAND(std::isfinite(perimeter_) && perimeter_ > 0.0 && max_radius_ > 0.0);
}

std::shared_ptr<const Curve> make_ellipse(double a, double b) {
  return std::make_shared<const Ellipse>(a, b);
}

std::shared_ptr<const Curve> make_circle(double r) { return std::make_shared<const Circle>(r); }

std::shared_ptr<const Curve> make_superellipse(double a, double b, double p) {
  return std::make_shared<const Superellipse>(a, b, p);
}

}  // namespace fingergait
