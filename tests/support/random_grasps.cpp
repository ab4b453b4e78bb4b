// Seeded random grasps and wrench sets (see random_grasps.h).
#include "support/random_grasps.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace fingergait::test_support {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Fisher–Yates with uniform_int, so the permutation does not depend on the library.
template <typename T>
void shuffle(Rng& rng, std::vector<T>& v) {
  for (int i = static_cast<int>(v.size()) - 1; i > 0; --i) {
    std::swap(v[static_cast<std::size_t>(i)], v[static_cast<std::size_t>(uniform_int(rng, 0, i))]);
  }
}

Wrench integer_vector(Rng& rng, int lo, int hi) {
  return {static_cast<double>(uniform_int(rng, lo, hi)),
          static_cast<double>(uniform_int(rng, lo, hi)),
          static_cast<double>(uniform_int(rng, lo, hi))};
}

}  // namespace

double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

int uniform_int(Rng& rng, int lo, int hi) {
  if (lo > hi) throw std::invalid_argument("uniform_int: lo > hi");
  const std::uint64_t range = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
  return static_cast<int>(lo + static_cast<std::int64_t>(rng() % range));
}

std::vector<double> random_contacts(Rng& rng, int n, double min_separation) {
  if (n < 1 || !(min_separation >= 0.0) || !(n * min_separation < kTwoPi)) {
    throw std::invalid_argument("random_contacts: need n >= 1 and 0 <= n * separation < 2 pi");
  }
  // n sorted points on a circle shortened by n separations, spread out by i separations,
  // then rotated by a random offset: uniform over the admissible configurations.
  const double free_length = kTwoPi - n * min_separation;
  std::vector<double> x(static_cast<std::size_t>(n));
  for (double& xi : x) xi = free_length * uniform01(rng);
  std::sort(x.begin(), x.end());
  const double offset = kTwoPi * uniform01(rng);
  std::vector<double> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    double ui = offset + x[i] + static_cast<double>(i) * min_separation;
    if (ui >= kTwoPi) ui -= kTwoPi;
    u[i] = ui < kTwoPi ? ui : 0.0;
  }
  shuffle(rng, u);
  return u;
}

double random_mu(Rng& rng, std::span<const double> mus) {
  if (mus.empty()) throw std::invalid_argument("random_mu: empty list");
  return mus[static_cast<std::size_t>(uniform_int(rng, 0, static_cast<int>(mus.size()) - 1))];
}

RandomGrasp random_grasp(Rng& rng, int n, double min_separation, std::span<const double> mus) {
  RandomGrasp g;
  g.q = random_contacts(rng, n, min_separation);
  g.mu = random_mu(rng, mus);
  return g;
}

std::vector<Wrench> ellipse_grasp_map(double a, double b, double mu, std::span<const double> q) {
  std::vector<Wrench> w;
  w.reserve(2 * q.size());
  for (const double u : q) {
    // Contact point, unit tangent and inward normal of the ellipse at u.
    const double px = a * std::cos(u);
    const double py = b * std::sin(u);
    const double dx = -a * std::sin(u);
    const double dy = b * std::cos(u);
    const double len = std::hypot(dx, dy);
    const double tx = dx / len;
    const double ty = dy / len;
    const double nx = -ty;
    const double ny = tx;
    // The two edge forces and their moments about the origin.
    for (const double sign : {1.0, -1.0}) {
      const double fx = nx + sign * mu * tx;
      const double fy = ny + sign * mu * ty;
      w.emplace_back(fx, fy, px * fy - py * fx);
    }
  }
  return w;
}

std::vector<Wrench> random_integer_wrenches(Rng& rng, int m, int lo, int hi) {
  std::vector<Wrench> w(static_cast<std::size_t>(std::max(m, 0)));
  for (Wrench& wi : w) wi = integer_vector(rng, lo, hi);
  return w;
}

std::vector<Wrench> random_boundary_wrenches(Rng& rng, int m) {
  if (m < 4) throw std::invalid_argument("random_boundary_wrenches: need m >= 4");
  // A random integer basis (a, b) of the supporting plane and its normal h = a × b.
  Wrench a;
  Wrench b;
  Wrench h;
  do {
    a = integer_vector(rng, -3, 3);
    b = integer_vector(rng, -3, 3);
    h = a.cross(b);
  } while (h.isZero(0.0));

  // In-plane wrenches: the positive basis a, b, −a − b (times positive integers) plus
  // random integer combinations; the rest strictly on the side h · x > 0.
  const int in_plane = uniform_int(rng, 3, m - 1);
  std::vector<Wrench> w;
  w.reserve(static_cast<std::size_t>(m));
  w.push_back(uniform_int(rng, 1, 3) * a);
  w.push_back(uniform_int(rng, 1, 3) * b);
  w.push_back(uniform_int(rng, 1, 3) * (-a - b));
  while (static_cast<int>(w.size()) < in_plane) {
    w.push_back(uniform_int(rng, -3, 3) * a + uniform_int(rng, -3, 3) * b);
  }
  while (static_cast<int>(w.size()) < m) {
    w.push_back(uniform_int(rng, -3, 3) * a + uniform_int(rng, -3, 3) * b +
                uniform_int(rng, 1, 2) * h);
  }

  // Positive dyadic scalings (1 + k/8) keep the positive span and the exactness.
  for (Wrench& wi : w) wi *= 1.0 + uniform_int(rng, 0, 8) / 8.0;
  shuffle(rng, w);
  return w;
}

std::vector<Wrench> random_coplanar_wrenches(Rng& rng, int m) {
  if (m < 3) throw std::invalid_argument("random_coplanar_wrenches: need m >= 3");
  // Dyadic entries with 11 significant bits: products and small sums stay exact.
  std::vector<Wrench> w(static_cast<std::size_t>(m));
  for (Wrench& wi : w) wi = integer_vector(rng, -1024, 1024) / 1024.0;

  // Replace one wrench by an exact combination of two others.
  const int k = uniform_int(rng, 0, m - 1);
  int i = uniform_int(rng, 0, m - 2);
  if (i >= k) ++i;
  int j = uniform_int(rng, 0, m - 3);
  for (const int taken : {std::min(i, k), std::max(i, k)}) {
    if (j >= taken) ++j;
  }
  int alpha = 0;
  int beta = 0;
  while (alpha == 0) alpha = uniform_int(rng, -3, 3);
  while (beta == 0) beta = uniform_int(rng, -3, 3);
  w[static_cast<std::size_t>(k)] =
      alpha * w[static_cast<std::size_t>(i)] + beta * w[static_cast<std::size_t>(j)];
  return w;
}

}  // namespace fingergait::test_support
