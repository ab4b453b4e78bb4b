// Tests sim/src/phases/roll.cpp on tests/support's disk hand: a roll refused for want of
// force closure, with its record; and the words of how far a roll that had to end got, by
// rotation, by translation or by time, for a load the fingers cannot carry from the start
// (until: end fails there, until: event stops there).
#include <gtest/gtest.h>

#include <string>

#include "fingergait/core/types.h"
#include "fingergait/sim/simulator.h"
#include "phases/phases.h"
#include "support/three_finger_disk.h"

namespace fingergait::sim::internal {
namespace {

struct DiskHand : test_support::DiskHand {
  // The RunError of the roll, checked for its kind and phase; "" when it ends well.
  std::string fails(const RollPhase& roll, FailureKind kind) {
    PhaseContext ctx(model, checker, control, state, trajectory, 1);
    try {
      run_roll(ctx, roll);
    } catch (const RunError& e) {
      EXPECT_EQ(e.kind(), kind);
      EXPECT_EQ(e.phase(), 1);
      return e.what();
    }
    return "";
  }
};

TEST(Roll, RefusedWithoutForceClosure) {
  DiskHand run;
  run.state.t = 3.0;
  run.state.contacts[1].touching = false;
  run.state.contacts[2].touching = false;
  RollPhase roll;
  roll.rotation = 10.0 * kDeg;
  roll.duration = 0.25;
  EXPECT_EQ(run.fails(roll, FailureKind::force_closure),
            "roll starts without force closure of the contacts {1: u = 1.571}");
  ASSERT_EQ(run.trajectory.phases.size(), 1u);
  EXPECT_EQ(run.trajectory.phases[0].kind, PhaseKind::roll);
  EXPECT_EQ(run.trajectory.phases[0].finger, -1);
  EXPECT_EQ(run.trajectory.phases[0].t_start, 3.0);
  EXPECT_EQ(run.trajectory.phases[0].t_end, 3.25);
  EXPECT_TRUE(run.trajectory.rows.empty());
}

// 50 downwards against fingers that may press with 1 each: past their limit at the first row.
void overload(DiskHand& run) {
  Load load;
  load.force = Vec2(0.0, -50.0);
  run.model.loads = {load};
  for (FingerModel& f : run.model.fingers) f.max_normal_force = 1.0;
}

TEST(Roll, HowFarARollThatHadToEndGot) {
  RollPhase turn;
  turn.rotation = 10.0 * kDeg;
  turn.duration = 0.25;
  RollPhase shift;
  shift.translation = Vec2(0.3, 0.4);
  shift.duration = 0.25;
  RollPhase still;
  still.duration = 0.25;
  for (const auto& [roll, progress] :
       {std::pair{turn, std::string("roll stopped at 0.00° of 10.00°: ")},
        {shift, "roll stopped at a translation of 0 of 0.5: "},
        {still, "roll stopped at t = 0 s of 0.25 s: "}}) {
    DiskHand run;
    overload(run);
    const std::string what = run.fails(roll, FailureKind::load_limit);
    EXPECT_EQ(what.rfind(progress, 0), 0u) << what;
    EXPECT_NE(what.find("above its max_normal_force 1 (load 1)"), std::string::npos) << what;
    ASSERT_EQ(run.trajectory.rows.size(), 1u);
    ASSERT_TRUE(run.trajectory.rows[0].past_limit);
    // The cause after the progress is the row's own reason.
    EXPECT_EQ(what.substr(progress.size()), run.trajectory.rows[0].past_limit->why);
  }
  // until: event: the same stop is the roll's end, no failure.
  DiskHand run;
  overload(run);
  turn.until = RollPhase::Until::event;
  EXPECT_EQ(run.fails(turn, FailureKind::load_limit), "");
  ASSERT_TRUE(run.trajectory.phases[0].stopped_by);
  EXPECT_EQ(run.trajectory.phases[0].stopped_by->kind, EventKind::load_limit);
  EXPECT_EQ(run.trajectory.phases[0].stopped_by->cause, run.trajectory.rows[0].past_limit->why);
}

}  // namespace
}  // namespace fingergait::sim::internal
