// Tests core/grip_force.h: the grip force against the GLPK LP of tests/support (the same
// program formulated for GLPK's simplex) on random grasps and loads, closed forms on the
// disk, grasps of rank 2 and 1, infeasible loads and the refusals.
#include "fingergait/core/grip_force.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "fingergait/core/force_closure.h"
#include "fingergait/core/holding_force.h"
#include "fingergait/core/wrench.h"
#include "support/lp_force_closure.h"
#include "support/random_grasps.h"

namespace fingergait {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// x ≥ 0, z = max_i (a_i + b_i), W x = −w_ext to rounding, f_O = the force parts.
void expect_consistent(std::span<const Wrench> w, const Wrench& w_ext, const GripForce& g) {
  const std::size_t m = w.size() / 2;
  ASSERT_EQ(g.x.size(), 2 * m);
  ASSERT_EQ(g.f_O.size(), m);
  double largest = 0.0, scale = w_ext.norm();
  Wrench sum = Wrench::Zero();
  for (std::size_t i = 0; i < m; ++i) {
    const double a = g.x[2 * i], b = g.x[2 * i + 1];
    EXPECT_GE(a, 0.0);
    EXPECT_GE(b, 0.0);
    largest = std::max(largest, a + b);
    sum += a * w[2 * i] + b * w[2 * i + 1];
    scale += a * w[2 * i].norm() + b * w[2 * i + 1].norm();
    const Vec2 f = a * w[2 * i].head<2>() + b * w[2 * i + 1].head<2>();
    EXPECT_EQ(g.f_O[i], f);
  }
  EXPECT_EQ(g.grip, largest);
  EXPECT_LE((sum + w_ext).norm(), 1e-9 * scale);
}

// An egg-shaped convex outline for the spline curve.
std::vector<Vec2> egg_points() {
  std::vector<Vec2> p;
  for (int k = 0; k < 40; ++k) {
    const double u = kTwoPi * k / 40;
    p.emplace_back(3.0 * std::cos(u) + 0.4 * std::cos(2 * u), 2.0 * std::sin(u));
  }
  return p;
}

// A load: with probability 1/2 a random wrench (force in [−1, 1]², moment in [−ρ, ρ]),
// else gravity on a mass up to 2 at a centre c inside the object, in O for a random
// orientation θ of the object: f_O = R(−θ) (0, −m g), τ = c ⊗ f_O.
Wrench random_load(test_support::Rng& rng, double rho) {
  const auto u = [&](double lo, double hi) {
    return lo + (hi - lo) * test_support::uniform01(rng);
  };
  if (test_support::uniform_int(rng, 0, 1) == 0) return Wrench(u(-1, 1), u(-1, 1), u(-rho, rho));
  const double weight = u(0.1, 2.0) * 9.81, theta = u(0, kTwoPi);
  const Vec2 f(-weight * std::sin(theta), -weight * std::cos(theta));
  const Vec2 c(u(-0.3, 0.3) * rho, u(-0.3, 0.3) * rho);
  return Wrench(f.x(), f.y(), cross2(c, f));
}

struct Shape {
  std::shared_ptr<const Curve> curve;
  int grasps;  // per contact count
};

// 1,500 random grasps (2, 3, 4 contacts; μ from 0.1 to 1) with random loads and gravity:
// z* equals GLPK's optimum to 1e-7 relative, +∞ exactly where GLPK finds the LP infeasible,
// and x is a solution with that largest normal force. Where the grasp is force-closure,
// z* ≤ N* ≤ m z* for the least total normal force N* of holding_force.h.
TEST(GripForce, AgreesWithTheGlpkLpOnRandomGraspsAndLoads) {
  const Shape shapes[] = {{make_ellipse(4, 2.5), 300},
                          {make_circle(1.5), 60},
                          {make_superellipse(3, 2, 4), 70},
                          {make_point_spline(egg_points(), "egg"), 70}};
  const std::vector<double> mus{0.1, 0.2, 0.3, 0.5, 1.0};
  test_support::Rng rng(20260202);
  int grasps = 0, feasible = 0, infeasible = 0, fc = 0;
  double worst = 0.0;
  for (const Shape& shape : shapes) {
    const Curve& curve = *shape.curve;
    for (int n = 2; n <= 4; ++n) {
      for (int k = 0; k < shape.grasps; ++k) {
        SCOPED_TRACE(curve.spec() + " n " + std::to_string(n) + " grasp " + std::to_string(k));
        const test_support::RandomGrasp g = test_support::random_grasp(rng, n, 0.05, mus);
        const std::vector<Wrench> w = grasp_map(curve, g.q, g.mu);
        const Wrench load = random_load(rng, curve.max_radius());
        const GripForce grip = grip_force(w, load);
        const double reference = test_support::lp_grip_force(w, load);
        ++grasps;
        if (!std::isfinite(reference)) {
          EXPECT_EQ(grip.grip, kInf) << "x " << (grip.x.empty() ? -1 : grip.x[0]);
          EXPECT_TRUE(grip.x.empty());
          EXPECT_FALSE(grip.feasible());
          ++infeasible;
          continue;
        }
        ++feasible;
        ASSERT_TRUE(grip.feasible()) << "GLPK " << reference;
        EXPECT_NEAR(grip.grip, reference, 1e-7 * reference);
        worst = std::max(worst, std::abs(grip.grip - reference) / reference);
        expect_consistent(w, load, grip);
        if (force_closure(w)) {
          ++fc;
          const double total = holding_force(w, load);
          EXPECT_LE(grip.grip, total * (1 + 1e-9));
          EXPECT_LE(total, n * grip.grip * (1 + 1e-9));
        }
      }
    }
  }
  std::printf(
      "%d grasps: %d held (%d force-closure), %d loads not balanceable; worst relative "
      "difference from GLPK %.2e\n",
      grasps, feasible, fc, infeasible, worst);
  EXPECT_GE(grasps, 1000);
  EXPECT_GT(feasible, 500);
  EXPECT_GT(infeasible, 100);
  EXPECT_GT(feasible - fc, 50);  // loads held without force closure
}

// Degenerate sets: integer wrench pairs in [−2, 2]³, with zero columns, parallel pairs and
// loads exactly on the cone's boundary. The exact cone test and GLPK's tolerances agree on
// such small-integer data, and so do the optima.
TEST(GripForce, AgreesWithTheGlpkLpOnDegenerateIntegerSets) {
  test_support::Rng rng(11);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    SCOPED_TRACE(trial);
    const int m = 1 + trial % 4;
    const std::vector<Wrench> w = test_support::random_integer_wrenches(rng, 2 * m);
    const Wrench load = test_support::random_integer_wrenches(rng, 1, -3, 3)[0];
    const GripForce grip = grip_force(w, load);
    const double reference = test_support::lp_grip_force(w, load);
    if (!std::isfinite(reference)) {
      EXPECT_EQ(grip.grip, kInf);
      ++infeasible;
      continue;
    }
    ++feasible;
    ASSERT_TRUE(grip.feasible()) << "GLPK " << reference;
    EXPECT_NEAR(grip.grip, reference, 1e-9 * std::max(1.0, reference));
    expect_consistent(w, load, grip);
  }
  EXPECT_GT(feasible, 300);
  EXPECT_GT(infeasible, 300);
}

// A disk of radius R held at u = 0 and π (the grasp line along x of O), μ, loaded by a
// force F_ext through its centre. The contacts push f_1 = (−N_1, φ_1) at (R, 0) and
// f_2 = (N_2, φ_2) at (−R, 0), |φ_i| ≤ μ N_i; no moment about the centre makes φ_1 = φ_2 =
// φ, and balance F = −F_ext = (N_2 − N_1, 2φ). So min(N_1, N_2) ≥ |F_y| / (2μ) and
// max = min + |F_x|:
//   z* = |F_y| / (2μ) + |F_x|.
// Weight perpendicular to the grasp line (F_x = 0): each finger needs m g / (2μ).
TEST(GripForce, AntipodalFingersOnADisk) {
  const auto disk = make_circle(0.5);
  const std::vector<double> q{0.0, kPi};
  const double mu = 0.4, weight = 2.0 * 9.81;
  const Wrench gravity(0.0, -weight, 0.0);
  const GripForce g = grip_force(*disk, q, mu, gravity);
  ASSERT_TRUE(g.feasible());
  const double n = weight / (2 * mu);
  EXPECT_NEAR(g.grip, n, 1e-12 * n);
  EXPECT_NEAR(g.x[0], n, 1e-12 * n);  // contact 1 on its edge f^+ = (−1, μ)
  EXPECT_NEAR(g.x[1], 0.0, 1e-12 * n);
  EXPECT_NEAR(g.x[2], 0.0, 1e-12 * n);
  EXPECT_NEAR(g.x[3], n, 1e-12 * n);  // contact 2 on f^- = (1, μ)
  EXPECT_NEAR(g.f_O[0].x(), -n, 1e-12 * n);
  EXPECT_NEAR(g.f_O[0].y(), weight / 2, 1e-12 * n);
  EXPECT_NEAR(g.f_O[1].x(), n, 1e-12 * n);
  EXPECT_NEAR(g.f_O[1].y(), weight / 2, 1e-12 * n);
  expect_consistent(grasp_map(*disk, q, mu), gravity, g);
  // The object turned by θ in the world: gravity in O is R(−θ) (0, −m g).
  for (const double theta : {0.3, 1.0, 2.0, 4.0}) {
    const Vec2 f(-weight * std::sin(theta), -weight * std::cos(theta));
    const Wrench load(f.x(), f.y(), 0.0);
    const double expected = std::abs(f.y()) / (2 * mu) + std::abs(f.x());
    EXPECT_NEAR(grip_force(*disk, q, mu, load).grip, expected, 1e-12 * expected);
  }
  // A squeeze along the grasp line needs only the normal force.
  EXPECT_NEAR(grip_force(*disk, q, mu, Wrench(3.0, 0.0, 0.0)).grip, 3.0, 1e-12);
  // Nothing to hold: no force.
  const GripForce none = grip_force(*disk, q, mu, Wrench::Zero());
  EXPECT_EQ(none.grip, 0.0);
  EXPECT_EQ(none.x, std::vector<double>(4, 0.0));
}

// A disk resting on two fingers below its centre at 3π/2 ± α, not force-closure when
// μ < cot α. Each normal points at the centre; friction up the slopes, equal and opposite
// in moment, helps: 2 N cos α + 2 μ N sin α = m g, so
//   z* = m g / (2 (cos α + μ sin α)),
// and a load upwards cannot be held.
TEST(GripForce, ADiskRestingOnTwoFingers) {
  const auto disk = make_circle(1.0);
  const double alpha = kPi / 6, mu = 0.3, weight = 9.81;
  const std::vector<double> q{1.5 * kPi + alpha, 1.5 * kPi - alpha};
  ASSERT_FALSE(force_closure(grasp_map(*disk, q, mu)));
  const GripForce g = grip_force(*disk, q, mu, Wrench(0.0, -weight, 0.0));
  const double expected = weight / (2 * (std::cos(alpha) + mu * std::sin(alpha)));
  EXPECT_NEAR(g.grip, expected, 1e-12 * expected);
  EXPECT_EQ(grip_force(*disk, q, mu, Wrench(0.0, weight, 0.0)).grip, kInf);
  // Sideways beyond what friction and the slopes give: also not.
  EXPECT_EQ(grip_force(*disk, q, mu, Wrench(-weight, -0.1 * weight, 0.0)).grip, kInf);
}

// One finger below the origin, p = (0, −1), n = (0, 1), t = (1, 0), μ = 0.5: the edge
// wrenches (±0.5, 1, ±0.5) span a plane (rank 2). A load is held iff −w_ext lies in their
// sector: a w^+ + b w^- with a, b ≥ 0, normal force a + b.
TEST(GripForce, OneFingerSpansAPlane) {
  const EdgeWrenches e = edge_wrenches(Vec2(0, -1), Vec2(1, 0), Vec2(0, 1), 0.5);
  const std::vector<Wrench> w{e.plus, e.minus};
  EXPECT_EQ(w[0], Wrench(0.5, 1.0, 0.5));
  EXPECT_EQ(w[1], Wrench(-0.5, 1.0, -0.5));
  const GripForce gravity = grip_force(w, Wrench(0, -1, 0));
  EXPECT_NEAR(gravity.grip, 1.0, 1e-15);
  EXPECT_NEAR(gravity.x[0], 0.5, 1e-15);
  EXPECT_NEAR(gravity.x[1], 0.5, 1e-15);
  // −w_ext = 0.7 w^+ + 0.3 w^-.
  const GripForce slanted = grip_force(w, Wrench(-0.2, -1, -0.2));
  EXPECT_NEAR(slanted.grip, 1.0, 1e-15);
  EXPECT_NEAR(slanted.x[0], 0.7, 1e-15);
  EXPECT_NEAR(slanted.x[1], 0.3, 1e-15);
  // On the cone's edge: a = 1, b = 0.
  EXPECT_NEAR(grip_force(w, Wrench(-0.5, -1, -0.5)).grip, 1.0, 1e-15);
  // Out of the plane (a moment the finger cannot give), beyond friction, pulling.
  EXPECT_EQ(grip_force(w, Wrench(0, -1, 1e-9)).grip, kInf);
  EXPECT_EQ(grip_force(w, Wrench(-0.6, -1, -0.6)).grip, kInf);
  EXPECT_EQ(grip_force(w, Wrench(0, 1, 0)).grip, kInf);
  // GLPK: the same optima, and no solution out of the plane.
  for (const Wrench& load : {Wrench(0, -1, 0), Wrench(-0.2, -1, -0.2)})
    EXPECT_NEAR(test_support::lp_grip_force(w, load), 1.0, 1e-12);
  EXPECT_EQ(test_support::lp_grip_force(w, Wrench(0, -1, 1e-9)), kInf);
}

// Two frictionless fingers on a line through O (μ = 0, exactly antipodal): the four
// columns ±(1, 0, 0) have rank 1. A push along the line is held by the finger it presses
// against, and nothing else is.
TEST(GripForce, FrictionlessAntipodalFingersSpanALine) {
  std::vector<Wrench> w;
  for (const auto& [p, t] :
       {std::pair{Vec2(1, 0), Vec2(0, 1)}, std::pair{Vec2(-1, 0), Vec2(0, -1)}}) {
    const EdgeWrenches e = edge_wrenches(p, t, Vec2(-t.y(), t.x()), 0.0);
    w.push_back(e.plus);
    w.push_back(e.minus);
  }
  const GripForce g = grip_force(w, Wrench(-3, 0, 0));
  EXPECT_EQ(g.grip, 3.0);
  expect_consistent(w, Wrench(-3, 0, 0), g);
  EXPECT_EQ(grip_force(w, Wrench(2, 0, 0)).grip, 2.0);
  EXPECT_EQ(grip_force(w, Wrench(0, 1, 0)).grip, kInf);
  EXPECT_EQ(grip_force(w, Wrench(1, 0, 1)).grip, kInf);
  // No contacts hold nothing but the zero wrench.
  EXPECT_EQ(grip_force(std::vector<Wrench>{}, Wrench(1, 0, 0)).grip, kInf);
  EXPECT_EQ(grip_force(std::vector<Wrench>{}, Wrench::Zero()).grip, 0.0);
}

TEST(GripForce, TheCurveOverloadIsTheGraspMap) {
  const auto ellipse = make_ellipse(4, 2.5);
  test_support::Rng rng(5);
  for (int k = 0; k < 30; ++k) {
    const std::vector<double> q = test_support::random_contacts(rng, 2 + k % 3, 0.1);
    const Wrench load = random_load(rng, 4.0);
    const GripForce a = grip_force(*ellipse, q, 0.5, load);
    const GripForce b = grip_force(grasp_map(*ellipse, q, 0.5), load);
    EXPECT_EQ(a.grip, b.grip);
    EXPECT_EQ(a.x, b.x);
  }
}

TEST(GripForce, RefusesBadInput) {
  const auto disk = make_circle(1.0);
  const std::vector<double> q{0.0, kPi};
  std::vector<Wrench> w = grasp_map(*disk, q, 0.5);
  const double nan = std::nan("");
  EXPECT_THROW(grip_force(w, Wrench(nan, 0, 0)), std::invalid_argument);
  EXPECT_THROW(grip_force(w, Wrench(0, 0, kInf)), std::invalid_argument);
  EXPECT_THROW(grip_force(std::span<const Wrench>(w).first(3), Wrench::Zero()),
               std::invalid_argument);
  w[2](1) = nan;
  EXPECT_THROW(grip_force(w, Wrench::Zero()), std::invalid_argument);
  for (const double bad_mu : {-0.1, nan, kInf})
    EXPECT_THROW(grip_force(*disk, q, bad_mu, Wrench::Zero()), std::invalid_argument);
  EXPECT_THROW(grip_force(*disk, std::vector<double>{0.0, nan}, 0.5, Wrench::Zero()),
               std::invalid_argument);
}

// The cost per call on the ellipse (4, 2.5) with μ = 0.5 and random loads, printed
// (Release figures in grip_force.h): on force-closure grasps (every load held, the
// trajectory's case) and on any grasps (many loads refused by the exact cone test).
TEST(GripForce, CostPerCall) {
  const auto ellipse = make_ellipse(4, 2.5);
  for (int n = 2; n <= 4; ++n)
    for (const bool closure_only : {true, false}) {
      test_support::Rng rng(200 + static_cast<std::uint64_t>(n));
      std::vector<std::vector<Wrench>> maps;
      std::vector<Wrench> loads;
      while (maps.size() < 1000) {
        std::vector<Wrench> w =
            grasp_map(*ellipse, test_support::random_contacts(rng, n, 0.05), 0.5);
        if (closure_only && !force_closure(w)) continue;
        maps.push_back(std::move(w));
        loads.push_back(random_load(rng, 4.0));
      }
      double sink = 0.0;
      int held = 0;
      constexpr int kRepeats = 5;
      const auto start = std::chrono::steady_clock::now();
      for (int repeat = 0; repeat < kRepeats; ++repeat)
        for (std::size_t k = 0; k < maps.size(); ++k) {
          const GripForce g = grip_force(maps[k], loads[k]);
          if (g.feasible()) {
            sink += g.grip;
            ++held;
          }
        }
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("grip_force, %d contacts, %s: %.2f us per call (%d of %zu loads held)\n", n,
                  closure_only ? "force-closure grasps" : "any grasps",
                  1e6 * seconds / (kRepeats * maps.size()), held / kRepeats, maps.size());
      EXPECT_GT(sink, 0.0);
    }
}

}  // namespace
}  // namespace fingergait
