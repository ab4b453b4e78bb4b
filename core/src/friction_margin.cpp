// The critical friction coefficient (friction_margin.h): the sign changes of the TSP
// polynomials as candidates, the exact test to choose among them and to confirm.
#include "fingergait/core/friction_margin.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/wrench.h"

namespace fingergait {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();
// A candidate r is confirmed at r·(1 ± kHalfWidth): the bracket is 2^−30 r < 1e-9 r wide.
constexpr double kHalfWidth = 0x1.0p-31;
// The bisection stops when its bracket is this narrow relative to its lower end.
constexpr double kWidth = 1e-9;

double det3(const Vec3& a, const Vec3& b, const Vec3& c) { return a.cross(b).dot(c); }

// The verdict force_closure(W(μ)) for the contacts' edge wrenches at μ, formed by
// edge_wrenches exactly as grasp_map forms them.
class Verdict {
 public:
  Verdict(std::span<const Vec2> p, std::span<const Vec2> t, std::span<const Vec2> n)
      : p_(p), t_(t), n_(n), w_(2 * p.size()) {
    FINGERGAIT_DEMAND(t.size() == p.size() && n.size() == p.size());
  }
  bool operator()(double mu) {
    for (std::size_t i = 0; i < p_.size(); ++i) {
      const EdgeWrenches e = edge_wrenches(p_[i], t_[i], n_[i], mu);
      w_[2 * i] = e.plus;
      w_[2 * i + 1] = e.minus;
    }
    return force_closure(w_);
  }

 private:
  std::span<const Vec2> p_, t_, n_;
  std::vector<Wrench> w_;
};

// c[0] + c[1] x + c[2] x² + c[3] x³ and its derivative, by Horner's rule.
using Cubic = std::array<double, 4>;
double value(const Cubic& c, double x) { return ((c[3] * x + c[2]) * x + c[1]) * x + c[0]; }
double slope(const Cubic& c, double x) { return (3.0 * c[3] * x + 2.0 * c[2]) * x + c[1]; }

// The real roots of a cubic c3 ≠ 0 by the closed form (the trigonometric one for three real
// roots, Cardano's for one): starting points for Newton's method, not results.
int closed_form_roots(const Cubic& c, std::array<double, 3>& roots) {
  const double a = c[2] / c[3], b = c[1] / c[3], d = c[0] / c[3];
  const double q = (a * a - 3.0 * b) / 9.0;
  const double r = (2.0 * a * a * a - 9.0 * a * b + 27.0 * d) / 54.0;
  const double shift = a / 3.0;
  if (r * r < q * q * q) {
    const double theta = std::acos(std::clamp(r / std::sqrt(q * q * q), -1.0, 1.0));
    const double scale = -2.0 * std::sqrt(q);
    roots[0] = scale * std::cos(theta / 3.0) - shift;
    roots[1] = scale * std::cos((theta + kTwoPi) / 3.0) - shift;
    roots[2] = scale * std::cos((theta - kTwoPi) / 3.0) - shift;
    return 3;
  }
  const double big = -std::copysign(std::cbrt(std::abs(r) + std::sqrt(r * r - q * q * q)), r);
  roots[0] = big + (big != 0.0 ? q / big : 0.0) - shift;
  return 1;
}

// The root of c in (lo, hi), where c is monotone and c(lo), c(hi) have opposite signs:
// Newton's method from x, kept inside the shrinking bracket by bisection.
double refine_root(const Cubic& c, double lo, double hi, bool negative_at_lo, double x) {
  FINGERGAIT_ASSERT(lo < hi);
  if (!(x > lo && x < hi)) x = lo + 0.5 * (hi - lo);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double f = value(c, x);
    // Horner's rounding error is below 6ε Σ |c_r| |x|^r: a smaller value has no sign.
    const double ax = std::abs(x);
    const double noise =
        6.0 * kEps *
        (((std::abs(c[3]) * ax + std::abs(c[2])) * ax + std::abs(c[1])) * ax + std::abs(c[0]));
    if (std::abs(f) <= noise) return x;
    ((f < 0.0) == negative_at_lo ? lo : hi) = x;
    const double d = slope(c, x);
    double next = d != 0.0 ? x - f / d : x;
    if (!(next > lo && next < hi)) {
      next = lo + 0.5 * (hi - lo);
      if (!(next > lo && next < hi)) return x;  // lo and hi adjacent
    } else if (std::abs(next - x) <= 1e-14 * std::abs(x)) {
      return next;  // a Newton step this small has converged as far as rounding allows
    }
    x = next;
  }
  return x;
}

// Appends |x| for the points x of (−hi, hi) \ {0} where the cubic c changes sign: the sign
// changes in (0, hi) of c(μ) and of c(−μ). They are found on the pieces between the zeros
// of c' (and 0), with the closed-form roots as starting points; a breakpoint where c is
// exactly zero is appended too (a spare candidate costs a little time, a missing one the
// bisection fallback).
void sign_changes(const Cubic& c, double hi, std::vector<double>& out) {
  int degree = 3;
  while (degree > 0 && c[static_cast<std::size_t>(degree)] == 0.0) --degree;
  if (degree == 0) return;  // constant: no sign change
  std::array<double, 5> breaks{};
  std::size_t count = 0;
  breaks[count++] = -hi;
  breaks[count++] = 0.0;
  const auto add_break = [&](double x) {
    FINGERGAIT_ASSERT(count + 1 < breaks.size());  // room for hi after it
    if (x > -hi && x < hi && x != 0.0) breaks[count++] = x;
  };
  std::array<double, 3> guess{};
  int guesses = 0;
  if (degree == 3) {
    // c' = 3c3 x² + 2c2 x + c1, solved without cancellation.
    const double qa = 3.0 * c[3], qb = 2.0 * c[2], qc = c[1];
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc > 0.0) {
      const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
      add_break(q / qa);
      add_break(qc / q);
    }
    guesses = closed_form_roots(c, guess);
  } else if (degree == 2) {
    add_break(-c[1] / (2.0 * c[2]));
  }
  breaks[count++] = hi;
  for (std::size_t k = 1; k < count; ++k)  // insertion sort of at most five
    for (std::size_t l = k; l > 0 && breaks[l - 1] > breaks[l]; --l)
      std::swap(breaks[l - 1], breaks[l]);
  double f_lo = value(c, breaks[0]);
  for (std::size_t k = 1; k < count; ++k) {
    const double lo = breaks[k - 1], up = breaks[k];
    const double f_hi = value(c, up);
    if (f_lo == 0.0 && k > 1 && lo != 0.0) out.push_back(std::abs(lo));
    if ((f_lo < 0.0 && f_hi > 0.0) || (f_lo > 0.0 && f_hi < 0.0)) {
      double start = lo + 0.5 * (up - lo);
      for (int g = 0; g < guesses; ++g)
        if (guess[static_cast<std::size_t>(g)] > lo && guess[static_cast<std::size_t>(g)] < up)
          start = guess[static_cast<std::size_t>(g)];
      const double root = refine_root(c, lo, up, f_lo < 0.0, start);
      if (root != 0.0) out.push_back(std::abs(root));
    }
    f_lo = f_hi;
  }
}

// The sign changes in (0, mu_hi) of every TSP of W(μ), sorted, without repeats.
std::vector<double> candidates(std::span<const Vec3> a, std::span<const Vec3> b, double mu_hi) {
  const std::size_t m = a.size();
  std::vector<double> out;
  // det[w_i^+, w_i^-, w_k^s] = −2μ (det[A_i, B_i, A_k] + s μ det[A_i, B_i, B_k]): one sign
  // change at |α / β| (for the s with −s α / β > 0).
  for (std::size_t i = 0; i < m; ++i) {
    const Vec3 ab = a[i].cross(b[i]);
    for (std::size_t k = 0; k < m; ++k) {
      if (k == i) continue;
      const double alpha = ab.dot(a[k]), beta = ab.dot(b[k]);
      if (alpha == 0.0 || beta == 0.0) continue;
      const double r = std::abs(alpha / beta);
      if (r < mu_hi) out.push_back(r);
    }
  }
  // det[A_i + s_i μ B_i, A_j + s_j μ B_j, A_k + s_k μ B_k]: the cubic c(μ) with s_i = +1 for
  // each (s_j, s_k); c(−μ) is the pattern with every sign flipped, so sign_changes, which
  // covers (−mu_hi, mu_hi), finds the sign changes of all eight.
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j)
      for (std::size_t k = j + 1; k < m; ++k) {
        // d[xyz]: det[X_i, Y_j, Z_k] with X, Y, Z = A (bit 0) or B (bit 1).
        std::array<double, 8> d{};
        for (int bits = 0; bits < 8; ++bits)
          d[static_cast<std::size_t>(bits)] =
              det3((bits & 4) ? b[i] : a[i], (bits & 2) ? b[j] : a[j], (bits & 1) ? b[k] : a[k]);
        for (const double sj : {1.0, -1.0})
          for (const double sk : {1.0, -1.0}) {
            const Cubic c{d[0b000], d[0b100] + sj * d[0b010] + sk * d[0b001],
                          sj * d[0b110] + sk * d[0b101] + sj * sk * d[0b011], sj * sk * d[0b111]};
            sign_changes(c, mu_hi, out);
          }
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Bisection on the exact test between below (not force-closure, or 0) and above
// (force-closure), halving the bit pattern of the doubles: r with the bracket's width
// ≤ kWidth · r, or the lower end once the ends are adjacent doubles.
double bisect(Verdict& fc, double below, double above) {
  FINGERGAIT_DEMAND(below >= 0.0 && below < above);
  for (;;) {
    if (above - below <= kWidth * below) return below + 0.5 * (above - below);
    const std::uint64_t lo = std::bit_cast<std::uint64_t>(below);
    const std::uint64_t hi = std::bit_cast<std::uint64_t>(above);
    if (hi - lo <= 1) return below;
    const double mid = std::bit_cast<double>(lo + (hi - lo) / 2);
    (fc(mid) ? above : below) = mid;
  }
}

void require_finite(const Vec2& v) {
  if (!v.allFinite()) throw std::invalid_argument("mu_critical: non-finite contact geometry");
}

}  // namespace

double mu_critical(std::span<const Vec2> p_O, std::span<const Vec2> t_O, std::span<const Vec2> n_O,
                   double mu_hi) {
  if (t_O.size() != p_O.size() || n_O.size() != p_O.size())
    throw std::invalid_argument("mu_critical: p, t and n differ in length");
  for (std::size_t i = 0; i < p_O.size(); ++i) {
    require_finite(p_O[i]);
    require_finite(t_O[i]);
    require_finite(n_O[i]);
  }
  if (!(std::isfinite(mu_hi) && mu_hi > 0.0))
    throw std::invalid_argument("mu_critical: mu_hi must be finite and positive");
  const std::size_t m = p_O.size();
  if (m < 2) return kInf;

  // w^±(μ) = A ± μ B.
  std::vector<Vec3> a(m), b(m);
  for (std::size_t i = 0; i < m; ++i) {
    a[i] = Vec3(n_O[i].x(), n_O[i].y(), cross2(p_O[i], n_O[i]));
    b[i] = Vec3(t_O[i].x(), t_O[i].y(), cross2(p_O[i], t_O[i]));
  }
  // c_0 = 0 < c_1 < … < c_K, and test points s_j strictly between c_j and c_{j+1}, s_K =
  // mu_hi. The verdict is false at μ = 0 (or it is checked below) and taken as true beyond
  // s_K; the first true s_j brackets c_j, and none means +∞.
  std::vector<double> c = candidates(a, b, mu_hi);
  c.insert(c.begin(), 0.0);
  const std::ptrdiff_t last = static_cast<std::ptrdiff_t>(c.size()) - 1;
  const auto test_point = [&](std::ptrdiff_t j) {
    const std::size_t k = static_cast<std::size_t>(j);
    return j < last ? c[k] + 0.5 * (c[k + 1] - c[k]) : mu_hi;
  };
  Verdict fc(p_O, t_O, n_O);
  std::ptrdiff_t false_at = -1, true_at = last + 1;
  while (true_at - false_at > 1) {
    const std::ptrdiff_t mid = false_at + (true_at - false_at) / 2;
    (fc(test_point(mid)) ? true_at : false_at) = mid;
  }
  if (true_at > last) return kInf;  // W(mu_hi) is not force-closure
  double below = true_at == 0 ? 0.0 : test_point(true_at - 1);
  double above = test_point(true_at);
  const double r = c[static_cast<std::size_t>(true_at)];
  if (r == 0.0) {
    // Force-closure from μ = 0 on, or on (0, s_0] only. W(0) has the positive span of its
    // distinct wrenches A_i (w_i^± = A_i bit for bit at μ = 0), which from 4 contacts on
    // may be force-closure; up to 3 never.
    if (m >= 4 && force_closure(a)) return 0.0;
    // Force-closure at the least positive double: the bisection below would halve its way
    // through the subnormals (60-odd exact tests of wrenches there) to its lower end, 0.
    if (fc(std::numeric_limits<double>::denorm_min())) return 0.0;
  } else {
    // Confirm c_j by the exact test just above and just below it.
    const double up = r * (1.0 + kHalfWidth), down = r * (1.0 - kHalfWidth);
    const bool fc_up = fc(up);
    if (fc_up && !fc(down)) return r;
    // Tighten the bracket with what was learnt (each verdict where it is consistent).
    if (fc_up) {
      if (down > below && down < above) above = down;
    } else if (up > below && up < above) {
      below = up;
    }
  }
  return bisect(fc, below, above);
}

double mu_critical(const Curve& curve, std::span<const double> u, double mu_hi) {
  std::vector<Vec2> p, t, n;
  p.reserve(u.size());
  t.reserve(u.size());
  n.reserve(u.size());
  for (const double ui : u) {
    if (!std::isfinite(ui)) throw std::invalid_argument("mu_critical: non-finite parameter");
    p.push_back(curve.point(ui));
    t.push_back(curve.tangent(ui));
    n.emplace_back(-t.back().y(), t.back().x());
  }
  return mu_critical(p, t, n, mu_hi);
}

}  // namespace fingergait
