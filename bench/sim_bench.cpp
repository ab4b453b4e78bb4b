// The rolling-manipulation example without frames: the whole 120° ellipse rotation of
// scenarios/ellipse_rotate_120.yaml (issue 3's speed target: under 0.5 s on this machine).
// Counters: accepted CVODE steps, right-hand-side evaluations, Box2D distance queries per
// step and the time per step, all per run; results in bench/README.md.
#include <benchmark/benchmark.h>

#include <string>

#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"

namespace fingergait {
namespace {

void run_example(benchmark::State& state, const std::string& file) {
  const sim::Scenario scenario = sim::load_scenario(std::string(FINGERGAIT_SCENARIO_DIR) + "/" + file);
  sim::RunResult result;
  for (auto _ : state) {
    result = sim::run_scenario(scenario);
    benchmark::DoNotOptimize(result.trajectory.rows.data());
  }
  if (result.failure) state.SkipWithError(result.failure->what());
  const sim::Trajectory& tr = result.trajectory;
  const double steps = static_cast<double>(tr.steps);
  state.counters["steps"] = steps;
  state.counters["rhs_evals"] = static_cast<double>(tr.rhs_evals);
  state.counters["rows"] = static_cast<double>(tr.rows.size());
  state.counters["box2d_per_step"] = static_cast<double>(tr.clearance_queries) / steps;
  state.counters["time_per_step"] = benchmark::Counter(
      steps * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate |
                                                           benchmark::Counter::kInvert);
}

void BM_EllipseRotate120(benchmark::State& state) { run_example(state, "ellipse_rotate_120.yaml"); }
BENCHMARK(BM_EllipseRotate120)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CircleRoll(benchmark::State& state) { run_example(state, "circle_roll.yaml"); }
BENCHMARK(BM_CircleRoll)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace fingergait
BENCHMARK_MAIN();
