// Tests sim/src/phases/phase_context.cpp: the phase record and events it starts, the stop
// request, the clearance it reuses from the root function or queries afresh, and the rows it
// logs: copied state, force closure against GLPK, the critical friction against its closed
// form on a disk, the residual against a perturbation worked by hand, and in a slide the
// holders' figures without the slider, its holding force against GLPK.
#include "phases/phase_context.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/types.h"
#include "fingergait/sim/simulator.h"
#include "phases/slide.h"
#include "support/lp_force_closure.h"
#include "support/random_grasps.h"
#include "support/three_finger_disk.h"

namespace fingergait::sim::internal {
namespace {

using Fixture = test_support::DiskHand;

// GLPK's verdict on the disk R = 2's contacts at u, on tests/support's grasp map.
bool lp_closed(const std::vector<double>& u, double mu) {
  return test_support::lp_force_closure(test_support::ellipse_grasp_map(2.0, 2.0, mu, u));
}

TEST(PhaseContext, BeginsPhasesAndStampsEvents) {
  Fixture f;
  f.state.t = 1.25;
  PhaseContext ctx(f.model, f.checker, f.control, f.state, f.trajectory, 3);
  const PhaseRecord& rec = ctx.begin_phase(PhaseKind::gait, 0.5, 2);
  ASSERT_EQ(f.trajectory.phases.size(), 1u);
  EXPECT_EQ(&rec, &f.trajectory.phases.back());
  EXPECT_EQ(rec.kind, PhaseKind::gait);
  EXPECT_EQ(rec.t_start, 1.25);
  EXPECT_EQ(rec.t_end, 1.75);
  EXPECT_EQ(rec.finger, 2);
  EXPECT_FALSE(rec.stopped_by);
  EXPECT_EQ(ctx.begin_phase(PhaseKind::roll, 2.0).finger, -1);
  EXPECT_EQ(f.trajectory.phases.size(), 2u);
  f.state.t = 1.5;
  const Event e = ctx.event(EventKind::lift, 2);
  EXPECT_EQ(e.t, 1.5);
  EXPECT_EQ(e.phase, 3);
  EXPECT_EQ(e.kind, EventKind::lift);
  EXPECT_EQ(e.finger, 2);
  EXPECT_EQ(ctx.event(EventKind::end).finger, -1);
  EXPECT_TRUE(f.trajectory.events.empty());  // stamped, not appended
}

TEST(PhaseContext, StopsWhenAskedWithTheCause) {
  Fixture f;
  f.state.t = 0.75;
  {
    PhaseContext ctx(f.model, f.checker, f.control, f.state, f.trajectory, 1);
    EXPECT_NO_THROW(ctx.check_stop());  // no stop function
  }
  int asked = 0;
  f.control.stop = [&]() -> std::optional<std::string> {
    return ++asked < 2 ? std::nullopt : std::optional<std::string>("stopped by the test");
  };
  PhaseContext ctx(f.model, f.checker, f.control, f.state, f.trajectory, 1);
  EXPECT_NO_THROW(ctx.check_stop());
  try {
    ctx.check_stop();
    FAIL() << "no RunError";
  } catch (const RunError& e) {
    EXPECT_EQ(e.kind(), FailureKind::interrupted);
    EXPECT_STREQ(e.what(), "stopped by the test");
    EXPECT_EQ(e.t(), 0.75);
    EXPECT_EQ(e.phase(), 1);
  }
  EXPECT_EQ(asked, 2);
}

// The root function's report is reused only for the very state it was computed for; any
// other state (here: another touching mask) is queried, and the queries are counted.
TEST(PhaseContext, ClearanceReusesTheRootReportOnlyForItsState) {
  Fixture f;
  PhaseContext ctx(f.model, f.checker, f.control, f.state, f.trajectory, 0);
  ClearanceReport planted;
  planted.clearance = 123.0;
  planted.queries = 7;
  ctx.remember_root_report(f.state, planted);
  EXPECT_EQ(ctx.clearance_now().clearance, 123.0);
  EXPECT_EQ(ctx.last_clearance().clearance, 123.0);
  EXPECT_EQ(f.trajectory.clearance_queries, 0);  // counted where the root function ran

  f.state.contacts[2].touching = false;
  const ClearanceReport direct = f.checker.check(f.state.X_WO, f.state.q, {true, true, false});
  ASSERT_GT(direct.queries, 0);
  EXPECT_EQ(ctx.clearance_now().clearance, direct.clearance);
  EXPECT_EQ(ctx.last_clearance().closest, direct.closest);
  EXPECT_EQ(f.trajectory.clearance_queries, direct.queries);

  f.state.contacts[2].touching = true;
  ctx.forget_root_report();
  const ClearanceReport all = f.checker.check(f.state.X_WO, f.state.q, {true, true, true});
  EXPECT_EQ(ctx.clearance_now().clearance, all.clearance);
  EXPECT_EQ(f.trajectory.clearance_queries, direct.queries + all.queries);
  EXPECT_LT(all.clearance, 100.0);
}

TEST(PhaseContext, RollRowOfTwoFingersInTouch) {
  Fixture f;
  f.state.t = 0.5;
  f.state.contacts[2].touching = false;  // fingers 1 and 2 hold, 120° apart
  const std::vector<Contact> at_start = f.state.contacts;
  PhaseContext ctx(f.model, f.checker, f.control, f.state, f.trajectory, 2);
  ctx.log_row(PhaseKind::roll, at_start, 0.42);
  ASSERT_EQ(f.trajectory.rows.size(), 1u);
  const TrajectoryRow& row = f.trajectory.rows[0];
  EXPECT_EQ(row.t, 0.5);
  EXPECT_EQ(row.phase, 2);
  EXPECT_EQ(row.kind, PhaseKind::roll);
  EXPECT_EQ(row.X_WO.p, f.state.X_WO.p);
  EXPECT_EQ(row.q, f.state.q);
  ASSERT_EQ(row.contacts.size(), 3u);
  EXPECT_FALSE(row.contacts[2].touching);
  EXPECT_EQ(row.clearance, 0.42);
  EXPECT_EQ(row.slip, std::vector<double>(3, 0.0));
  EXPECT_FALSE(row.holding_force);
  EXPECT_FALSE(row.grip_force);
  EXPECT_TRUE(row.torque.empty());
  EXPECT_FALSE(row.past_limit);
  // Force closure as GLPK finds it, the one mode the two fingers, a positive margin.
  const std::vector<double> u{f.state.contacts[0].u, f.state.contacts[1].u};
  EXPECT_TRUE(lp_closed(u, f.model.mu));
  EXPECT_TRUE(row.fc);
  EXPECT_EQ(row.modes, std::vector<ContactMask>{0b011});
  EXPECT_GT(row.epsilon, 0.0);
  // Two contacts 120° apart on a disk hold it iff 2 atan μ ≥ 60°: μ* = tan 30°.
  EXPECT_NEAR(row.mu_critical, std::tan(30.0 * kDeg), 1e-8);
  // The state is the inverse kinematics' own: no residual to speak of.
  EXPECT_LT(row.residual, 1e-12);

  // Without the friction margin the row keeps +∞.
  f.control.friction_margin = false;
  ctx.log_row(PhaseKind::roll, at_start, 0.42);
  EXPECT_EQ(f.trajectory.rows.back().mu_critical, std::numeric_limits<double>::infinity());
}

// Turning finger 1's contact on its tip by δ (ψ + δ) moves the tip's contact point by
// 2 r sin(δ/2), turns its normal by δ (r δ as a length) and unbalances the rolled arcs by
// r δ: the residual is r δ.
TEST(PhaseContext, ResidualOfAContactTurnedOnTheTip) {
  Fixture f;
  const std::vector<Contact> at_start = f.state.contacts;
  const double delta = 1e-3, r = f.model.fingers[0].tip_radius;
  f.state.contacts[0].psi += delta;
  PhaseContext ctx(f.model, f.checker, f.control, f.state, f.trajectory, 0);
  ctx.log_row(PhaseKind::roll, at_start, 1.0);
  EXPECT_NEAR(f.trajectory.rows.back().residual, r * delta, 1e-12);
}

// A slide row: the grasp figures are the holders' (fingers 1 and 2; finger 3 slides), the
// slider at rest at its phase's start has no slip, and the holding force is GLPK's least
// total normal force against the slider's push f = f_n (n − σ μ_k t), σ the direction of its
// slip (here −1: the tip barely turns, v_t = −(R + r) u̇, and u grows).
TEST(PhaseContext, SlideRowIsTheHolders) {
  Fixture f;
  SlidePhase phase;
  phase.finger = 2;
  phase.u = 340.0 * kDeg;
  phase.normal_force = 1.5;
  phase.mu_kinetic = 0.25;
  phase.motion.duration = 0.5;
  phase.motion.rolling_weight = 1e12;
  const double u0 = f.state.contacts[2].u;
  const Slide slider{.model = f.model,
                     .phase = phase,
                     .path = ContactPath{u0, phase.u, f.state.t, phase.motion.duration},
                     .motion = ObjectMotion{f.state.X_WO, f.state.t, phase.motion.duration},
                     .slip = 0.0};
  const std::vector<Contact> at_start = f.state.contacts;
  PhaseContext ctx(f.model, f.checker, f.control, f.state, f.trajectory, 0);
  ctx.log_row(PhaseKind::slide, at_start, 1.0, &slider);
  const TrajectoryRow& row = f.trajectory.rows.back();
  EXPECT_EQ(row.kind, PhaseKind::slide);
  EXPECT_TRUE(row.contacts[2].touching);  // the row's contacts are the state's
  EXPECT_TRUE(row.fc);
  EXPECT_EQ(row.modes, std::vector<ContactMask>{0b011});  // without the slider's
  EXPECT_NEAR(row.mu_critical, std::tan(30.0 * kDeg), 1e-8);
  EXPECT_EQ(row.slip, std::vector<double>(3, 0.0));
  ASSERT_TRUE(row.holding_force);
  const double R = 2.0, n = phase.normal_force, mu_k = phase.mu_kinetic, sigma = -1.0;
  const Vec2 e(std::cos(u0), std::sin(u0)), t(-std::sin(u0), std::cos(u0));
  const Vec2 force = n * (-e - sigma * mu_k * t);
  const Wrench push(force.x(), force.y(), -sigma * mu_k * n * R);  // p × f, p = R e
  const std::vector<double> holders{f.state.contacts[0].u, f.state.contacts[1].u};
  const double reference = test_support::lp_holding_force(
      test_support::ellipse_grasp_map(R, R, f.model.mu, holders), push);
  EXPECT_NEAR(*row.holding_force, reference, 1e-9 * reference);
  EXPECT_FALSE(row.past_limit);
  EXPECT_LT(row.residual, 1e-12);

  // A bound below that force puts the row past the slide's own limit.
  SlidePhase bounded = phase;
  bounded.max_holding_force = 0.5 * reference;
  const Slide tight{.model = f.model,
                    .phase = bounded,
                    .path = slider.path,
                    .motion = slider.motion,
                    .slip = 0.0};
  ctx.log_row(PhaseKind::slide, at_start, 1.0, &tight);
  ASSERT_TRUE(f.trajectory.rows.back().past_limit);
  EXPECT_EQ(f.trajectory.rows.back().past_limit->limit, PastLimit::Limit::holding);

  // The kind and the slider go together: anything else is a broken invariant.
  EXPECT_THROW(ctx.log_row(PhaseKind::slide, at_start, 1.0), InternalError);
  EXPECT_THROW(ctx.log_row(PhaseKind::roll, at_start, 1.0, &slider), InternalError);
  EXPECT_EQ(f.trajectory.rows.size(), 2u);
}

}  // namespace
}  // namespace fingergait::sim::internal
