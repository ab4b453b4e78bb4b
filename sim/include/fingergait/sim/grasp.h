// The grasp of the fingers in touch: force closure (Definition 3.1), the FC contact modes
// (FCGRASPID, section 5) over finger indices, and the margin ε (Ferrari–Canny L1,
// core/force_closure.h), as the simulator logs them at every step.
#pragma once

#include <string>
#include <vector>

#include "fingergait/core/grasp_modes.h"
#include "fingergait/sim/model.h"

namespace fingergait::sim {

// The indices (0-based) of the fingers in touch, in order.
std::vector<int> touching_fingers(const State& s);
std::vector<bool> touching_mask(const State& s);

// Force closure, contact modes and margin of the contacts in touch. With fewer than two
// contacts: not force-closure, no modes, ε = 0; ε is 0 whenever fc is false.
struct GraspReport {
  bool fc = false;
  std::vector<ContactMask> modes;  // bit i: finger i (0-based)
  double epsilon = 0.0;
};
GraspReport grasp_report(const Model& model, const State& s);

// "{1,3}": finger numbers from 1.
std::string finger_list(const std::vector<int>& fingers);
// "{1: u = 1.562, 3: u = 4.845}": the fingers (0-based in, numbered from 1 out) with their
// contact parameters, to 4 significant digits, for messages.
std::string contact_list(const State& s, const std::vector<int>& fingers);

}  // namespace fingergait::sim
