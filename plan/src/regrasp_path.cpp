// A* over grasps: regrasp_path.h.
#include "regrasp_path.h"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <queue>

namespace fingergait::plan {
namespace {

using Grasp = std::vector<int>;

struct Entry {
  int f = 0;  // gaits so far + fingers not yet at their spot
  int g = 0;  // gaits so far
  double margin = 0.0;
  long order = 0;
  Grasp grasp;
  std::shared_ptr<const std::vector<RegraspMove>> moves;
};

struct Later {
  bool operator()(const Entry& a, const Entry& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.margin != b.margin) return a.margin < b.margin;
    return a.order > b.order;
  }
};

int misplaced(const Grasp& g, const Grasp& to) {
  int n = 0;
  for (std::size_t i = 0; i < g.size(); ++i) n += g[i] != to[i] ? 1 : 0;
  return n;
}

}  // namespace

std::optional<RegraspPath> find_regrasp_path(const RegraspPathProblem& problem) {
  const std::size_t nf = problem.from.size();
  std::map<Grasp, double> memo;
  const auto epsilon = [&](const Grasp& g) {
    auto [it, fresh] = memo.try_emplace(g, 0.0);
    if (fresh) it->second = problem.epsilon(g);
    return it->second;
  };

  std::priority_queue<Entry, std::vector<Entry>, Later> open;
  std::map<Grasp, bool> closed;
  long order = 0;
  open.push({misplaced(problem.from, problem.to), 0, std::numeric_limits<double>::infinity(),
             order++, problem.from, std::make_shared<const std::vector<RegraspMove>>()});
  long expansions = 0;
  while (!open.empty() && expansions < problem.max_expansions) {
    Entry e = open.top();
    open.pop();
    if (!closed.try_emplace(e.grasp, true).second) continue;
    ++expansions;
    if (e.grasp == problem.to) return RegraspPath{*e.moves, e.margin, expansions};
    if (e.g >= problem.max_gaits) continue;
    for (std::size_t fi = 0; fi < nf; ++fi) {
      const int f = static_cast<int>(fi);
      const int now = e.grasp[fi];
      double hold = std::numeric_limits<double>::infinity();
      if (now != kParked) {
        Grasp without = e.grasp;
        without[fi] = kParked;
        hold = epsilon(without);
        if (hold < problem.target || hold <= 0.0) continue;
      }
      const int spots = static_cast<int>(problem.spots[fi].size());
      for (int s = kParked; s < spots; ++s) {
        if (s == now) continue;
        if (problem.allowed && !problem.allowed(e.grasp, f, s)) continue;
        Grasp next = e.grasp;
        next[fi] = s;
        if (closed.count(next) != 0) continue;
        auto moves = std::make_shared<std::vector<RegraspMove>>(*e.moves);
        moves->push_back({f, s});
        open.push({e.g + 1 + misplaced(next, problem.to), e.g + 1, std::min(e.margin, hold),
                   order++, std::move(next), std::move(moves)});
      }
    }
  }
  return std::nullopt;
}

}  // namespace fingergait::plan
