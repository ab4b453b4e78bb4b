// The 120° example of section 7.3 (scenarios/ellipse_rotate_120.yaml), simulated once per
// process for the tests and benchmarks that draw or read its trajectory.
#pragma once

#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"

namespace fingergait::test_support {

struct ExampleRun {
  sim::Scenario scenario;
  sim::RunResult result;
};

// Loaded and run on the first call (thread-safe), the same object on every later one.
const ExampleRun& example_run();

}  // namespace fingergait::test_support
