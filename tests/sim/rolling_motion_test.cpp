// Tests sim/src/phases/rolling_motion.cpp: a short roll of tests/support's disk about a point
// off its centre, whose record must hold the commanded motion's closed form (the turn, the
// centre carried round c, nothing beyond it) and whose rows count one per accepted step
// besides the start, at rest at both ends; the refusal of a start at the clearance threshold;
// and the failure text of every event a motion that had to end can stop at, on a trajectory
// laid out by hand.
#include "phases/rolling_motion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/core/types.h"
#include "fingergait/sim/simulator.h"
#include "support/three_finger_disk.h"

namespace fingergait::sim::internal {
namespace {

using DiskHand = test_support::DiskHand;

// 12° in 0.2 s about c = (0.3, −0.2): the disk's centre ends at c + R(12°)(p_0 − c), p_0 = 0.
TEST(RollingMotion, ShortRollAboutAPointOffTheCentre) {
  DiskHand run;
  RollPhase roll;
  roll.rotation = 12.0 * kDeg;
  roll.center = Vec2(0.3, -0.2);
  roll.duration = 0.2;
  const ObjectMotion object{run.state.X_WO, 0.0, roll.duration, roll.rotation, roll.center};
  const MotionSpec spec{.roll = roll, .object = object, .holders = {0, 1, 2}, .slider = nullptr};
  PhaseContext ctx(run.model, run.checker, run.control, run.state, run.trajectory, 0);
  ctx.begin_phase(PhaseKind::roll, roll.duration);
  const Event ended = integrate_motion(ctx, spec);

  EXPECT_EQ(ended.kind, EventKind::end);
  EXPECT_EQ(ended.t, 0.2);
  ASSERT_EQ(run.trajectory.events.size(), 1u);
  EXPECT_EQ(run.trajectory.events[0].kind, EventKind::end);
  const Trajectory& tr = run.trajectory;
  // One row where the motion starts and one per accepted step.
  EXPECT_EQ(static_cast<long>(tr.rows.size()), tr.steps + 1);
  EXPECT_GT(tr.steps, 3);
  EXPECT_GE(tr.rhs_evals, tr.steps);
  EXPECT_GT(tr.clearance_queries, 0);
  EXPECT_EQ(tr.rows.front().t, 0.0);
  EXPECT_EQ(tr.rows.back().t, 0.2);
  for (std::size_t i = 1; i < tr.rows.size(); ++i) EXPECT_GT(tr.rows[i].t, tr.rows[i - 1].t);
  const double c = std::cos(roll.rotation), s = std::sin(roll.rotation);
  const Vec2 centre = roll.center + Vec2(c * -0.3 - s * 0.2, s * -0.3 + c * 0.2);
  EXPECT_NEAR((run.state.X_WO.p - centre).norm(), 0.0, 1e-9);
  EXPECT_NEAR(run.state.X_WO.theta, roll.rotation, 1e-9);
  const PhaseRecord& rec = tr.phases.back();
  EXPECT_EQ(rec.t_end, 0.2);
  EXPECT_NEAR(rec.rotation, roll.rotation, 1e-9);
  EXPECT_NEAR(rec.translation.norm(), 0.0, 1e-9);
  // The quintic profile starts and ends at rest: no joint moves there (and they do between).
  EXPECT_EQ(rec.joint_speed_first, 0.0);
  EXPECT_NEAR(rec.joint_speed_last, 0.0, 1e-12);
  double fastest = 0.0;
  for (std::size_t i = 1; i < tr.rows.size(); ++i)
    for (std::size_t f = 0; f < 3; ++f)
      for (int j = 0; j < 3; ++j)
        fastest = std::max(fastest, std::abs(tr.rows[i].q[f][j] - tr.rows[i - 1].q[f][j]) /
                                        (tr.rows[i].t - tr.rows[i - 1].t));
  EXPECT_GT(fastest, 0.1);
  for (const TrajectoryRow& row : tr.rows) {
    EXPECT_TRUE(row.fc);
    EXPECT_LT(row.residual, 1e-8);
  }
}

TEST(RollingMotion, AStartAtTheClearanceThresholdIsRefused) {
  DiskHand run;
  const ClearanceReport start = run.checker.check(run.state.X_WO, run.state.q, {true, true, true});
  run.model.clearance_threshold = start.clearance;  // at the threshold: refused too
  RollPhase roll;
  roll.rotation = 5.0 * kDeg;
  const ObjectMotion object{run.state.X_WO, 0.0, roll.duration, roll.rotation};
  const MotionSpec spec{.roll = roll, .object = object, .holders = {0, 1, 2}, .slider = nullptr};
  PhaseContext ctx(run.model, run.checker, run.control, run.state, run.trajectory, 0);
  ctx.begin_phase(PhaseKind::roll, roll.duration);
  try {
    integrate_motion(ctx, spec);
    FAIL() << "no RunError";
  } catch (const RunError& e) {
    EXPECT_EQ(e.kind(), FailureKind::interference);
    EXPECT_EQ(std::string(e.what()),
              "roll starts with clearance " + format_double(start.clearance) +
                  " at or below the threshold (" + to_string(start.closest) + ")");
  }
  EXPECT_TRUE(run.trajectory.rows.empty());
}

// fail_unfinished's text per event on a trajectory laid out by hand: phase 1's rows after one
// of phase 0, fingers 1 and 2 holding at u = π/2 and 7π/6.
struct Unfinished {
  DiskHand run;
  RollPhase roll;
  ObjectMotion object;
  SlidePhase slide;

  Unfinished() {
    run.state.contacts[2].touching = false;
    TrajectoryRow row;
    row.phase = 0;
    row.epsilon = 0.5;
    run.trajectory.rows.push_back(row);
    slide.max_holding_force = 2.0;
  }
  void add_row(double epsilon) {
    TrajectoryRow row;
    row.phase = 1;
    row.epsilon = epsilon;
    row.clearance = 0.0421;
    row.holding_force = 2.00004;
    run.trajectory.rows.push_back(row);
  }
  // The RunError's kind and text for `event`, of a slide when `sliding`.
  std::pair<FailureKind, std::string> fail(const Event& event, bool sliding = false) {
    PhaseContext ctx(run.model, run.checker, run.control, run.state, run.trajectory, 1);
    Slide slider{
        .model = run.model, .phase = slide, .path = ContactPath{}, .motion = object, .slip = 0.0};
    const MotionSpec spec{
        .roll = roll, .object = object, .holders = {0, 1}, .slider = sliding ? &slider : nullptr};
    try {
      fail_unfinished(ctx, spec, event, "roll stopped at 1.00° of 2.00°", 0.125);
    } catch (const RunError& e) {
      EXPECT_EQ(e.phase(), 1);
      return {e.kind(), e.what()};
    }
    return {FailureKind::solver, "no RunError"};
  }
};

Event of(EventKind kind) {
  Event e;
  e.kind = kind;
  return e;
}

TEST(RollingMotion, UnfinishedMotionsSayWhy) {
  const std::string prefix = "roll stopped at 1.00° of 2.00°: ";
  const std::string contacts = "{1: u = 1.571, 2: u = 3.665}";
  {
    // The ε of the row before, of this phase; with no such row, the ε at the start.
    Unfinished u;
    u.add_row(0.25);
    u.add_row(0.0);
    EXPECT_EQ(
        u.fail(of(EventKind::fc_lost)),
        std::pair(FailureKind::force_closure,
                  prefix + "contacts " + contacts + " are no longer force-closure (ε was 0.25)"));
    EXPECT_EQ(u.fail(of(EventKind::fc_lost), true).second,
              prefix + "holders " + contacts + " are no longer force-closure (ε was 0.25)");
  }
  Unfinished u;
  u.add_row(0.0);
  EXPECT_EQ(u.fail(of(EventKind::fc_lost)).second,
            prefix + "contacts " + contacts + " are no longer force-closure (ε was 0.125)");
  EXPECT_EQ(u.fail(of(EventKind::holding_force), true),
            std::pair(FailureKind::force_closure,
                      prefix + "the normal force the holders need to balance the slider reached "
                               "max_holding_force 2 (2)"));
  Event clearance = of(EventKind::clearance);
  clearance.pair = BodyPair{BodyId::link_of(0, 2), BodyId::object()};
  EXPECT_EQ(u.fail(clearance), std::pair(FailureKind::interference,
                                         prefix + "clearance finger 1 link 3 / object 0.0421"));
  Event load = of(EventKind::load_limit);
  load.cause = "load 1 cannot be held by fingers {1,2}";
  EXPECT_EQ(u.fail(load), std::pair(FailureKind::load_limit, prefix + load.cause));
  Event limit = of(EventKind::joint_limit);
  limit.finger = 1;
  limit.joint = 2;
  EXPECT_EQ(u.fail(limit),
            std::pair(FailureKind::joint_limit, prefix + "finger 2 joint 3 reached its limit"));
  // The end, or an event no rolling motion raises, is no failure to word: a bug.
  PhaseContext ctx(u.run.model, u.run.checker, u.run.control, u.run.state, u.run.trajectory, 1);
  const MotionSpec spec{.roll = u.roll, .object = u.object, .holders = {0, 1}, .slider = nullptr};
  EXPECT_THROW(fail_unfinished(ctx, spec, of(EventKind::end), "roll", 0.0), InternalError);
  EXPECT_THROW(fail_unfinished(ctx, spec, of(EventKind::lift), "roll", 0.0), InternalError);
}

}  // namespace
}  // namespace fingergait::sim::internal
