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

// The state of one search: the open list, the closed grasps, ε of the grasps met, and
// every expanded grasp (nf spots from k · nf for the k-th) with the entry it was reached by
// (the entries themselves hold only their move, so that the many never taken cost little).
class Search {
 public:
  explicit Search(const RegraspPathProblem& problem)
      : problem_(problem), nf_(problem.from.size()), scratch_(nf_), grasp_(nf_) {}

  std::optional<RegraspPath> run() {
    open_.push({misplaced(problem_.from, problem_.to),
                0,
                std::numeric_limits<double>::infinity(),
                order_++,
                -1,
                {}});
    while (!open_.empty() && static_cast<long>(expanded_.size()) < problem_.max_expansions) {
      const Entry e = open_.top();
      open_.pop();
      if (e.run) push_rest_of_run(e);
      if (!take(e)) continue;
      const int self = static_cast<int>(expanded_.size());
      expanded_.push_back({e.from, e.move});
      pool_.insert(pool_.end(), grasp_.begin(), grasp_.end());
      if (grasp_ == problem_.to) return path_to(self, e.margin);
      if (e.g < problem_.max_gaits) push_moves(e, self);
    }
    return std::nullopt;
  }

 private:
  struct Step {
    int from = -1;  // the expanded grasp it was reached from
    RegraspMove move;
  };

  double epsilon(const Grasp& g) {
    if (const auto it = memo_.find(g); it != memo_.end()) return it->second;
    return memo_.emplace(g, problem_.epsilon(g)).first->second;
  }

  // A run's next move, pushed when the run is taken: the next spot but the finger's own and
  // its goal's.
  void push_rest_of_run(const Entry& e) {
    const auto fi = static_cast<std::size_t>(e.move.finger);
    const int now = pool_[static_cast<std::size_t>(e.from) * nf_ + fi];
    const int spots = static_cast<int>(problem_.spots[fi].size());
    int next = e.move.spot + 1;
    while (next == now || next == problem_.to[fi]) ++next;
    if (next < spots) {
      Entry later = e;
      later.move.spot = next;
      later.order = e.first + (next + 1) - (now < next ? 1 : 0);
      open_.push(later);
    }
  }

  // The entry's grasp into grasp_, and whether it is to be expanded. A move is judged when
  // it is taken: whether it is allowed (a function of the grasp it leaves and the move) and
  // whether its grasp is closed (closed grasps stay closed). Every move is numbered when its
  // grasp is expanded, so the entries that pass keep the order among themselves they would
  // have had if the others had never been pushed, and of the many pushed few are taken.
  bool take(const Entry& e) {
    if (e.from < 0) {
      grasp_ = problem_.from;
    } else {
      std::copy_n(pool_.begin() + static_cast<long>(e.from) * static_cast<long>(nf_), nf_,
                  grasp_.begin());
      if (problem_.allowed && !problem_.allowed(grasp_, e.move.finger, e.move.spot)) return false;
      grasp_[static_cast<std::size_t>(e.move.finger)] = e.move.spot;
    }
    return closed_.insert(grasp_).second;
  }

  // The gaits from grasp_ (expanded as `self`, reached by e): each finger whose lifting
  // leaves a hold of ε ≥ target moves to its goal's spot (an estimate one lower) alone, and
  // to the other spots as one run from the first of them; every spot is numbered as a move
  // of its own. A move whose estimate exceeds max_gaits is not pushed: the heuristic being
  // consistent, nothing reached through it is the goal within max_gaits gaits, and every
  // entry within them is taken before it would be, so the path, its expansions and the
  // failures are the same without it (a failing search took such entries for four fifths
  // of its expansions). A finger none of whose moves is pushed is passed over before its
  // hold is asked for and without numbers of its own: the numbers need only keep the order
  // of the entries pushed, and leaving a range out keeps it.
  void push_moves(const Entry& e, int self) {
    const int misplaced_now = e.f - e.g;
    for (std::size_t fi = 0; fi < nf_; ++fi) {
      const int f = static_cast<int>(fi);
      const int now = grasp_[fi];
      const int goal = problem_.to[fi];
      const int spots = static_cast<int>(problem_.spots[fi].size());
      const int others_misplaced = misplaced_now - (now != goal ? 1 : 0);
      const int f_goal = e.g + 1 + others_misplaced, f_run = f_goal + 1;
      int s = kParked;
      while (s == now || s == goal) ++s;
      const bool to_goal = goal != now && f_goal <= problem_.max_gaits;
      const bool to_others = s < spots && f_run <= problem_.max_gaits;
      if (!to_goal && !to_others) continue;
      double hold = std::numeric_limits<double>::infinity();
      if (now != kParked) {
        scratch_ = grasp_;
        scratch_[fi] = kParked;
        hold = epsilon(scratch_);
        if (hold < problem_.target || hold <= 0.0) continue;
      }
      const double margin = std::min(e.margin, hold);
      const long first = order_;
      const auto order_of = [&](int spot) { return first + (spot + 1) - (now < spot ? 1 : 0); };
      order_ += spots;  // every spot from kParked on but `now`
      if (to_goal) open_.push({f_goal, e.g + 1, margin, order_of(goal), self, {f, goal}});
      if (to_others) open_.push({f_run, e.g + 1, margin, order_of(s), self, {f, s}, true, first});
    }
  }

  // The moves from the start to the expanded grasp k.
  RegraspPath path_to(int k, double margin) const {
    RegraspPath path{{}, margin, static_cast<long>(expanded_.size())};
    for (; expanded_[static_cast<std::size_t>(k)].from >= 0;
         k = expanded_[static_cast<std::size_t>(k)].from)
      path.moves.push_back(expanded_[static_cast<std::size_t>(k)].move);
    std::reverse(path.moves.begin(), path.moves.end());
    return path;
  }

  const RegraspPathProblem& problem_;
  const std::size_t nf_;
  std::unordered_map<Grasp, double, GraspHash, GraspEqual> memo_;
  Grasp scratch_;
  Grasp grasp_;
  std::vector<int> pool_;
  std::vector<Step> expanded_;
  std::priority_queue<Entry, std::vector<Entry>, Later> open_;
  std::unordered_set<Grasp, GraspHash, GraspEqual> closed_;
  long order_ = 0;
};

}  // namespace

std::optional<RegraspPath> find_regrasp_path(const RegraspPathProblem& problem) {
  return Search(problem).run();
}

}  // namespace fingergait::plan
