// The hidden tasks of issue 25 (tests/plan/hidden/), listed once for their test
// (tests/plan/hidden_tasks_test.cpp) and their benchmark (bench/plan_bench.cpp): the tasks
// that plan today, and those expected to plan that do not yet. A task moves from the second
// list to the first when it plans.
#pragma once

#include <array>

namespace fingergait::test_support {

// A task file of tests/plan/hidden/ and the largest residual its plan's rows may have (the
// planner keeps every row below 1e-8, tightening a plan's rtol where its replay drifts).
struct HiddenTask {
  const char* file;
  double max_residual = 1e-8;
};

// The hidden tasks that plan today.
inline constexpr std::array kHiddenTasks = {
    HiddenTask{"cam_three_fingers_180.yaml"},
    HiddenTask{"cam_four_fingers_minus270.yaml"},
    HiddenTask{"ellipse_two_fingers_30.yaml"},
    HiddenTask{"superellipse_five_fingers_180.yaml"},
    HiddenTask{"ellipse_four_fingers_minus720.yaml"},
    HiddenTask{"superellipse_four_fingers_mu025_minus90.yaml"},
    HiddenTask{"slender_ellipse_three_fingers_mu1_minus360.yaml"},
    HiddenTask{"superellipse_turn_and_move.yaml"},
    HiddenTask{"ellipse_quarter_turn_far_move.yaml"},
    HiddenTask{"cam_half_turn_and_move.yaml"},
    HiddenTask{"ellipse_translate.yaml"},
    HiddenTask{"disk_translate_far.yaml"},
    // Planned since a re-grasp may take as many gaits as the hand has fingers.
    HiddenTask{"superellipse_five_fingers_360.yaml"},
    HiddenTask{"disk_five_fingers_minus720.yaml"},
    HiddenTask{"cam_five_fingers_minus240.yaml"},
};

// Expected to plan, not planned today (the test's DISABLED_NotYet cases). None now: at
// d8ea4c7 superellipse_five_fingers_360.yaml gave "the budget of 200000 simulated rows ran out
// at 236°", disk_five_fingers_minus720.yaml "the budget of 400000 simulated rows ran out at
// 158.1°", cam_five_fingers_minus240.yaml "the budget of 200000 simulated rows ran out at
// 209.1°". The first two plan since a re-grasp may take as many gaits as the hand has fingers
// (plan/src/tuning.h: max_gaits), the cam since the default budget is 400000 rows a turn (now
// 600000; it took 357,508 then, 181,045 since the look-ahead stops at a straight elbow).
inline constexpr std::array<HiddenTask, 0> kHiddenTasksNotYet = {};

}  // namespace fingergait::test_support
