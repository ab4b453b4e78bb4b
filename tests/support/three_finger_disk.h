// The hand the sim tests share: the disk R = 2 with μ = 0.7 (two contacts hold it iff they
// are 110° to 250° apart) and three fingers whose bases sit 7 from its centre at 90°, 210°
// and 330°, each pointing at it; links 2, 2, 1.5, tips r = 0.7, links 0.2 wide. The same
// hand as scenarios/tasks/disk_three_fingers_90.yaml (whose base poses are these to the
// printed digits).
#pragma once

#include <cmath>
#include <numbers>

#include "fingergait/core/curve.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/model.h"
#include "fingergait/sim/simulator.h"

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

// A contact at u (degrees) with link 3 along the disk's inward normal there.
inline sim::FingerPlacement disk_contact_at(double u_deg) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  sim::FingerPlacement p;
  p.u = u_deg * kDeg;
  p.phi3 = (u_deg + 180.0) * kDeg;
  return p;
}

// The hand's state with every finger at its home contact, 90°, 210° and 330°.
inline sim::State disk_home(const sim::Model& model) {
  sim::Scenario sc;
  sc.model = model;
  sc.initial = {disk_contact_at(90), disk_contact_at(210), disk_contact_at(330)};
  return sim::initial_state(sc);
}

// What a phase runner works on (sim/src/phases/), for the hand at home: the model, its
// interference checker, the run's control, the state and the trajectory it is written to.
struct DiskHand {
  sim::Model model = three_finger_disk();
  sim::InterferenceChecker checker{model};
  sim::RunControl control;
  sim::State state = disk_home(model);
  sim::Trajectory trajectory;
};

}  // namespace fingergait::test_support
