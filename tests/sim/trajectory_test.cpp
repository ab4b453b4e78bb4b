// Tests sim/src/trajectory.cpp: the phase kinds' names and the modes' text, each mode its
// fingers numbered from 1, modes separated by spaces.
#include "fingergait/sim/trajectory.h"

#include <gtest/gtest.h>

#include <vector>

namespace fingergait::sim {
namespace {

TEST(Trajectory, PhaseKindNames) {
  EXPECT_EQ(to_string(PhaseKind::roll), "roll");
  EXPECT_EQ(to_string(PhaseKind::gait), "gait");
  EXPECT_EQ(to_string(PhaseKind::slide), "slide");
  EXPECT_EQ(to_string(kind_of(Phase{SlidePhase{}})), "slide");
}

TEST(Trajectory, ModesString) {
  EXPECT_EQ(modes_string({}), "");
  EXPECT_EQ(modes_string({0b011}), "12");
  EXPECT_EQ(modes_string({0b011, 0b110}), "12 23");
  // Bits 1, 3 and 4: fingers 2, 4 and 5; a high finger is written in full.
  EXPECT_EQ(modes_string({0b11010, ContactMask{1} << 11 | 1}), "245 112");
}

}  // namespace
}  // namespace fingergait::sim
