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

// An entry of the open list. `order` numbers the entries as they are pushed: the entry's
// grasp is the order-th of the pool, and its last move and the entry it came from the
// order-th of the tree.
struct Entry {
  int f = 0;  // gaits so far + fingers not yet at their spot
  int g = 0;  // gaits so far
  double margin = 0.0;
  long order = 0;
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
  // Every entry's grasp (nf spots from order · nf) and how it was reached.
  std::vector<int> pool;
  struct Step {
    long parent = -1;
    RegraspMove move;
  };
  std::vector<Step> tree;
  const auto grasp_of = [&](long order) {
    return std::span<const int>(pool.data() + order * static_cast<long>(nf), nf);
  };

  std::priority_queue<Entry, std::vector<Entry>, Later> open;
  std::unordered_set<Grasp, GraspHash, GraspEqual> closed;
  long order = 0;
  pool.insert(pool.end(), problem.from.begin(), problem.from.end());
  tree.push_back({});
  open.push(
      {misplaced(problem.from, problem.to), 0, std::numeric_limits<double>::infinity(), order++});
  long expansions = 0;
  while (!open.empty() && expansions < problem.max_expansions) {
    const Entry e = open.top();
    open.pop();
    const Grasp grasp(grasp_of(e.order).begin(), grasp_of(e.order).end());
    if (!closed.insert(grasp).second) continue;
    ++expansions;
    if (grasp == problem.to) {
      RegraspPath path{{}, e.margin, expansions};
      for (long k = e.order; tree[static_cast<std::size_t>(k)].parent >= 0;
           k = tree[static_cast<std::size_t>(k)].parent)
        path.moves.push_back(tree[static_cast<std::size_t>(k)].move);
      std::reverse(path.moves.begin(), path.moves.end());
      return path;
    }
    if (e.g >= problem.max_gaits) continue;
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
      scratch = grasp;
      for (int s = kParked; s < spots; ++s) {
        if (s == now) continue;
        if (problem.allowed && !problem.allowed(grasp, f, s)) continue;
        scratch[fi] = s;
        if (closed.contains(std::span<const int>(scratch))) continue;
        pool.insert(pool.end(), scratch.begin(), scratch.end());
        tree.push_back({e.order, {f, s}});
        open.push(
            {e.g + 1 + misplaced(scratch, problem.to), e.g + 1, std::min(e.margin, hold), order++});
      }
    }
  }
  return std::nullopt;
}

}  // namespace fingergait::plan
