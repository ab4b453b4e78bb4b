// Tests the slide phase of sim/src/simulator.cpp: the slider follows its commanded path
// while the holders keep the object, the logged holding force against an independent LP
// (GLPK), the holding-force event, the slider's push carried within max_holding_force and the
// holders' own limits by the load machinery (sim/load.h: push_past_limit) against GLPK, and
// the failures where a slide cannot start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/grip_force.h"
#include "fingergait/core/holding_force.h"
#include "fingergait/core/wrench.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/record/trajectory_csv.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/load.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"
#include "fingergait/sim/trajectory.h"
#include "support/lp_force_closure.h"
#include "support/three_fingers_on_ellipse.h"

namespace fingergait::sim {
namespace {

using record::parse_scenario;
using record::trajectory_csv;

constexpr double kPi = std::numbers::pi;

// Three fingers on the ellipse (tests/support): finger 3 slides towards the right vertex,
// fingers 1 and 2 hold.
std::string slide_scenario(const std::string& slide) {
  return test_support::three_fingers_on_ellipse("  - slide: " + slide + "\n");
}

constexpr double kU0 = test_support::kThreeFingersU3;

// The quintic profile, written out again: s(τ) = 10τ³ − 15τ⁴ + 6τ⁵.
double quintic(double tau) { return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau); }

int sign_of(double v) { return (v > 0.0) - (v < 0.0); }

TEST(SimulatorSlide, SliderFollowsItsPathWhileTheHoldersHold) {
  const Scenario sc = parse_scenario(
      slide_scenario("{finger: 3, u: 0.9, duration: 1.0, normal_force: 1.5, mu_kinetic: 0.25}"),
      "s.yaml");
  const State start = initial_state(sc);
  const RunResult res = run_scenario(sc);
  ASSERT_FALSE(res.failure) << res.failure->what();
  const Trajectory& tr = res.trajectory;
  ASSERT_GT(tr.rows.size(), 20u);
  ASSERT_EQ(tr.phases.size(), 1u);
  EXPECT_EQ(tr.phases[0].kind, PhaseKind::slide);
  EXPECT_EQ(tr.phases[0].finger, 2);
  EXPECT_EQ(stopped_by_text(tr.phases[0]), "end");

  const Curve& curve = *sc.model.curve;
  double largest_slip = 0.0;
  // The slide's slip direction: that of the rows in motion, at rest too (at the ends).
  int direction = 0;
  for (const TrajectoryRow& r : tr.rows)
    if (r.slip[2] != 0.0) direction = direction == 0 ? sign_of(r.slip[2]) : direction;
  ASSERT_NE(direction, 0);
  for (const TrajectoryRow& r : tr.rows) {
    if (r.slip[2] != 0.0) {
      EXPECT_EQ(sign_of(r.slip[2]), direction) << "t = " << r.t;
    }
    EXPECT_EQ(r.kind, PhaseKind::slide);
    // The object held still, the holders do not move at all, the slider on its path.
    EXPECT_EQ(r.X_WO.p, start.X_WO.p);
    EXPECT_EQ(r.X_WO.theta, start.X_WO.theta);
    for (const std::size_t i : {0u, 1u}) {
      EXPECT_EQ(r.q[i], start.q[i]);
      EXPECT_EQ(r.contacts[i].u, start.contacts[i].u);
      EXPECT_EQ(r.slip[i], 0.0);
    }
    EXPECT_NEAR(r.contacts[2].u, kU0 + (0.9 - kU0) * quintic(r.t), 1e-8) << "t = " << r.t;
    EXPECT_LT(r.residual, 1e-8) << "t = " << r.t;
    EXPECT_TRUE(r.fc);
    largest_slip = std::max(largest_slip, std::fabs(r.slip[2]));

    // The holding force against GLPK's simplex on the same LP.
    ASSERT_TRUE(r.holding_force.has_value());
    const std::vector<Wrench> w =
        grasp_map(curve, std::vector<double>{r.contacts[0].u, r.contacts[1].u}, sc.model.mu);
    const Wrench slider = sliding_wrench(curve, r.contacts[2].u, 1.5, 0.25, direction);
    const double reference = test_support::lp_holding_force(w, slider);
    EXPECT_NEAR(*r.holding_force, reference, 1e-9 * std::max(1.0, reference)) << "t = " << r.t;
    EXPECT_TRUE(std::isfinite(*r.holding_force));
  }
  // At rest at both ends, sliding in between.
  EXPECT_EQ(tr.rows.front().slip[2], 0.0);
  EXPECT_NEAR(tr.rows.back().slip[2], 0.0, 1e-12);
  EXPECT_GT(largest_slip, 0.1);
  EXPECT_NEAR(res.final_state.contacts[2].u, 0.9, 1e-9);
  EXPECT_TRUE(res.final_state.contacts[2].touching);
}

// On the disk R = 2 (tests/support/three_finger_disk.h's hand) finger 1 slides from 90° to
// 60° without turning (a rolling weight so large that ω_rel ≈ 0) while fingers 2 and 3, 120°
// apart, hold: at every row the closed forms of a translating tip, v_t = −(R + r) u̇ and
// ψ − ψ_0 = u − u_0, and residuals below 1e-8.
TEST(SimulatorSlide, TipSlidingAroundTheDiskWithoutTurning) {
  Scenario sc = parse_scenario(R"(object: circle:2
mu: 0.7
hand:
  tip_radius: 0.7
  link_width: 0.2
  fingers:
    - base: [0, 7, 270]
      links: [2, 2, 1.5]
    - base: [-6.0621778264910704, -3.5, 30]
      links: [2, 2, 1.5]
    - base: [6.0621778264910704, -3.5, 150]
      links: [2, 2, 1.5]
initial:
  pose: [0, 0, 0]
  fingers:
    - contact: {u: 1.5707963267948966}
    - contact: {u: 3.6651914291880923}
    - contact: {u: 5.759586531581287}
phases:
  - slide: {finger: 1, u: 1.0471975511965976, duration: 1.0}
)",
                               "s.yaml");
  // Beyond what a file may say (1e6), to make ω_rel negligible.
  std::get<SlidePhase>(sc.phases[0]).motion.rolling_weight = 1e12;
  const RunResult res = run_scenario(sc);
  ASSERT_FALSE(res.failure) << res.failure->what();
  const double R = 2.0, r = 0.7, u0 = kPi / 2, u1 = kPi / 3;
  const double psi0 = res.trajectory.rows.front().contacts[0].psi;
  ASSERT_GT(res.trajectory.rows.size(), 20u);
  for (const TrajectoryRow& row : res.trajectory.rows) {
    const double tau = row.t;
    const double udot = (u1 - u0) * 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau);
    EXPECT_NEAR(row.slip[0], -(R + r) * udot, 1e-9) << "t = " << row.t;
    EXPECT_NEAR(row.contacts[0].psi - psi0, row.contacts[0].u - u0, 1e-9) << "t = " << row.t;
    EXPECT_LT(row.residual, 1e-8) << "t = " << row.t;
  }
  EXPECT_NEAR(res.final_state.contacts[0].u, u1, 1e-9);
}

// The object turns while finger 3 slides: the holders roll, every contact stays kinematic.
TEST(SimulatorSlide, SlideWhileTheObjectTurns) {
  const Scenario sc = parse_scenario(
      slide_scenario("{finger: 3, u: 1.0, rotation_deg: 10, rolling_weight: 1, duration: 0.8}"),
      "s.yaml");
  const RunResult res = run_scenario(sc);
  ASSERT_FALSE(res.failure) << res.failure->what();
  EXPECT_NEAR(res.final_state.X_WO.theta, 10.0 * kDeg, 1e-9);
  EXPECT_NEAR(res.final_state.contacts[2].u, 1.0, 1e-9);
  EXPECT_NE(res.final_state.contacts[0].u, initial_state(sc).contacts[0].u);
  EXPECT_LT(res.trajectory.max_residual, 1e-8);
  EXPECT_NEAR(res.trajectory.phases[0].rotation, 10.0 * kDeg, 1e-9);
}

// max_holding_force below the largest holding force of the slide: an event where the
// holding force reaches it (the root function locates it), which fails a slide that must
// end and stops one that may; a bound below the holding force at the start ends the slide
// there.
TEST(SimulatorSlide, MaxHoldingForceEndsTheSlide) {
  const std::string base = "finger: 3, u: 0.9, duration: 1.0, normal_force: 1.5";
  const RunResult free_run =
      run_scenario(parse_scenario(slide_scenario("{" + base + "}"), "s.yaml"));
  ASSERT_FALSE(free_run.failure);
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  const std::vector<TrajectoryRow>& rows = free_run.trajectory.rows;
  for (const TrajectoryRow& r : rows) {
    lo = std::min(lo, *r.holding_force);
    hi = std::max(hi, *r.holding_force);
  }
  ASSERT_LT(lo, hi * 0.99);
  const double bound = 0.5 * (lo + hi);
  char bound_text[64];
  std::snprintf(bound_text, sizeof bound_text, "%.17g", bound);

  const Scenario stops = parse_scenario(
      slide_scenario("{" + base + ", until: event, max_holding_force: " + bound_text + "}"),
      "s.yaml");
  const RunResult a = run_scenario(stops);
  ASSERT_FALSE(a.failure) << a.failure->what();
  EXPECT_EQ(stopped_by_text(a.trajectory.phases[0]), "holding_force");
  EXPECT_LT(a.trajectory.phases[0].t_end, 1.0);
  EXPECT_NEAR(*a.trajectory.rows.back().holding_force, bound, 1e-6 * bound);
  for (std::size_t k = 0; k + 1 < a.trajectory.rows.size(); ++k)
    EXPECT_LE(*a.trajectory.rows[k].holding_force, bound);

  const Scenario fails = parse_scenario(
      slide_scenario("{" + base + ", max_holding_force: " + bound_text + "}"), "s.yaml");
  const RunResult b = run_scenario(fails);
  ASSERT_TRUE(b.failure);
  EXPECT_EQ(b.failure->kind(), FailureKind::force_closure);
  EXPECT_NEAR(b.failure->t(), a.trajectory.phases[0].t_end, 1e-12);
  const std::string what = b.failure->what();
  EXPECT_NE(what.find("slide of finger 3 stopped at u = "), std::string::npos) << what;
  EXPECT_NE(
      what.find(
          "the normal force the holders need to balance the slider reached max_holding_force "),
      std::string::npos)
      << what;

  // Below the holding force where the slide starts: it ends at once.
  std::snprintf(bound_text, sizeof bound_text, "%.17g", 0.5 * *rows.front().holding_force);
  const RunResult c = run_scenario(parse_scenario(
      slide_scenario("{" + base + ", until: event, max_holding_force: " + bound_text + "}"),
      "s.yaml"));
  ASSERT_FALSE(c.failure) << c.failure->what();
  EXPECT_EQ(c.trajectory.rows.size(), 1u);
  EXPECT_EQ(c.trajectory.phases[0].t_end, 0.0);
  EXPECT_EQ(stopped_by_text(c.trajectory.phases[0]), "holding_force");
}

// The state of a logged row with the slider lifted (the holders alone touching), and the
// slider's push there: f_n (n − sign(v_t) μ_k t) at its contact.
struct HoldersAndPush {
  State holders;
  Wrench push;
};
HoldersAndPush holders_and_push(const Model& m, const TrajectoryRow& r, double normal_force,
                                double mu_kinetic, int direction) {
  HoldersAndPush out;
  out.holders.t = r.t;
  out.holders.X_WO = r.X_WO;
  out.holders.q = r.q;
  out.holders.contacts = r.contacts;
  out.holders.contacts[2].touching = false;
  out.push = sliding_wrench(*m.curve, r.contacts[2].u, normal_force, mu_kinetic, direction);
  return out;
}

// max_holding_force is decided by the load machinery (sim/load.h: push_past_limit, the limit
// scale of the push with the bound on the holders' total normal force): on every row of a free
// slide, past the bound exactly where GLPK's least total normal force (lp_holding_force) is
// above it (rows within 1e-9 of it left out); the rows of the bounded slide carry the limit's
// kind, and the event is the holding_force event as before.
TEST(SimulatorSlide, MaxHoldingForceIsTheLoadMachinerysDecision) {
  const std::string base = "finger: 3, u: 0.9, duration: 1.0, normal_force: 1.5";
  const Scenario free_sc = parse_scenario(slide_scenario("{" + base + "}"), "s.yaml");
  const RunResult free_run = run_scenario(free_sc);
  ASSERT_FALSE(free_run.failure);
  const Model& m = free_sc.model;
  int direction = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const TrajectoryRow& r : free_run.trajectory.rows) {
    if (r.slip[2] != 0.0 && direction == 0) direction = sign_of(r.slip[2]);
    lo = std::min(lo, *r.holding_force);
    hi = std::max(hi, *r.holding_force);
  }
  ASSERT_NE(direction, 0);
  const double bound = 0.5 * (lo + hi);
  int past = 0, within = 0;
  for (const TrajectoryRow& r : free_run.trajectory.rows) {
    SCOPED_TRACE("t = " + std::to_string(r.t));
    const HoldersAndPush hp = holders_and_push(m, r, 1.5, m.mu, direction);
    const std::vector<Wrench> w =
        grasp_map(*m.curve, std::vector<double>{r.contacts[0].u, r.contacts[1].u}, m.mu);
    const double reference = test_support::lp_holding_force(w, hp.push);
    if (std::abs(reference - bound) < 1e-9 * bound) continue;
    const std::optional<PastLimit> verdict = push_past_limit(m, hp.holders, {0, 1}, hp.push, bound);
    EXPECT_EQ(verdict.has_value(), reference > bound);
    if (verdict) {
      EXPECT_EQ(verdict->limit, PastLimit::Limit::holding);
      EXPECT_NE(verdict->why.find("above max_holding_force"), std::string::npos) << verdict->why;
      ++past;
    } else {
      ++within;
    }
    // Unbounded and no limits: nothing to be within.
    EXPECT_FALSE(push_past_limit(m, hp.holders, {0, 1}, hp.push, std::nullopt));
  }
  EXPECT_GT(past, 10);
  EXPECT_GT(within, 10);

  char bound_text[64];
  std::snprintf(bound_text, sizeof bound_text, "%.17g", bound);
  const RunResult stopped = run_scenario(parse_scenario(
      slide_scenario("{" + base + ", until: event, max_holding_force: " + bound_text + "}"),
      "s.yaml"));
  ASSERT_FALSE(stopped.failure) << stopped.failure->what();
  EXPECT_EQ(stopped_by_text(stopped.trajectory.phases[0]), "holding_force");
  for (std::size_t k = 0; k + 1 < stopped.trajectory.rows.size(); ++k)
    EXPECT_FALSE(stopped.trajectory.rows[k].past_limit) << "t = " << stopped.trajectory.rows[k].t;
}

// The slider's push is a load the holders carry within their own limits too: with finger 1
// able to press with at most the middle of what the forces of least largest normal force ask
// of it over the slide, the holders carry the push exactly where GLPK's feasibility LP finds
// forces within that limit, and a slide that must end fails where they do not (load_limit,
// naming the finger and the push).
TEST(SimulatorSlide, TheHoldersCarryThePushWithinTheirLimits) {
  const std::string base = "finger: 3, u: 0.9, duration: 1.0, normal_force: 1.5";
  Scenario sc = parse_scenario(slide_scenario("{" + base + "}"), "s.yaml");
  const RunResult free_run = run_scenario(sc);
  ASSERT_FALSE(free_run.failure);
  int direction = 0;
  for (const TrajectoryRow& r : free_run.trajectory.rows)
    if (r.slip[2] != 0.0 && direction == 0) direction = sign_of(r.slip[2]);
  ASSERT_NE(direction, 0);
  // Finger 1's least and largest normal force in the forces of least largest normal force.
  double finger1_lo = std::numeric_limits<double>::infinity(), finger1 = 0.0;
  for (const TrajectoryRow& r : free_run.trajectory.rows) {
    const HoldersAndPush hp = holders_and_push(sc.model, r, 1.5, sc.model.mu, direction);
    const GripForce g =
        grip_force(*sc.model.curve, std::vector<double>{r.contacts[0].u, r.contacts[1].u},
                   sc.model.mu, hp.push);
    ASSERT_TRUE(g.feasible());
    finger1 = std::max(finger1, g.x[0] + g.x[1]);
    finger1_lo = std::min(finger1_lo, g.x[0] + g.x[1]);
  }
  ASSERT_LT(finger1_lo, 0.9 * finger1);
  sc.model.fingers[0].max_normal_force = 0.5 * (finger1_lo + finger1);
  int past = 0, within = 0;
  for (const TrajectoryRow& r : free_run.trajectory.rows) {
    SCOPED_TRACE("t = " + std::to_string(r.t));
    const HoldersAndPush hp = holders_and_push(sc.model, r, 1.5, sc.model.mu, direction);
    const std::vector<Wrench> w = grasp_map(
        *sc.model.curve, std::vector<double>{r.contacts[0].u, r.contacts[1].u}, sc.model.mu);
    Eigen::MatrixXd L = Eigen::MatrixXd::Zero(1, 4);
    L(0, 0) = L(0, 1) = 1.0;
    const Eigen::VectorXd limit =
        Eigen::VectorXd::Constant(1, *sc.model.fingers[0].max_normal_force);
    const double scale = test_support::lp_limit_scale(w, hp.push, L / limit(0));
    if (std::abs(scale - 1.0) < 1e-7) continue;
    const bool reference = test_support::lp_within_limits(w, hp.push, L, limit);
    const std::optional<PastLimit> verdict =
        push_past_limit(sc.model, hp.holders, {0, 1}, hp.push, std::nullopt);
    EXPECT_EQ(!verdict, reference);
    if (verdict) {
      EXPECT_EQ(verdict->limit, PastLimit::Limit::finger);
      EXPECT_NE(verdict->why.find("finger 1 normal force "), std::string::npos) << verdict->why;
      EXPECT_NE(verdict->why.find("(the slider's push)"), std::string::npos) << verdict->why;
      ++past;
    } else {
      ++within;
    }
  }
  EXPECT_GT(past, 5);
  EXPECT_GT(within, 5);
  const RunResult limited = run_scenario(sc);
  ASSERT_TRUE(limited.failure);
  EXPECT_EQ(limited.failure->kind(), FailureKind::load_limit);
  const std::string what = limited.failure->what();
  EXPECT_NE(what.find("slide of finger 3 stopped at u = "), std::string::npos) << what;
  EXPECT_NE(what.find("finger 1 normal force "), std::string::npos) << what;
  EXPECT_NE(what.find("(the slider's push)"), std::string::npos) << what;
}

// A slide needs its finger in contact and holders that are force-closure by themselves.
TEST(SimulatorSlide, SlideThatCannotStartFails) {
  const Scenario sc = parse_scenario(slide_scenario("{finger: 3, u: 0.9}"), "s.yaml");
  const PhaseRunner runner(sc.model);
  {
    State s = initial_state(sc);
    s.contacts[1].touching = false;
    Trajectory tr;
    const auto failure = runner.run(sc.phases[0], 0, s, tr);
    ASSERT_TRUE(failure);
    EXPECT_EQ(failure->kind(), FailureKind::force_closure);
    EXPECT_NE(
        std::string(failure->what()).find("slide starts without force closure of the holders"),
        std::string::npos)
        << failure->what();
  }
  {
    State s = initial_state(sc);
    s.contacts[2].touching = false;
    Trajectory tr;
    const auto failure = runner.run(sc.phases[0], 0, s, tr);
    ASSERT_TRUE(failure);
    EXPECT_EQ(failure->kind(), FailureKind::unreachable);
    EXPECT_NE(std::string(failure->what()).find("finger 3 cannot slide"), std::string::npos)
        << failure->what();
  }
}

// u and u − 2π name the same point: the slide goes the shorter way to it either way, along
// the same quintic path.
TEST(SimulatorSlide, SlideGoesTheShorterWayAround) {
  char around[32];
  std::snprintf(around, sizeof around, "%.17g", 0.9 - 2.0 * kPi);
  for (const std::string& u : {std::string("0.9"), std::string(around)}) {
    const RunResult r = run_scenario(
        parse_scenario(slide_scenario("{finger: 3, u: " + u + ", duration: 1.0}"), "s.yaml"));
    ASSERT_FALSE(r.failure) << r.failure->what();
    for (const TrajectoryRow& row : r.trajectory.rows)
      ASSERT_NEAR(row.contacts[2].u, kU0 + (0.9 - kU0) * quintic(row.t), 1e-8)
          << "u: " << u << ", t = " << row.t;
    EXPECT_NEAR(r.final_state.contacts[2].u, 0.9, 1e-9) << "u: " << u;
  }
}

TEST(SimulatorSlide, SameSlideTwiceGivesIdenticalCsv) {
  const Scenario sc = parse_scenario(
      slide_scenario("{finger: 3, u: 1.0, rotation_deg: -5, duration: 0.5}"), "s.yaml");
  const std::string a = trajectory_csv(run_scenario(sc).trajectory, 3);
  const std::string b = trajectory_csv(run_scenario(sc).trajectory, 3);
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find(",slide,"), std::string::npos);
}

}  // namespace
}  // namespace fingergait::sim
