// What run.cpp shares with plan.cpp and render.cpp.
#pragma once

#include <memory>

#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"

namespace fingergait::python {

// A scenario as Python holds it: immutable once loaded, shared by the runs made from it.
struct ScenarioHandle {
  std::shared_ptr<const sim::Scenario> scenario;
};

// A finished (or failed) run and what it ran: the arrays, events, summary and directory
// writer of fingergait.Run read from it.
struct RunHandle {
  std::shared_ptr<const sim::Scenario> scenario;
  sim::RunResult result;
  double wall_s = 0.0;
};

}  // namespace fingergait::python
