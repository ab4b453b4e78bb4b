// `fingergait plan`'s search (plan/planner.h) on the shipped tasks and on the hidden tasks of
// tests/plan/hidden/ (issue 25): the wall time of one plan, with the plan's figures as
// counters (found, stages, gaits, the smallest ε, the simulated rows and the look-ahead's
// steps). Results in bench/README.md.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "fingergait/plan/planner.h"
#include "fingergait/plan/task.h"
#include "support/hidden_tasks.h"
#include "support/test_paths.h"

namespace fingergait {
namespace {

void plan_loaded(benchmark::State& state, const plan::Task& task);

// The task of `file` with the goal `goal_deg`, μ replaced when mu > 0, the initial grasp
// left to the planner when `choose_grasp`, and slides allowed when `allow_slide` (as well as
// when the task allows them).
void plan_task(benchmark::State& state, const std::string& file, double goal_deg, double mu = 0.0,
               bool choose_grasp = false, bool allow_slide = false) {
  plan::Task task =
      plan::load_task(std::string(FINGERGAIT_SOURCE_DIR) + "/scenarios/tasks/" + file);
  task.goal.rotation = goal_deg * (kTwoPi / 360.0);
  if (mu > 0.0) task.scenario.model.mu = mu;
  if (choose_grasp) {
    task.initial_given = false;
    task.scenario.initial.clear();
  }
  if (allow_slide) task.planner.allow_slide = true;
  plan_loaded(state, task);
}

// One whole search for `task` per iteration, the plan's figures as counters.
void plan_loaded(benchmark::State& state, const plan::Task& task) {
  plan::PlanResult r;
  for (auto _ : state) {
    r = plan::plan(task);
    benchmark::DoNotOptimize(r.stats.stages);
  }
  state.counters["found"] = r.found;
  state.counters["stages"] = r.stats.stages;
  state.counters["gaits"] = r.stats.gaits;
  state.counters["slides"] = r.stats.slides;
  state.counters["min_epsilon"] = r.stats.min_epsilon;
  state.counters["reached_deg"] = r.stats.rotation * (360.0 / kTwoPi);
  state.counters["rows"] = static_cast<double>(r.stats.simulated_rows);
  state.counters["look_ahead"] = static_cast<double>(r.stats.look_ahead_steps);
}

void BM_Plan_Disk90(benchmark::State& s) { plan_task(s, "disk_three_fingers_90.yaml", 90); }
void BM_Plan_DiskMinus90(benchmark::State& s) { plan_task(s, "disk_three_fingers_90.yaml", -90); }
void BM_Plan_DiskMinus360(benchmark::State& s) { plan_task(s, "disk_three_fingers_90.yaml", -360); }
void BM_Plan_Disk360(benchmark::State& s) { plan_task(s, "disk_three_fingers_90.yaml", 360); }
void BM_Plan_Ellipse120(benchmark::State& s) { plan_task(s, "ellipse_rotate_120.yaml", 120); }
void BM_Plan_Ellipse360FourFingers(benchmark::State& s) {
  plan_task(s, "ellipse_four_fingers_360.yaml", 360);
}
void BM_Plan_Superellipse90Mu02(benchmark::State& s) {
  plan_task(s, "superellipse_four_fingers_90.yaml", 90, 0.2);
}
void BM_Plan_Superellipse90Mu04(benchmark::State& s) {
  plan_task(s, "superellipse_four_fingers_90.yaml", 90);
}
void BM_Plan_Superellipse90Mu1(benchmark::State& s) {
  plan_task(s, "superellipse_four_fingers_90.yaml", 90, 1.0);
}
void BM_Plan_EggPoints120(benchmark::State& s) { plan_task(s, "egg_points_120.yaml", 120); }
void BM_Plan_Disk90Mu1(benchmark::State& s) { plan_task(s, "disk_three_fingers_90.yaml", 90, 1.0); }
void BM_Plan_EllipseMinus120(benchmark::State& s) { plan_task(s, "ellipse_rotate_120.yaml", -120); }
void BM_Plan_Ellipse120NoGrasp(benchmark::State& s) {
  plan_task(s, "ellipse_rotate_120.yaml", 120, 0.0, true);
}
void BM_Plan_EllipseMinus120NoGrasp(benchmark::State& s) {
  plan_task(s, "ellipse_rotate_120.yaml", -120, 0.0, true);
}
// Two full turns, planned as a half-turn period repeated (planner.h: Periods).
void BM_Plan_Ellipse720FourFingers(benchmark::State& s) {
  plan_task(s, "ellipse_four_fingers_360.yaml", 720);
}
void BM_Plan_Disk720(benchmark::State& s) { plan_task(s, "disk_three_fingers_90.yaml", 720); }
// The ellipse a full turn by three equal fingers 120° apart at mu = 0.4, and the disk a
// quarter turn by four at mu = 0.2, the initial grasps chosen.
void BM_Plan_Ellipse360ThreeFingers(benchmark::State& s) {
  plan_task(s, "ellipse_three_fingers_360.yaml", 360);
}
void BM_Plan_Disk90FourFingersMu02(benchmark::State& s) {
  plan_task(s, "disk_four_fingers_90.yaml", 90);
}
// Not found yet: the figures say how far the search gets.
void BM_Plan_Ellipse360(benchmark::State& s) { plan_task(s, "ellipse_rotate_360.yaml", 360); }
// With planner.allow_slide.
void BM_Plan_EllipseMinus120Slides(benchmark::State& s) {
  plan_task(s, "ellipse_slide_minus120.yaml", -120);
}
void BM_Plan_Ellipse720FourFingersSlides(benchmark::State& s) {
  plan_task(s, "ellipse_four_fingers_360.yaml", 720, 0.0, false, true);
}
BENCHMARK(BM_Plan_Disk90)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Plan_DiskMinus90)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Plan_DiskMinus360)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Plan_Disk360)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Plan_Ellipse120)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Plan_Ellipse360FourFingers)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_Plan_Superellipse90Mu02)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Plan_Superellipse90Mu04)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Plan_Superellipse90Mu1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Plan_EggPoints120)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Plan_Disk90Mu1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Plan_EllipseMinus120)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Plan_Ellipse120NoGrasp)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Plan_EllipseMinus120NoGrasp)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_Plan_Ellipse720FourFingers)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_Plan_Disk720)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Plan_Ellipse360ThreeFingers)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_Plan_Disk90FourFingersMu02)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_Plan_Ellipse360)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Plan_EllipseMinus120Slides)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_Plan_Ellipse720FourFingersSlides)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

// The hidden tasks of tests/plan/hidden/ as they are (the initial grasp chosen by the
// planner), one benchmark each, BM_PlanHidden/<file's stem>; the tasks that do not plan today
// (support/hidden_tasks.h) as BM_PlanHiddenNotYet/<stem>.
const bool hidden_registered = [] {
  const auto add = [](const std::string& group, const std::string& file) {
    const std::string path = std::string(FINGERGAIT_SOURCE_DIR) + "/tests/plan/hidden/" + file;
    benchmark::RegisterBenchmark(
        (group + "/" + std::filesystem::path(file).stem().string()).c_str(),
        [path](benchmark::State& s) { plan_loaded(s, plan::load_task(path)); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
  };
  for (const test_support::HiddenTask& t : test_support::kHiddenTasks) add("BM_PlanHidden", t.file);
  for (const test_support::HiddenTask& t : test_support::kHiddenTasksNotYet)
    add("BM_PlanHiddenNotYet", t.file);
  return true;
}();

}  // namespace
}  // namespace fingergait

BENCHMARK_MAIN();
