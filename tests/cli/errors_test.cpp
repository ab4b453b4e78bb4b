// Tests cli/errors.cpp, the command line's error boundary: bad input exits with 2, the
// environment (no GL context, a full disk) with 5 and "environment: ...", and a
// broken invariant inside the library — a run handed a state with a NaN joint angle — exits
// with 1 and "internal error: FILE:LINE: invariant failed: ...", not with the run-failure
// exit code 3.
#include "errors.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>

#include "fingergait/core/error.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"
#include "support/test_paths.h"

namespace fingergait {
namespace {

TEST(CliErrors, InputErrorExitsWith2) {
  EXPECT_EXIT(std::exit(cli::report_errors([]() -> int { throw InputError("x.yaml:3: bad"); })),
              testing::ExitedWithCode(2), "^fingergait: x\\.yaml:3: bad\n$");
}

TEST(CliErrors, EnvironmentErrorExitsWith5) {
  EXPECT_EXIT(std::exit(cli::report_errors([]() -> int {
                throw EnvironmentError("GlContext: no backend: OSMesa: x; EGL: y");
              })),
              testing::ExitedWithCode(5),
              "^fingergait: environment: GlContext: no backend: OSMesa: x; EGL: y\n$");
}

TEST(CliErrors, BrokenInvariantExitsWith1) {
  const auto broken_run = []() -> int {
    const sim::Scenario sc =
        record::load_scenario(std::string(FINGERGAIT_SOURCE_DIR) + "/scenarios/circle_roll.yaml");
    sim::State state = sim::initial_state(sc);
    state.q[0][1] = std::numeric_limits<double>::quiet_NaN();
    sim::Trajectory traj;
    const sim::PhaseRunner runner(sc.model);
    return runner.run(sc.phases.front(), 0, state, traj) ? 3 : 0;
  };
  EXPECT_EXIT(std::exit(cli::report_errors(broken_run)), testing::ExitedWithCode(1),
              "^fingergait: internal error: sim/src/simulator\\.cpp:[0-9]+: invariant failed: "
              "std::isfinite\\(state\\.q\\[i\\]\\[0\\]\\)");
}

}  // namespace
}  // namespace fingergait
