// The rolling-manipulation example without frames: the whole 120° ellipse rotation of
// scenarios/ellipse_rotate_120.yaml (issue 3's speed target: under 0.5 s on this machine).
// Counters: accepted CVODE steps, right-hand-side evaluations, Box2D distance queries per
// step and the time per step, all per run; and a slide's cost per step against a roll's;
// results in bench/README.md.
#include <benchmark/benchmark.h>

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"
#include "gait.h"
#include "support/test_paths.h"
#include "support/three_fingers_on_ellipse.h"

namespace fingergait {
namespace {

void run_example(benchmark::State& state, const std::string& file) {
  const sim::Scenario scenario =
      record::load_scenario(std::string(FINGERGAIT_SOURCE_DIR) + "/scenarios/" + file);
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
  state.counters["time_per_step"] =
      benchmark::Counter(steps * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_EllipseRotate120(benchmark::State& state) { run_example(state, "ellipse_rotate_120.yaml"); }
BENCHMARK(BM_EllipseRotate120)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CircleRoll(benchmark::State& state) { run_example(state, "circle_roll.yaml"); }
BENCHMARK(BM_CircleRoll)->Unit(benchmark::kMillisecond)->UseRealTime();

// One whole gait of the 120° example (sim/src/gait.h: the lift's force-closure test, the
// posture choice, the transfer — direct line or RRT-Connect, with the margin first — and the
// approach), from the state where the example's run starts it; time per gait over all 12.
void BM_PlanGait_Example(benchmark::State& state) {
  const sim::Scenario sc = record::load_scenario(std::string(FINGERGAIT_SOURCE_DIR) +
                                                 "/scenarios/ellipse_rotate_120.yaml");
  const sim::RunResult run = sim::run_scenario(sc);
  if (run.failure) {
    state.SkipWithError(run.failure->what());
    return;
  }
  // The state before each gait phase: the last row of the phase before it.
  std::vector<std::pair<sim::State, const sim::GaitPhase*>> gaits;
  for (std::size_t k = 1; k < run.trajectory.rows.size(); ++k) {
    const sim::TrajectoryRow& before = run.trajectory.rows[k - 1];
    const sim::TrajectoryRow& row = run.trajectory.rows[k];
    if (row.phase == before.phase) continue;
    const auto* gait = std::get_if<sim::GaitPhase>(&sc.phases[static_cast<std::size_t>(row.phase)]);
    if (!gait) continue;
    gaits.push_back({sim::State{before.t, before.X_WO, before.q, before.contacts}, gait});
  }
  const sim::InterferenceChecker checker(sc.model);
  long queries = 0, iterations = 0, direct = 0;
  for (auto _ : state) {
    for (const auto& [s, gait] : gaits) {
      const sim::GaitOutcome out = sim::plan_gait(sc.model, checker, s, *gait);
      if (!out.motion) {
        state.SkipWithError(out.cause.c_str());
        return;
      }
      queries += out.clearance_queries;
      iterations += out.motion->planner_iterations;
      direct += out.motion->direct_transfer;
    }
  }
  const double n = static_cast<double>(state.iterations()) * static_cast<double>(gaits.size());
  state.counters["gaits"] = static_cast<double>(gaits.size());
  state.counters["per_gait"] =
      benchmark::Counter(n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["box2d_queries"] = static_cast<double>(queries) / n;
  state.counters["rrt_iterations"] = static_cast<double>(iterations) / n;
  state.counters["direct"] = static_cast<double>(direct) / n;
}
BENCHMARK(BM_PlanGait_Example)->Unit(benchmark::kMillisecond)->UseRealTime();

// A slide's cost per step against a roll's, from the same state: the hand of the 120°
// example with all three fingers on the ellipse (tests/support/three_fingers_on_ellipse.h,
// finger 3 near the right vertex), turning it
// by 10° in 1 s, once as a roll on all three and once with finger 3 sliding to u = 0.9 while
// fingers 1 and 2 hold (the sliding rates, the slip integral, the holders' force-closure
// roots and the holding-force LP at every logged row and root evaluation).
void run_phase(benchmark::State& state, const std::string& phase, bool loaded = false,
               bool limited = false) {
  sim::Scenario sc = record::parse_scenario(
      test_support::three_fingers_on_ellipse("  - " + phase + "\n"), "bench");
  // Finger 3 may press with at most 2, where the forces of least largest normal force ask up
  // to 14.9 of it: at every row they break its limit, and the limit scale's LP finds others.
  if (limited) sc.model.fingers[2].max_normal_force = 2.0;
  if (loaded) {
    // Gravity on a unit mass and a pushing force with a torque: two LPs per row.
    sim::Load gravity, push;
    gravity.gravity = Vec2(0.0, -9.81);
    gravity.mass = 1.0;
    push.force = Vec2(2.0, 1.0);
    push.torque = 0.5;
    sc.model.loads = {gravity, push};
  }
  const sim::State start = sim::initial_state(sc);
  const sim::PhaseRunner runner(sc.model);
  sim::Trajectory tr;
  for (auto _ : state) {
    sim::State s = start;
    tr = sim::Trajectory{};
    if (const auto failure = runner.run(sc.phases[0], 0, s, tr)) {
      state.SkipWithError(failure->what());
      return;
    }
    benchmark::DoNotOptimize(tr.rows.data());
  }
  const double steps = static_cast<double>(tr.steps);
  state.counters["steps"] = steps;
  state.counters["rhs_evals"] = static_cast<double>(tr.rhs_evals);
  state.counters["box2d_per_step"] = static_cast<double>(tr.clearance_queries) / steps;
  state.counters["time_per_step"] =
      benchmark::Counter(steps * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Roll_ThreeFingers(benchmark::State& state) {
  run_phase(state, "roll: {rotation_deg: 10, duration: 1.0}");
}
BENCHMARK(BM_Roll_ThreeFingers)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same roll against two loads (sim/load.h: the grip-force LP of each entry and the joint
// torques at every row): the target is at most 1.5× the unloaded roll's time per step.
void BM_Roll_ThreeFingers_Loaded(benchmark::State& state) {
  run_phase(state, "roll: {rotation_deg: 10, duration: 1.0}", true);
}
BENCHMARK(BM_Roll_ThreeFingers_Loaded)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same loaded roll within a limit that only other forces keep (sim/load.h: past_limit):
// the limit scale's LP (core/limit_scale.h) at every row, for both entries.
void BM_Roll_ThreeFingers_Limited(benchmark::State& state) {
  run_phase(state, "roll: {rotation_deg: 10, duration: 1.0}", true, true);
}
BENCHMARK(BM_Roll_ThreeFingers_Limited)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Slide_ThreeFingers(benchmark::State& state) {
  run_phase(state, "slide: {finger: 3, u: 0.9, rotation_deg: 10, duration: 1.0}");
}
BENCHMARK(BM_Slide_ThreeFingers)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace fingergait

BENCHMARK_MAIN();
