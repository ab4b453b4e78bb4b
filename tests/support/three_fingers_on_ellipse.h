// The hand and initial grasp of scenarios/ellipse_rotate_120.yaml with all three fingers on
// the ellipse (tests/support/three_fingers_on_ellipse.yaml, which tests/python reads too):
// finger 3 on the top side near the right vertex, u = 1.2217 (70°), where it can slide while
// fingers 1 and 2 hold the object in force closure.
#pragma once

#include <string>

namespace fingergait::test_support {

// The contact of finger 3 in that grasp.
inline constexpr double kThreeFingersU3 = 1.2217304763960306;

// The scenario text: the file, then "phases:" and `phases` (entries such as
// "  - slide: {finger: 3, u: 0.9}\n").
std::string three_fingers_on_ellipse(const std::string& phases);

// The line of that text on which the first phase entry stands (for messages that name it).
int three_fingers_on_ellipse_phase_line();

}  // namespace fingergait::test_support
