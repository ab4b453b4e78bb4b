// Force-closure tests per second against the qhull and GLPK peers, and the atlas sweep in
// cells per second (the benchmark section; results in bench/README.md).
//
// Force closure. For each n ∈ {3, 6, 12, 24} a fixed pool of kPoolSize grasps on the
// ellipse (4, 2.5) with μ = 0.3: contacts from test_support::random_contacts (seeded,
// circular separation ≥ 0.01), W = grasp_map (2n edge wrenches). Each benchmark cycles
// through the pool, one test per iteration, and reports tests per second as
// items_per_second. Counters: fc_fraction, the share of the pool that is force-closure
// (exact verdict of force_closure); disagree, the pool grasps on which the method's
// verdict differs from it (0 expected; the floating-point peers may differ on grasps
// within their tolerance of an FC-surface).
//
// Atlas. BM_AtlasNaiveLoop, the naive yardstick (below). compute_atlas on the same ellipse and μ, 3
// fingers at N = 256 (N³ cells) and 2 fingers at N = 2048 (N² cells), on all hardware threads
// (threads = 0) and on one, timed by wall clock; items_per_second is cells per second. The
// progress:1 rows pass a progress callback (a no-op), as the CLI does, which changes how
// compute_atlas schedules its threads.
#include <benchmark/benchmark.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "fingergait/core/atlas.h"
#include "fingergait/core/curve.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/grasp_modes.h"
#include "fingergait/core/types.h"
#include "fingergait/core/wrench.h"
#include "support/lp_force_closure.h"
#include "support/qhull_force_closure.h"
#include "support/random_grasps.h"

namespace fingergait {
namespace {

constexpr double kEllipseA = 4.0;
constexpr double kEllipseB = 2.5;
constexpr double kMu = 0.3;
constexpr double kMinSeparation = 0.01;
constexpr std::size_t kPoolSize = 1024;  // a power of two: the cycle index is masked
constexpr std::uint64_t kSeed = 20240531;

const Curve& ellipse() {
  static const std::shared_ptr<const Curve> curve = make_ellipse(kEllipseA, kEllipseB);
  return *curve;
}

struct Pool {
  std::vector<std::vector<Wrench>> grasps;  // grasp_map of each pool grasp
  std::vector<bool> verdict;                // force_closure of each
  double fc_fraction = 0.0;
};

// The pool for n contacts, built once per n from its own seed (so each n's pool does not
// depend on which other benchmarks ran first).
const Pool& pool(int n) {
  static std::array<std::unique_ptr<Pool>, 64> pools;
  std::unique_ptr<Pool>& slot = pools.at(static_cast<std::size_t>(n));
  if (!slot) {
    auto p = std::make_unique<Pool>();
    test_support::Rng rng(kSeed + static_cast<std::uint64_t>(n));
    std::size_t fc = 0;
    for (std::size_t i = 0; i < kPoolSize; ++i) {
      const std::vector<double> q = test_support::random_contacts(rng, n, kMinSeparation);
      p->grasps.push_back(grasp_map(ellipse(), q, kMu));
      const bool v = force_closure(p->grasps.back());
      p->verdict.push_back(v);
      fc += v ? 1 : 0;
    }
    p->fc_fraction = static_cast<double>(fc) / kPoolSize;
    slot = std::move(p);
  }
  return *slot;
}

// The methods compared, each behind a thin wrapper so that the call is direct.
struct Def31 {
  static bool test(std::span<const Wrench> w) { return force_closure_def31(w); }
};
struct Fast {
  static bool test(std::span<const Wrench> w) { return force_closure_fast(w); }
};
struct Dispatch {
  static bool test(std::span<const Wrench> w) { return force_closure(w); }
};
struct Qhull {
  static bool test(std::span<const Wrench> w) { return test_support::qhull_force_closure(w); }
};
struct Glpk {
  static bool test(std::span<const Wrench> w) { return test_support::lp_force_closure(w); }
};

template <class Method>
void BM_ForceClosure(benchmark::State& state) {
  const Pool& p = pool(static_cast<int>(state.range(0)));

  // Agreement with the exact verdict over the whole pool, outside the timed loop.
  std::size_t disagree = 0;
  for (std::size_t i = 0; i < kPoolSize; ++i)
    disagree += Method::test(p.grasps[i]) != p.verdict[i] ? 1 : 0;

  // One test per iteration, cycling through the pool.
  std::size_t i = 0;
  for (auto _ : state) {
    bool fc = Method::test(p.grasps[i]);
    benchmark::DoNotOptimize(fc);
    i = (i + 1) & (kPoolSize - 1);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["fc_fraction"] = p.fc_fraction;
  state.counters["disagree"] = static_cast<double>(disagree);
}

void fc_args(benchmark::internal::Benchmark* b) {
  b->ArgName("n");
  for (int n : {3, 6, 12, 24}) b->Arg(n);
}

BENCHMARK_TEMPLATE(BM_ForceClosure, Def31)->Apply(fc_args);
BENCHMARK_TEMPLATE(BM_ForceClosure, Fast)->Apply(fc_args);
BENCHMARK_TEMPLATE(BM_ForceClosure, Dispatch)->Apply(fc_args);
BENCHMARK_TEMPLATE(BM_ForceClosure, Qhull)->Apply(fc_args);
BENCHMARK_TEMPLATE(BM_ForceClosure, Glpk)->Apply(fc_args);

// The yardstick of `fingergait atlas --fingers 3 --res 256` (bench/README.md): a naive
// single-thread loop over the N³ cells of C_3 deciding Definition 3.1 (force_closure_def31)
// on each cell's six edge wrenches, taken from a table of the two at each of the N
// contact parameters; no FC-2 modes, no file, no figure. items_per_second: cells. With
// sorted:1 only the cells a < b < c are tested (force closure does not depend on the
// contacts' order, and two coinciding contacts never close), a sixth of them: the faster
// yardstick.
void BM_AtlasNaiveLoop(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const bool sorted = state.range(1) != 0;
  std::vector<std::array<Wrench, 2>> edges(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const std::array<double, 1> u{(i + 0.5) * kTwoPi / n};
    const std::vector<Wrench> w = grasp_map(ellipse(), u, kMu);
    edges[static_cast<std::size_t>(i)] = {w[0], w[1]};
  }
  std::uint64_t fc = 0;
  for (auto _ : state) {
    fc = 0;
    std::array<Wrench, 6> w;
    for (int a = 0; a < n; ++a)
      for (int b = sorted ? a + 1 : 0; b < n; ++b)
        for (int c = sorted ? b + 1 : 0; c < n; ++c) {
          const auto& ea = edges[static_cast<std::size_t>(a)];
          const auto& eb = edges[static_cast<std::size_t>(b)];
          const auto& ec = edges[static_cast<std::size_t>(c)];
          w = {ea[0], ea[1], eb[0], eb[1], ec[0], ec[1]};
          fc += force_closure_def31(w) ? 1 : 0;
        }
    benchmark::DoNotOptimize(fc);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n) * n * n);
  state.counters["fc_cells"] = static_cast<double>(fc);
}
BENCHMARK(BM_AtlasNaiveLoop)
    ->ArgNames({"res", "sorted"})
    ->Args({256, 0})
    ->Args({256, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// Args: fingers, res, threads (0: all hardware threads), progress (1: pass a callback).
void BM_AtlasSweep(benchmark::State& state) {
  AtlasRequest req;
  req.fingers = static_cast<int>(state.range(0));
  req.res = static_cast<int>(state.range(1));
  req.threads = static_cast<int>(state.range(2));
  const ProgressFn progress =
      state.range(3) != 0 ? ProgressFn([](double fraction) { benchmark::DoNotOptimize(fraction); })
                          : ProgressFn();
  std::uint64_t cells = 0, force_closure_cells = 0;
  for (auto _ : state) {
    const Atlas atlas = compute_atlas(ellipse(), kMu, req, progress);
    benchmark::DoNotOptimize(atlas.cells.data());
    cells += atlas.counts.cells;
    force_closure_cells = atlas.counts.force_closure;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(cells));
  state.counters["fc_fraction"] =
      static_cast<double>(force_closure_cells) /
      static_cast<double>(cells / static_cast<std::uint64_t>(state.iterations()));
}

BENCHMARK(BM_AtlasSweep)
    ->ArgNames({"fingers", "res", "threads", "progress"})
    ->Args({3, 256, 0, 0})
    ->Args({3, 256, 1, 0})
    ->Args({3, 256, 0, 1})
    ->Args({2, 2048, 0, 0})
    ->Args({2, 2048, 1, 0})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// FCGRASPID on n contacts evenly spaced round the ellipse (u_i = 2πi/n + 0.01): a dense
// grasp with many modes, the case the level-wise enumeration is for. Reports the modes.
void BM_FcGraspId(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<double> u;
  for (int i = 0; i < n; ++i) u.push_back(kTwoPi * i / n + 0.01);
  const std::vector<Wrench> w = grasp_map(ellipse(), u, kMu);
  std::size_t modes = 0;
  for (auto _ : state) {
    const std::vector<ContactMask> m = fc_grasp_id(w);
    benchmark::DoNotOptimize(m.data());
    modes = m.size();
  }
  state.counters["modes"] = static_cast<double>(modes);
}

BENCHMARK(BM_FcGraspId)
    ->ArgName("contacts")
    ->Arg(3)
    ->Arg(6)
    ->Arg(12)
    ->Arg(24)
    ->Arg(48)
    ->Unit(benchmark::kMillisecond);

// One whole `fingergait fc` query, the C++ side of the Python fg.fc call
// (bench/python_fc_bench.py): the SPEC parsed, the contacts checked, the grasp map, the
// verdict, FCGRASPID's modes and ε, on the README's grasp of the ellipse (4, 2.5), μ = 0.3,
// u = (0, 3.14159, 1.5) (force-closure, one mode {1,2}).
void BM_FcQuery(benchmark::State& state) {
  const std::vector<double> u{0.0, 3.14159, 1.5};
  for (auto _ : state) {
    const std::shared_ptr<const Curve> curve = parse_object_spec("ellipse:4,2.5");
    check_contacts(u, "contacts");
    const std::vector<Wrench> w = grasp_map(*curve, u, kMu);
    const bool fc = force_closure(w);
    const std::vector<ContactMask> modes = fc ? fc_grasp_id(w) : std::vector<ContactMask>{};
    std::vector<std::vector<int>> lists;
    for (const ContactMask m : modes) lists.push_back(contacts_of(m));
    const double eps = epsilon_l1(w, curve->max_radius());
    benchmark::DoNotOptimize(lists.data());
    benchmark::DoNotOptimize(eps);
  }
}

BENCHMARK(BM_FcQuery)->Unit(benchmark::kMicrosecond);

// The force-closure verdict alone of the six unit wrenches ±e_i (the C++ side of
// fg.fc_wrenches on the same (6, 3) array).
void BM_FcWrenchesQuery(benchmark::State& state) {
  const std::vector<Wrench> w{Wrench(1, 0, 0),  Wrench(0, 1, 0),  Wrench(0, 0, 1),
                              Wrench(-1, 0, 0), Wrench(0, -1, 0), Wrench(0, 0, -1)};
  for (auto _ : state) benchmark::DoNotOptimize(force_closure(w));
}

BENCHMARK(BM_FcWrenchesQuery)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace fingergait

BENCHMARK_MAIN();
