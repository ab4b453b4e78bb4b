// The gait transfer's path planner (sim/src/gait_path.h) on the transfers of the 120° example.
//
// The requests come from the committed trajectory of scenarios/ellipse_rotate_120.yaml
// (tests/golden/ellipse_rotate_120.csv), not from a fresh run, so the figures do not move
// with the simulator: for each gait phase, the row before it gives the object pose, every
// finger's joints and the contacts; the moving finger's transfer runs from its posture after
// the lift (the phase's `samples`-th row, when it was touching) to its posture above the new
// contact (`samples` rows before the phase's end, when it lands) or to its parking posture.
//   BM_GaitPath_Direct       every example transfer whose direct line is clear, in turn;
//                            time per transfer
//   BM_GaitPath_AllExample   every example transfer (the others need RRT-Connect between
//                            these end postures)
//   BM_GaitPath_Example/N    the transfer of gait phase N alone
//   BM_GaitPath_Rrt          the same transfers with min_clearance set halfway between the
//                            direct line's least clearance and the end postures', so the
//                            line is blocked and RRT-Connect plans each; time per transfer
//   BM_GaitPath_RrtSwing     the test's swing of one finger past another's tip (three
//                            fingers about a circle, tests/sim/gait_path_test.cpp)
// Counters: check_finger calls and RRT-Connect iterations per transfer, samples, found.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/record/compare.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/scenario.h"
#include "gait_path.h"
#include "support/test_paths.h"

namespace fingergait {
namespace {

using Joints = std::array<double, 3>;

struct Example {
  sim::Model model;
  std::vector<sim::GaitPathRequest> requests;
  std::vector<int> phase;  // the gait phase of each request
};

double clearance_of(const sim::InterferenceChecker& checker, const sim::GaitPathRequest& r,
                    const Joints& q) {
  auto all = r.q;
  all[static_cast<std::size_t>(r.finger)] = q;
  auto touching = r.touching;
  touching[static_cast<std::size_t>(r.finger)] = false;
  return checker.check_finger(r.finger, r.X_WO, all, touching).clearance;
}

const Example& example() {
  static const Example ex = [] {
    Example e;
    const sim::Scenario sc = record::load_scenario(std::string(FINGERGAIT_SOURCE_DIR) +
                                                   "/scenarios/ellipse_rotate_120.yaml");
    e.model = sc.model;
    const record::TrajectoryTable table = record::read_trajectory_csv(
        std::string(FINGERGAIT_SOURCE_DIR) + "/tests/golden/ellipse_rotate_120.csv");
    const int nf = table.fingers;
    const std::size_t c_phase = table.column("phase");
    const std::size_t c_x = table.column("x");
    auto num = [&](std::size_t row, std::size_t col) { return table.rows[row][col].value; };
    auto joints = [&](std::size_t row, int f) {
      const std::size_t c = table.column("q" + std::to_string(f + 1) + "_1");
      return Joints{num(row, c), num(row, c + 1), num(row, c + 2)};
    };
    auto touching = [&](std::size_t row, int f) {
      return num(row, table.column("contact" + std::to_string(f + 1))) != 0.0;
    };
    const sim::InterferenceChecker checker(e.model);
    for (std::size_t p = 0; p < sc.phases.size(); ++p) {
      const auto* gait = std::get_if<sim::GaitPhase>(&sc.phases[p]);
      if (!gait) continue;
      // The phase's rows, and the row before them.
      std::size_t first = 0;
      while (first < table.rows.size() && num(first, c_phase) != static_cast<double>(p)) ++first;
      std::size_t last = first;
      while (last + 1 < table.rows.size() && num(last + 1, c_phase) == static_cast<double>(p)) {
        ++last;
      }
      if (first == 0 || first >= table.rows.size()) continue;
      const std::size_t start = first - 1;
      const int f = gait->finger;
      const std::size_t n = static_cast<std::size_t>(gait->samples);
      sim::GaitPathRequest r;
      r.finger = f;
      r.X_WO = Pose2{Vec2(num(start, c_x), num(start, c_x + 1)), num(start, c_x + 2)};
      for (int i = 0; i < nf; ++i) {
        r.q.push_back(joints(start, i));
        r.touching.push_back(touching(start, i));
      }
      r.q_from = touching(start, f) ? joints(first + n - 1, f) : joints(start, f);
      r.q_to = touching(last, f) ? joints(last - n, f) : joints(last, f);
      r.samples = gait->samples;
      r.seed = gait->seed;
      if (!(clearance_of(checker, r, r.q_from) > 0.0) ||
          !(clearance_of(checker, r, r.q_to) > 0.0)) {
        continue;
      }
      e.requests.push_back(r);
      e.phase.push_back(static_cast<int>(p));
    }
    return e;
  }();
  return ex;
}

// The example's requests with the margin that blocks each direct line (those whose line
// has an interior sample closer than both ends).
std::vector<sim::GaitPathRequest> blocked_requests(const sim::InterferenceChecker& checker) {
  std::vector<sim::GaitPathRequest> out;
  for (sim::GaitPathRequest r : example().requests) {
    double line = std::numeric_limits<double>::infinity();
    for (int k = 1; k < 200; ++k) {
      Joints q{};
      for (std::size_t j = 0; j < 3; ++j) {
        q[j] = r.q_from[j] + k / 200.0 * std::remainder(r.q_to[j] - r.q_from[j], kTwoPi);
      }
      line = std::min(line, clearance_of(checker, r, q));
    }
    const double ends =
        std::min(clearance_of(checker, r, r.q_from), clearance_of(checker, r, r.q_to));
    if (!(line < ends)) continue;
    r.min_clearance = 0.5 * (line + ends);
    out.push_back(r);
  }
  return out;
}

void run(benchmark::State& state, const sim::Model& model, const sim::InterferenceChecker& checker,
         const std::vector<sim::GaitPathRequest>& requests) {
  if (requests.empty()) {
    state.SkipWithError("no transfers");
    return;
  }
  long checks = 0;
  long iterations = 0;
  long samples = 0;
  long found = 0;
  long direct = 0;
  for (auto _ : state) {
    checks = iterations = samples = found = direct = 0;
    for (const sim::GaitPathRequest& r : requests) {
      const sim::GaitPathResult res = sim::plan_gait_path(model, checker, r);
      benchmark::DoNotOptimize(res.path.data());
      checks += res.checks;
      iterations += res.iterations;
      samples += static_cast<long>(res.path.size());
      found += res.found ? 1 : 0;
      direct += res.direct ? 1 : 0;
    }
  }
  const double n = static_cast<double>(requests.size());
  state.counters["transfers"] = n;
  state.counters["found"] = static_cast<double>(found);
  state.counters["direct"] = static_cast<double>(direct);
  state.counters["checks"] = static_cast<double>(checks) / n;
  state.counters["iterations"] = static_cast<double>(iterations) / n;
  state.counters["samples"] = static_cast<double>(samples) / n;
  state.counters["per_transfer"] =
      benchmark::Counter(n * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_GaitPath_Direct(benchmark::State& state) {
  const Example& ex = example();
  const sim::InterferenceChecker checker(ex.model);
  std::vector<sim::GaitPathRequest> direct;
  for (const sim::GaitPathRequest& r : ex.requests) {
    if (sim::plan_gait_path(ex.model, checker, r).direct) direct.push_back(r);
  }
  run(state, ex.model, checker, direct);
}
BENCHMARK(BM_GaitPath_Direct)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GaitPath_AllExample(benchmark::State& state) {
  const Example& ex = example();
  const sim::InterferenceChecker checker(ex.model);
  run(state, ex.model, checker, ex.requests);
}
BENCHMARK(BM_GaitPath_AllExample)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GaitPath_Example(benchmark::State& state) {
  const Example& ex = example();
  const sim::InterferenceChecker checker(ex.model);
  const auto it = std::find(ex.phase.begin(), ex.phase.end(), static_cast<int>(state.range(0)));
  if (it == ex.phase.end()) {
    state.SkipWithError("not a transfer of the example");
    return;
  }
  run(state, ex.model, checker, {ex.requests[static_cast<std::size_t>(it - ex.phase.begin())]});
}
// The example's gait phases (4, 8 and 12 are rolls).
BENCHMARK(BM_GaitPath_Example)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Arg(5)
    ->Arg(6)
    ->Arg(7)
    ->Arg(9)
    ->Arg(10)
    ->Arg(11)
    ->Arg(13)
    ->Arg(14)
    ->Arg(15)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

void BM_GaitPath_Rrt(benchmark::State& state) {
  const Example& ex = example();
  const sim::InterferenceChecker checker(ex.model);
  run(state, ex.model, checker, blocked_requests(checker));
}
BENCHMARK(BM_GaitPath_Rrt)->Unit(benchmark::kMillisecond)->UseRealTime();

// Three fingers about a circle of radius 2, bases 7 from its centre; finger 1 swings by its
// first joint from −0.9 to 0.9 past finger 3's tip (the test's blocked line).
void BM_GaitPath_RrtSwing(benchmark::State& state) {
  sim::Model model;
  model.curve = make_circle(2.0);
  for (const double b : {90.0, 210.0, 330.0}) {
    sim::FingerModel f;
    const double a = b * kDeg;
    f.X_WB = Pose2{7.0 * Vec2(std::cos(a), std::sin(a)), a + kPi};
    f.links = {2.0, 2.0, 1.5};
    f.tip_radius = 0.7;
    f.link_width = 0.2;
    model.fingers.push_back(f);
  }
  const sim::InterferenceChecker checker(model);
  sim::GaitPathRequest r;
  r.finger = 0;
  r.X_WO = Pose2{Vec2(0.0, -6.0), 0.0};
  r.q_from = {-0.9, 0.0, 0.0};
  r.q_to = {0.9, 0.0, 0.0};
  r.q = {r.q_from, {kPi, 0.0, 0.0}, {-0.5, 0.0, 0.0}};
  r.touching = {false, false, false};
  std::vector<sim::GaitPathRequest> requests;
  for (std::uint32_t seed = 1; seed <= 10; ++seed) {
    r.seed = seed;
    requests.push_back(r);
  }
  run(state, model, checker, requests);
}
BENCHMARK(BM_GaitPath_RrtSwing)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace fingergait
BENCHMARK_MAIN();
