// Private to sim, for tests: the interference checker that queries every body–cap and
// body–body pair, the reference for the culled one (interference.h).
#pragma once

#include "fingergait/sim/interference.h"

namespace fingergait::sim {

struct InterferenceTesting {
  // A checker of `model` that culls (cull true, as InterferenceChecker(model)) or queries
  // every pair.
  static InterferenceChecker make(const Model& model, bool cull) {
    return InterferenceChecker(model, cull);
  }
};

}  // namespace fingergait::sim
