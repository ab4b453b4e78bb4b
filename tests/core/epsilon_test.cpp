// Tests core/src/epsilon.cpp, the Ferrari–Canny margin ε: against the inradii of polytopes
// worked by hand (a shifted octahedron, a tetrahedron, a cube, the two-finger antipodal grasp
// of a circle), its invariance where the hull does not change, and on random grasps the
// support-function bound ε = min over unit h of max_k h · v_k, sampled.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/types.h"
#include "fingergait/core/wrench.h"
#include "support/lp_force_closure.h"
#include "support/random_grasps.h"

namespace fingergait {
namespace {

const double kSqrt3 = std::sqrt(3.0);

// CO({±e_i} + s e1) is the octahedron |x − s| + |y| + |z| ≤ 1: its facets σ · x = 1 + σ1 s
// (σ ∈ {±1}³) lie at (1 + σ1 s)/√3 from the origin, the nearest at (1 − |s|)/√3.
TEST(Epsilon, ShiftedOctahedron) {
  for (const double s : {0.0, 0.25, -0.6, 0.9}) {
    const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ(), shift = s * x;
    const std::vector<Wrench> w{x + shift,  -x + shift, y + shift,
                                -y + shift, z + shift,  -z + shift};
    EXPECT_NEAR(epsilon_l1(w, 1.0), (1.0 - std::abs(s)) / kSqrt3, 1e-15) << "s = " << s;
  }
}

// The regular tetrahedron (1,1,1), (1,−1,−1), (−1,1,−1), (−1,−1,1): the facet opposite
// (1,1,1) is x + y + z = −1, so ε = 1/√3. The cube (±1, ±1, ±1): ε = 1. Moments (z) are
// divided by ρ: the cube with z-extent ±ρ gives the same 1.
TEST(Epsilon, TetrahedronAndCube) {
  const std::vector<Wrench> tetrahedron{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  EXPECT_NEAR(epsilon_l1(tetrahedron, 1.0), 1.0 / kSqrt3, 1e-15);
  std::vector<Wrench> cube, tall;
  for (const double a : {-1.0, 1.0})
    for (const double b : {-1.0, 1.0})
      for (const double c : {-1.0, 1.0}) {
        cube.emplace_back(a, b, c);
        tall.emplace_back(a, b, 3.5 * c);
      }
  EXPECT_NEAR(epsilon_l1(cube, 1.0), 1.0, 1e-15);
  EXPECT_NEAR(epsilon_l1(tall, 3.5), 1.0, 1e-15);
  // With ρ = 1 the tall box's nearest facets are its x and y faces: still 1; with ρ = 7 its
  // z faces come to 0.5.
  EXPECT_NEAR(epsilon_l1(tall, 1.0), 1.0, 1e-15);
  EXPECT_NEAR(epsilon_l1(tall, 7.0), 0.5, 1e-15);
}

// Two fingers at u = 0 and u = π on the circle of radius R, ρ = R: the edge wrenches in force
// units are (−1, ±μ, ±μ) and (1, ∓μ, ±μ), a tetrahedron whose four facets (normals
// (∓μ, ∓1, ±1)/√(2 + μ²)) all lie at μ/√(2 + μ²) from the origin.
TEST(Epsilon, AntipodalGraspOfACircle) {
  for (const double R : {0.5, 2.0, 30.0}) {
    const auto circle = make_circle(R);
    for (const double mu : {0.1, 0.5, 1.0, 2.5}) {
      const std::vector<Wrench> w = grasp_map(*circle, std::vector<double>{0.0, kPi}, mu);
      EXPECT_NEAR(epsilon_l1(w, circle->max_radius()), mu / std::sqrt(2.0 + mu * mu), 1e-14)
          << "R = " << R << ", μ = " << mu;
    }
  }
}

// Points inside the hull (the origin, midpoints of the wrenches, shrunk copies) and the order
// of the wrenches leave ε as it is; so does a rotation of R³ (ρ = 1: all three coordinates are
// in force units).
TEST(Epsilon, UnchangedWhereTheHullIs) {
  const auto ellipse = make_ellipse(4.0, 2.5);
  const std::vector<Wrench> w = grasp_map(*ellipse, std::vector<double>{0.2, 2.3, 4.1}, 0.5);
  const double rho = ellipse->max_radius();
  const double eps = epsilon_l1(w, rho);
  ASSERT_GT(eps, 0.01);
  std::vector<Wrench> more = w;
  more.push_back(Wrench::Zero());
  for (std::size_t i = 0; i + 1 < w.size(); ++i) more.push_back(0.5 * (w[i] + w[i + 1]));
  for (const Wrench& x : w) more.push_back(0.3 * x);
  EXPECT_NEAR(epsilon_l1(more, rho), eps, 1e-13);
  const std::vector<Wrench> reversed(w.rbegin(), w.rend());
  EXPECT_NEAR(epsilon_l1(reversed, rho), eps, 1e-13);

  std::vector<Wrench> units;
  for (const Wrench& x : w) units.emplace_back(x.x(), x.y(), x.z() / rho);
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(0.7, Vec3(1, 2, 2).normalized()) * Eigen::AngleAxisd(-1.1, Vec3::UnitX()))
          .toRotationMatrix();
  std::vector<Wrench> turned;
  for (const Wrench& x : units) turned.push_back(rotation * x);
  EXPECT_NEAR(epsilon_l1(units, 1.0), eps, 1e-13);
  EXPECT_NEAR(epsilon_l1(turned, 1.0), eps, 1e-13);
}

// The largest ball about the origin inside a polytope has radius min over unit h of the
// support function max_k h · v_k. Sampling h gives an upper bound that no sample may fall
// below, and that comes within the sampling's spacing of ε (times the largest |v_k|).
TEST(Epsilon, SupportFunctionBoundsOnRandomGrasps) {
  constexpr int kDirections = 20000;
  std::vector<Vec3> directions;  // a Fibonacci sphere
  for (int i = 0; i < kDirections; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / kDirections;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = i * std::numbers::pi * (3.0 - std::sqrt(5.0));
    directions.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  const double spacing = std::sqrt(4.0 * kPi / kDirections);
  const double a = 4.0, b = 2.5, rho = 4.0;  // the ellipse's max radius is a
  test_support::Rng rng(20240611);
  const std::vector<double> mus{0.3, 0.6, 1.0};
  int closed = 0;
  for (int g = 0; g < 40 && closed < 12; ++g) {
    const test_support::RandomGrasp grasp = test_support::random_grasp(rng, 2 + g % 3, 0.3, mus);
    const std::vector<Wrench> w = test_support::ellipse_grasp_map(a, b, grasp.mu, grasp.q);
    if (!test_support::lp_force_closure(w)) {
      EXPECT_EQ(epsilon_l1(w, rho), 0.0);
      continue;
    }
    ++closed;
    std::vector<Vec3> v;
    double largest = 0.0;
    for (const Wrench& x : w) {
      v.emplace_back(x.x(), x.y(), x.z() / rho);
      largest = std::max(largest, v.back().norm());
    }
    double support_min = INFINITY;
    for (const Vec3& h : directions) {
      double support = -INFINITY;
      for (const Vec3& x : v) support = std::max(support, h.dot(x));
      support_min = std::min(support_min, support);
    }
    const double eps = epsilon_l1(w, rho);
    EXPECT_GT(eps, 0.0);
    EXPECT_LE(eps, support_min + 1e-12);
    EXPECT_GE(eps, support_min - 2.0 * spacing * largest);
  }
  EXPECT_GE(closed, 6);
}

// epsilon_l1_capped is min(ε, cap), and ε itself to the bit where ε < cap (the planner's
// look-ahead tests ε ≥ its margin target with it): on random force-closure grasps of two to
// five contacts, caps below, at and above each ε.
TEST(Epsilon, CappedIsTheLesserOfEpsilonAndTheCap) {
  const double a = 4.0, b = 2.5, rho = 4.0;
  test_support::Rng rng(20261224);
  const std::vector<double> mus{0.3, 0.6, 1.0};
  int closed = 0;
  for (int g = 0; g < 400; ++g) {
    const test_support::RandomGrasp grasp = test_support::random_grasp(rng, 2 + g % 4, 0.2, mus);
    const std::vector<Wrench> w = test_support::ellipse_grasp_map(a, b, grasp.mu, grasp.q);
    if (!force_closure(w)) continue;
    ++closed;
    const double eps = epsilon_l1_of_force_closure(w, rho);
    ASSERT_GT(eps, 0.0);
    for (const double f : {0.25, 0.999999, 1.0, 1.000001, 4.0}) {
      const double cap = f * eps;
      const double capped = epsilon_l1_capped(w, rho, cap);
      if (eps < cap)
        EXPECT_EQ(capped, eps) << "grasp " << g << ", cap " << f << " ε";
      else
        EXPECT_EQ(capped, cap) << "grasp " << g << ", cap " << f << " ε";
    }
    EXPECT_EQ(epsilon_l1_capped(w, rho, INFINITY), eps);
  }
  EXPECT_GE(closed, 100);
}

}  // namespace
}  // namespace fingergait
