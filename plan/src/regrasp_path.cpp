// A* over grasps: regrasp_path.h.
#include "regrasp_path.h"

#include <algorithm>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <span>
#include <unordered_map>
#include <unordered_set>

namespace fingergait::plan {
namespace {

using Grasp = std::vector<int>;

// Grasps as keys, looked up by a span of the pool as well (heterogeneous lookup).
struct GraspHash {
  using is_transparent = void;
  std::size_t operator()(std::span<const int> g) const {
    std::size_t h = g.size();
    for (const int s : g) h = h * 1000003u ^ static_cast<std::size_t>(s + 1);
    return h;
  }
};
struct GraspEqual {
  using is_transparent = void;
  bool operator()(std::span<const int> a, std::span<const int> b) const {
    return std::ranges::equal(a, b);
  }
};

// An entry of the open list: the grasp reached from the expanded grasp `from` (an index into
// the expanded ones; −1: the start) by moving `finger` to `spot`. `order` numbers the entries
// as they would be pushed one a move. The moves of one finger from one grasp to spots other
// than its goal's share their estimate and margin and follow one another in `order`, so one
// entry stands for them all (`run`): taken, it puts the next of them on the list, the
// same entry it would have been had all been pushed at once.
struct Entry {
  int f = 0;  // gaits so far + fingers not yet at their spot
  int g = 0;  // gaits so far
  double margin = 0.0;
  long order = 0;
  int from = -1;
  RegraspMove move;
  bool run = false;
  long first = 0;  // a run's order at spot kParked: order = first + the spots passed over
};

struct Later {
  bool operator()(const Entry& a, const Entry& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.margin != b.margin) return a.margin < b.margin;
    return a.order > b.order;
  }
};

int misplaced(std::span<const int> g, const Grasp& to) {
  int n = 0;
  for (std::size_t i = 0; i < g.size(); ++i) n += g[i] != to[i] ? 1 : 0;
  return n;
}

}  // namespace

std::optional<RegraspPath> find_regrasp_path(const RegraspPathProblem& problem) {
  const std::size_t nf = problem.from.size();
  std::unordered_map<Grasp, double, GraspHash, GraspEqual> memo;
  Grasp scratch(nf);
  const auto epsilon = [&](const Grasp& g) {
    if (const auto it = memo.find(g); it != memo.end()) return it->second;
    return memo.emplace(g, problem.epsilon(g)).first->second;
  };
  // Every expanded grasp (nf spots from k · nf for the k-th) and the entry it was reached by:
  // the entries themselves hold only their move, so that the many never taken cost little.
  std::vector<int> pool;
  struct Step {
    int from = -1;  // the expanded grasp it was reached from
    RegraspMove move;
  };
  std::vector<Step> expanded;

  std::priority_queue<Entry, std::vector<Entry>, Later> open;
  std::unordered_set<Grasp, GraspHash, GraspEqual> closed;
  long order = 0;
  open.push({misplaced(problem.from, problem.to),
             0,
             std::numeric_limits<double>::infinity(),
             order++,
             -1,
             {}});
  Grasp grasp(nf);
  while (!open.empty() && static_cast<long>(expanded.size()) < problem.max_expansions) {
    const Entry e = open.top();
    open.pop();
    if (e.run) {
      // The run's next move: the next spot but the finger's own and its goal's.
      const auto fi = static_cast<std::size_t>(e.move.finger);
      const int now = pool[static_cast<std::size_t>(e.from) * nf + fi];
      const int spots = static_cast<int>(problem.spots[fi].size());
      int next = e.move.spot + 1;
      while (next == now || next == problem.to[fi]) ++next;
      if (next < spots) {
        Entry later = e;
        later.move.spot = next;
        later.order = e.first + (next + 1) - (now < next ? 1 : 0);
        open.push(later);
      }
    }
    if (e.from < 0) {
      grasp = problem.from;
    } else {
      // A move is judged when it is taken: whether it is allowed (a function of the grasp it
      // leaves and the move) and whether its grasp is closed (closed grasps stay closed). Every
      // move is numbered when its grasp is expanded, so the entries that pass keep the order
      // among themselves they would have had if the others had never been pushed, and of the
      // many pushed few are taken.
      std::copy_n(pool.begin() + static_cast<long>(e.from) * static_cast<long>(nf), nf,
                  grasp.begin());
      if (problem.allowed && !problem.allowed(grasp, e.move.finger, e.move.spot)) continue;
      grasp[static_cast<std::size_t>(e.move.finger)] = e.move.spot;
    }
    if (!closed.insert(grasp).second) continue;
    const int self = static_cast<int>(expanded.size());
    expanded.push_back({e.from, e.move});
    pool.insert(pool.end(), grasp.begin(), grasp.end());
    const long expansions = static_cast<long>(expanded.size());
    if (grasp == problem.to) {
      RegraspPath path{{}, e.margin, expansions};
      for (int k = self; expanded[static_cast<std::size_t>(k)].from >= 0;
           k = expanded[static_cast<std::size_t>(k)].from)
        path.moves.push_back(expanded[static_cast<std::size_t>(k)].move);
      std::reverse(path.moves.begin(), path.moves.end());
      return path;
    }
    if (e.g >= problem.max_gaits) continue;
    const int misplaced_now = e.f - e.g;
    for (std::size_t fi = 0; fi < nf; ++fi) {
      const int f = static_cast<int>(fi);
      const int now = grasp[fi];
      double hold = std::numeric_limits<double>::infinity();
      if (now != kParked) {
        scratch = grasp;
        scratch[fi] = kParked;
        hold = epsilon(scratch);
        if (hold < problem.target || hold <= 0.0) continue;
      }
      const int spots = static_cast<int>(problem.spots[fi].size());
      const int others_misplaced = misplaced_now - (now != problem.to[fi] ? 1 : 0);
      const double margin = std::min(e.margin, hold);
      // The spots in order, each numbered as a move of its own: the goal's spot (an estimate
      // one lower) alone, the others as one run from the first of them.
      const long first = order;
      const auto order_of = [&](int s) { return first + (s + 1) - (now < s ? 1 : 0); };
      order += spots;  // every spot from kParked on but `now`
      if (const int goal = problem.to[fi]; goal != now)
        open.push({e.g + 1 + others_misplaced, e.g + 1, margin, order_of(goal), self, {f, goal}});
      int s = kParked;
      while (s == now || s == problem.to[fi]) ++s;
      if (s < spots)
        open.push(
            {e.g + 2 + others_misplaced, e.g + 1, margin, order_of(s), self, {f, s}, true, first});
    }
  }
  return std::nullopt;
}

}  // namespace fingergait::plan
