// The hand the sim tests share: the disk R = 2 with μ = 0.7 (two contacts hold it iff they
// are 110° to 250° apart) and three fingers whose bases sit 7 from its centre at 90°, 210°
// and 330°, each pointing at it; links 2, 2, 1.5, tips r = 0.7, links 0.2 wide. The same
// hand as scenarios/tasks/disk_three_fingers_90.yaml (whose base poses are these to the
// printed digits).
#pragma once

#include <cmath>
#include <numbers>

#include "fingergait/core/curve.h"
#include "fingergait/sim/model.h"

namespace fingergait::test_support {

inline sim::Model three_finger_disk() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  sim::Model m;
  m.curve = make_circle(2.0);
  m.mu = 0.7;
  for (const double b : {90.0, 210.0, 330.0}) {
    sim::FingerModel f;
    f.X_WB = Pose2{7.0 * Vec2(std::cos(b * kDeg), std::sin(b * kDeg)), (b + 180.0) * kDeg};
    f.links = {2.0, 2.0, 1.5};
    f.tip_radius = 0.7;
    f.link_width = 0.2;
    m.fingers.push_back(f);
  }
  return m;
}

}  // namespace fingergait::test_support
