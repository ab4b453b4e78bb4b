// Tests sim/src/phases/slide.cpp on tests/support's disk hand, finger 3 sliding while fingers
// 1 and 2 hold: the slider's rates and slip direction against the closed form of a tip that
// does not turn (v_t = −(R + r) u̇), at rest at the phase's ends too; its push against
// f = f_n (n − σ μ_k t) worked out on the circle; the holding force against GLPK; and where
// run_slide refuses to start or stops at once, with its record and messages.
#include "phases/slide.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fingergait/core/types.h"
#include "fingergait/sim/rolling.h"
#include "fingergait/sim/simulator.h"
#include "phases/phases.h"
#include "support/lp_force_closure.h"
#include "support/random_grasps.h"
#include "support/three_finger_disk.h"

namespace fingergait::sim::internal {
namespace {

constexpr double R = 2.0;  // the disk
constexpr double r = 0.7;  // the tips

// Finger 3 from 330° to `u_deg`, over 0.5 s, its tip kept from turning relative to the disk.
SlidePhase slide_to(double u_deg) {
  SlidePhase p;
  p.finger = 2;
  p.u = u_deg * kDeg;
  p.normal_force = 1.5;
  p.mu_kinetic = 0.25;
  p.motion.duration = 0.5;
  p.motion.rolling_weight = 1e12;
  return p;
}

Slide slider_of(const Model& model, const SlidePhase& p, const State& s) {
  const double u0 = s.contacts[2].u;
  return Slide{.model = model,
               .phase = p,
               .path = ContactPath{u0, p.u, s.t, p.motion.duration},
               .motion = ObjectMotion{s.X_WO, s.t, p.motion.duration},
               .slip = 0.0};
}

TEST(Slide, RatesAndSlipDirectionOfATipThatDoesNotTurn) {
  const Model model = test_support::three_finger_disk();
  const State s = test_support::disk_home(model);
  for (const double target : {345.0, 300.0}) {
    SCOPED_TRACE("to " + std::to_string(target) + "°");
    const SlidePhase p = slide_to(target);
    const Slide slider = slider_of(model, p, s);
    const double du = p.u - s.contacts[2].u, T = p.motion.duration;
    // Halfway, s'(1/2) = 30/16: u̇ = Δu · 1.875 / T, and v_t = −(R + r) u̇.
    const double udot = du * 1.875 / T;
    const SlidingRates mid = slider.rates(s, s.t + T / 2);
    EXPECT_NEAR(mid.udot, udot, 1e-12 * std::abs(udot));
    EXPECT_NEAR(mid.v_t, -(R + r) * udot, 1e-6 * std::abs(udot));
    EXPECT_NEAR(mid.omega_rel, 0.0, 1e-6);
    // At rest at both ends, yet the slip's direction is the slide's: −sign(Δu).
    EXPECT_EQ(slider.rates(s, s.t).v_t, 0.0);
    const int sigma = du > 0 ? -1 : 1;
    for (const double t : {s.t, s.t + 0.1, s.t + T / 2, s.t + T})
      EXPECT_EQ(slider.slip_sign(s, t), sigma);
  }
}

// On the circle p = R e(u), n = −e(u), t = e(u + π/2), so p × n = 0 and p × t = R:
// f = f_n (−e − σ μ_k t), its moment −σ μ_k f_n R.
TEST(Slide, PushIsTheKineticFrictionConeEdge) {
  const Model model = test_support::three_finger_disk();
  const State s = test_support::disk_home(model);
  const double u = s.contacts[2].u;
  const Vec2 e(std::cos(u), std::sin(u)), t(-std::sin(u), std::cos(u));
  for (const double target : {345.0, 300.0}) {
    const SlidePhase p = slide_to(target);
    const Slide slider = slider_of(model, p, s);
    const double sigma = target > 330.0 ? -1.0 : 1.0;
    const Vec2 f = p.normal_force * (-e - sigma * p.mu_kinetic * t);
    const Wrench w = slider.push(s, s.t + 0.2);
    EXPECT_NEAR((w - Wrench(f.x(), f.y(), -sigma * p.mu_kinetic * p.normal_force * R)).norm(), 0.0,
                1e-14);
    // The least total normal force of the holders against it: GLPK's, on the independent
    // grasp map of their contacts.
    const std::vector<double> holders{s.contacts[0].u, s.contacts[1].u};
    const double reference =
        test_support::lp_holding_force(test_support::ellipse_grasp_map(R, R, model.mu, holders), w);
    EXPECT_NEAR(slider.holding_force(s, {0, 1}, s.t + 0.2), reference, 1e-9 * reference);
    EXPECT_GT(reference, 0.0);
  }
  // Without friction the push is the normal force alone, and without force nothing.
  SlidePhase p = slide_to(345.0);
  p.mu_kinetic = 0.0;
  const Vec2 f = -p.normal_force * e;
  EXPECT_NEAR((slider_of(model, p, s).push(s, s.t) - Wrench(f.x(), f.y(), 0.0)).norm(), 0.0, 1e-14);
  p.normal_force = 0.0;
  EXPECT_EQ(slider_of(model, p, s).push(s, s.t).norm(), 0.0);
}

using test_support::DiskHand;

// The message of the RunError that running `p` from run.state throws.
std::string failure(DiskHand& run, const SlidePhase& p, FailureKind kind) {
  PhaseContext ctx(run.model, run.checker, run.control, run.state, run.trajectory, 4);
  try {
    run_slide(ctx, p);
  } catch (const RunError& e) {
    EXPECT_EQ(e.kind(), kind);
    EXPECT_EQ(e.phase(), 4);
    return e.what();
  }
  return "no RunError";
}

TEST(Slide, RefusedStartsKeepTheirRecord) {
  DiskHand run;
  run.state.t = 2.0;
  run.state.contacts[2].touching = false;
  EXPECT_EQ(failure(run, slide_to(345.0), FailureKind::unreachable),
            "finger 3 cannot slide: it is not in contact");
  ASSERT_EQ(run.trajectory.phases.size(), 1u);
  const PhaseRecord& rec = run.trajectory.phases[0];
  EXPECT_EQ(rec.kind, PhaseKind::slide);
  EXPECT_EQ(rec.finger, 2);
  EXPECT_EQ(rec.t_start, 2.0);
  EXPECT_EQ(rec.t_end, 2.5);
  EXPECT_TRUE(run.trajectory.rows.empty());

  // Finger 2 lifted: finger 1 alone holds nothing.
  DiskHand alone;
  alone.state.contacts[1].touching = false;
  EXPECT_EQ(failure(alone, slide_to(345.0), FailureKind::force_closure),
            "slide starts without force closure of the holders {1: u = 1.571}");
  EXPECT_EQ(alone.trajectory.phases.size(), 1u);
}

// A bound on the holding force below what the start needs ends the slide where it starts:
// one row, the holding_force event, the slider not moved; until: event is a success.
TEST(Slide, HoldingForceAboveItsBoundEndsTheSlideAtOnce) {
  DiskHand run;
  SlidePhase p = slide_to(345.0);
  p.max_holding_force = 1e-3;
  p.motion.until = RollPhase::Until::event;
  const double u0 = run.state.contacts[2].u;
  PhaseContext ctx(run.model, run.checker, run.control, run.state, run.trajectory, 0);
  run_slide(ctx, p);
  ASSERT_EQ(run.trajectory.rows.size(), 1u);
  ASSERT_EQ(run.trajectory.events.size(), 1u);
  EXPECT_EQ(run.trajectory.events[0].kind, EventKind::holding_force);
  ASSERT_TRUE(run.trajectory.phases[0].stopped_by);
  EXPECT_EQ(run.trajectory.phases[0].stopped_by->kind, EventKind::holding_force);
  EXPECT_EQ(run.state.contacts[2].u, u0);
  EXPECT_EQ(run.state.t, 0.0);
  EXPECT_GT(*run.trajectory.rows[0].holding_force, 1e-3);
}

}  // namespace
}  // namespace fingergait::sim::internal
