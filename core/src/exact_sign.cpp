#include "fingergait/core/exact_sign.h"

#include <array>
#include <cmath>
#include <utility>

#include "exact_sign_internal.h"
#include "exact_sign_testing.h"
#include "fingergait/core/error.h"

namespace fingergait {
namespace {

thread_local std::uint64_t t_exact_calls = 0;

// a + b = x + y exactly, x = fl(a + b) (Knuth's TwoSum; no overflow).
inline void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

// Adds b to the expansion e[0, n) (nonoverlapping, increasing magnitude, no zeros but a lone
// one), in place: Shewchuk's Grow-Expansion with zero elimination. Returns its new length.
int grow(double* e, int n, double b) {
  double q = b;
  int h = 0;
  for (int i = 0; i < n; ++i) {
    double sum = 0.0, err = 0.0;
    two_sum(q, e[i], sum, err);
    q = sum;
    if (err != 0.0) e[h++] = err;
  }
  if (q != 0.0 || h == 0) e[h++] = q;
  return h;
}

// sign(det[a b c]) by expansions, every entry 0 or of magnitude 2^−300 … 2^300: each triple
// product p q r is h1 + l1 + h2 + l2 exactly (p q = h + l, h r = h1 + l1, l r = h2 + l2 by
// fma), none of whose parts underflows (each at least 2^−1006 or 0) or overflows.
int orient3d_expansion(const Vec3& a, const Vec3& b, const Vec3& c) {
  std::array<double, 25> e{};
  int n = 0;
  const auto add = [&](double p, double q, double r, bool negate) {
    const double h = p * q, l = std::fma(p, q, -h);
    const double h1 = h * r, l1 = std::fma(h, r, -h1);
    const double h2 = l * r, l2 = std::fma(l, r, -h2);
    for (const double x : {h1, l1, h2, l2}) n = grow(e.data(), n, negate ? -x : x);
  };
  add(a.x(), b.y(), c.z(), false);
  add(a.x(), b.z(), c.y(), true);
  add(a.y(), b.z(), c.x(), false);
  add(a.y(), b.x(), c.z(), true);
  add(a.z(), b.x(), c.y(), false);
  add(a.z(), b.y(), c.x(), true);
  const double top = e[static_cast<std::size_t>(n - 1)];
  return (top > 0.0) - (top < 0.0);
}

// sign(det[a b c]) for any finite entries, by expansions of scaled terms. Each entry is
// m · 2^e with m ∈ [1/2, 1) (frexp; subnormals too), each nonzero triple product p q r is
// then M · 2^E with M = m_p m_q m_r ∈ [1/8, 1) split exactly into four doubles (as in
// orient3d_expansion, which cannot underflow here) and E = e_p + e_q + e_r. Every part of M
// is an integer multiple of 2^−159 (m_p m_q m_r of 53-bit mantissas), so a nonzero sum of
// terms whose exponents are at least E_low is at least 2^(E_low − 159) in magnitude, while
// the five or fewer terms below it sum to less than 2^(E' + 3), E' the largest of theirs.
// The terms, largest exponent first, are summed in groups whose neighbours' exponents lie
// within kGap bits of each other: the first group whose sum is not zero gives the sign, the
// groups after it lying more than kGap > 159 + 3 bits below its least term. Within a group
// the exponents span at most 5 · kGap bits, so its parts scaled to the group's largest
// exponent stay normal doubles and every step of the sum is exact.
int orient3d_scaled(const Vec3& a, const Vec3& b, const Vec3& c) {
  constexpr int kGap = 170;
  const std::array<const Vec3*, 3> rows{&a, &b, &c};
  std::array<double, 9> m{};
  std::array<int, 9> ex{};
  for (int i = 0; i < 9; ++i) {
    const double x = (*rows[static_cast<std::size_t>(i / 3)])[i % 3];
    FINGERGAIT_DEMAND(std::isfinite(x));
    m[static_cast<std::size_t>(i)] = std::frexp(x, &ex[static_cast<std::size_t>(i)]);
  }
  struct Term {
    std::array<double, 4> parts;
    int exponent;
  };
  std::array<Term, 6> terms{};
  int n = 0;
  // det[a b c] = Σ ± a_i b_j c_k over the permutations (i j k) of (x y z), as in
  // orient3d_expansion; entry (row r, column k) is at 3 r + k.
  const auto add = [&](int i, int j, int k, bool negate) {
    const double p = m[static_cast<std::size_t>(i)], q = m[static_cast<std::size_t>(3 + j)],
                 r = m[static_cast<std::size_t>(6 + k)];
    if (p == 0.0 || q == 0.0 || r == 0.0) return;
    const double h = p * q, l = std::fma(p, q, -h);
    const double h1 = h * r, l1 = std::fma(h, r, -h1);
    const double h2 = l * r, l2 = std::fma(l, r, -h2);
    const double sign = negate ? -1.0 : 1.0;
    terms[static_cast<std::size_t>(n++)] = {{sign * h1, sign * l1, sign * h2, sign * l2},
                                            ex[static_cast<std::size_t>(i)] +
                                                ex[static_cast<std::size_t>(3 + j)] +
                                                ex[static_cast<std::size_t>(6 + k)]};
  };
  add(0, 1, 2, false);
  add(0, 2, 1, true);
  add(1, 2, 0, false);
  add(1, 0, 2, true);
  add(2, 0, 1, false);
  add(2, 1, 0, true);
  // Largest exponent first (an insertion sort of at most six).
  for (int t = 1; t < n; ++t)
    for (int u = t; u > 0 && terms[static_cast<std::size_t>(u - 1)].exponent <
                                 terms[static_cast<std::size_t>(u)].exponent;
         --u)
      std::swap(terms[static_cast<std::size_t>(u - 1)], terms[static_cast<std::size_t>(u)]);
  for (int first = 0; first < n;) {
    int last = first + 1;
    while (last < n && terms[static_cast<std::size_t>(last - 1)].exponent -
                               terms[static_cast<std::size_t>(last)].exponent <=
                           kGap)
      ++last;
    std::array<double, 25> e{};
    int len = 0;
    const int top = terms[static_cast<std::size_t>(first)].exponent;
    for (int t = first; t < last; ++t) {
      const Term& term = terms[static_cast<std::size_t>(t)];
      for (const double x : term.parts)
        if (x != 0.0) len = grow(e.data(), len, std::ldexp(x, term.exponent - top));
    }
    const double largest = len == 0 ? 0.0 : e[static_cast<std::size_t>(len - 1)];
    if (largest != 0.0) return (largest > 0.0) - (largest < 0.0);
    first = last;
  }
  return 0;
}

}  // namespace

int orient3d_exact(const Vec3& a, const Vec3& b, const Vec3& c) {
  ++t_exact_calls;
  if (internal::in_filter_range(a) && internal::in_filter_range(b) && internal::in_filter_range(c))
    return orient3d_expansion(a, b, c);
  return orient3d_scaled(a, b, c);
}

// Where some entry lies below 2^−300 and none above 2^300 (the wrenches A ± μB at the tiny μ
// of core/friction_margin.h's bisection), a product may underflow, with an absolute error of
// at most 2^−1075 besides the relative one Shewchuk's bound covers (sums of subnormals are
// exact). The cross product's two products per component and the dot's three carry at most
// (Σ|c_k| + 1.5) · 2^−1074 · (1 + ε)^4 into det, and as little into perm: the filter's bound
// adds (4 Σ|c_k| + 8) · 2^−1074.
int internal::sign_past_filter(const CrossWithBound& ab, const Vec3& a, const Vec3& b,
                               const Vec3& c) {
  const auto below_ceiling = [](const Vec3& v) {
    return std::fabs(v.x()) <= 0x1p300 && std::fabs(v.y()) <= 0x1p300 &&
           std::fabs(v.z()) <= 0x1p300;  // false for NaN
  };
  if (!(in_filter_range(a) && in_filter_range(b) && in_filter_range(c)) && below_ceiling(a) &&
      below_ceiling(b) && below_ceiling(c)) {
    const double c_abs = std::fabs(c.x()) + std::fabs(c.y()) + std::fabs(c.z());
    const int s = tsp_sign_filtered(ab, c, (4.0 * c_abs + 8.0) * 0x1p-1074);
    if (s != 2) return s;
  }
  return orient3d_exact(a, b, c);
}

CrossWithBound cross_with_bound(const Vec3& a, const Vec3& b) {
  return internal::cross_with_bound_unchecked(a, b);
}

int tsp_sign(const CrossWithBound& ab, const Vec3& a, const Vec3& b, const Vec3& c) {
  if (internal::in_filter_range(a) && internal::in_filter_range(b) &&
      internal::in_filter_range(c)) {
    const int s = internal::tsp_sign_filtered(ab, c);
    if (s != 2) return s;
  }
  return internal::sign_past_filter(ab, a, b, c);
}

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c) {
  const CrossWithBound ab = internal::cross_with_bound_unchecked(a, b);
  if (internal::in_filter_range(a) && internal::in_filter_range(b) &&
      internal::in_filter_range(c)) {
    const int s = internal::tsp_sign_filtered(ab, c);
    if (s != 2) return s;
  }
  return internal::sign_past_filter(ab, a, b, c);
}

std::uint64_t test_hooks::exact_fallback_count() { return t_exact_calls; }

}  // namespace fingergait
