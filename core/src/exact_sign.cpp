#include "fingergait/core/exact_sign.h"

#include <gmpxx.h>

#include <array>
#include <climits>
#include <cmath>

#include "exact_sign_internal.h"
#include "exact_sign_testing.h"

namespace fingergait {
namespace {

thread_local std::uint64_t t_exact_calls = 0;

// x = mantissa · 2^exponent with an integer mantissa of at most 53 bits.
struct SplitDouble {
  double mantissa = 0.0;  // an integer-valued double
  int exponent = 0;
};

SplitDouble split(double x) {
  if (x == 0.0) return {};
  int e = 0;
  const double m = std::frexp(x, &e);  // x = m · 2^e, 0.5 ≤ |m| < 1
  return {std::ldexp(m, 53), e - 53};
}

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

}  // namespace

int orient3d_exact(const Vec3& a, const Vec3& b, const Vec3& c) {
  ++t_exact_calls;
  if (internal::in_filter_range(a) && internal::in_filter_range(b) && internal::in_filter_range(c))
    return orient3d_expansion(a, b, c);
  // Scale all nine entries by one power of two so they become integers; the scale is
  // positive and common, so the determinant's sign is unchanged.
  std::array<SplitDouble, 9> s{split(a.x()), split(a.y()), split(a.z()), split(b.x()), split(b.y()),
                               split(b.z()), split(c.x()), split(c.y()), split(c.z())};
  int min_exp = INT_MAX;
  for (const auto& v : s)
    if (v.mantissa != 0.0 && v.exponent < min_exp) min_exp = v.exponent;
  if (min_exp == INT_MAX) return 0;
  std::array<mpz_class, 9> z;
  for (int i = 0; i < 9; ++i) {
    z[i] = mpz_class(s[i].mantissa);
    if (s[i].mantissa != 0.0)
      mpz_mul_2exp(z[i].get_mpz_t(), z[i].get_mpz_t(),
                   static_cast<mp_bitcnt_t>(s[i].exponent - min_exp));
  }
  // det[a b c] = a · (b × c)
  const mpz_class det = z[0] * (z[4] * z[8] - z[5] * z[7]) + z[1] * (z[5] * z[6] - z[3] * z[8]) +
                        z[2] * (z[3] * z[7] - z[4] * z[6]);
  return sgn(det);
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
  return orient3d_exact(a, b, c);
}

int orient3d(const Vec3& a, const Vec3& b, const Vec3& c) {
  if (internal::in_filter_range(a) && internal::in_filter_range(b) &&
      internal::in_filter_range(c)) {
    const int s = internal::tsp_sign_filtered(internal::cross_with_bound_unchecked(a, b), c);
    if (s != 2) return s;
  }
  return orient3d_exact(a, b, c);
}

std::uint64_t test_hooks::exact_fallback_count() { return t_exact_calls; }

}  // namespace fingergait
