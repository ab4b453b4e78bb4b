// Tests sim/src/event.cpp: the texts of bodies, pairs and events, the forms summary.json and
// the messages carry.
#include "fingergait/sim/event.h"

#include <gtest/gtest.h>

#include "fingergait/sim/trajectory.h"

namespace fingergait::sim {
namespace {

Event of(EventKind kind, int finger = -1, int joint = -1) {
  Event e;
  e.kind = kind;
  e.finger = finger;
  e.joint = joint;
  return e;
}

TEST(Event, BodiesAndPairsAreNamedFromOne) {
  EXPECT_EQ(to_string(BodyId::object()), "object");
  EXPECT_EQ(to_string(BodyId::link_of(1, 2)), "finger 2 link 3");
  EXPECT_EQ(to_string(BodyId::tip_of(0)), "finger 1 tip");
  EXPECT_EQ(to_string(BodyPair{BodyId::tip_of(0), BodyId::link_of(0, 1)}),
            "finger 1 tip / finger 1 link 2");
  EXPECT_EQ(to_string(std::optional<BodyPair>()), "");
  EXPECT_NE(BodyId::link_of(0, 0), BodyId::tip_of(0));
}

TEST(Event, EveryKindHasItsText) {
  Event clearance = of(EventKind::clearance);
  clearance.pair = BodyPair{BodyId::link_of(0, 2), BodyId::object()};
  Event failure = of(EventKind::failure);
  failure.cause = "roll stopped at 1.00° of 2.00°: …";
  EXPECT_EQ(to_string(of(EventKind::end)), "end");
  EXPECT_EQ(to_string(of(EventKind::fc_lost)), "fc_lost");
  EXPECT_EQ(to_string(clearance), "clearance: finger 1 link 3 / object");
  EXPECT_EQ(to_string(of(EventKind::joint_limit, 0, 1)), "joint_limit: finger 1 joint 2");
  EXPECT_EQ(to_string(of(EventKind::holding_force)), "holding_force");
  EXPECT_EQ(to_string(of(EventKind::lift, 2)), "lift finger 3");
  EXPECT_EQ(to_string(of(EventKind::move, 2)), "move finger 3");
  EXPECT_EQ(to_string(of(EventKind::place, 2)), "place finger 3");
  EXPECT_EQ(to_string(of(EventKind::park, 2)), "park finger 3");
  EXPECT_EQ(to_string(failure), "failure: roll stopped at 1.00° of 2.00°: …");
}

TEST(Event, APhaseIsStoppedByItsEventOrElseByHowItFailed) {
  PhaseRecord rec;
  EXPECT_EQ(stopped_by_text(rec), "");
  rec.failed = FailureKind::interference;
  EXPECT_EQ(stopped_by_text(rec), "interference");
  rec.stopped_by = of(EventKind::fc_lost);
  EXPECT_EQ(stopped_by_text(rec), "fc_lost");
}

}  // namespace
}  // namespace fingergait::sim
