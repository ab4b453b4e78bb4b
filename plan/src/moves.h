// Private to plan. The moves of the search (search.h) and its open list: an entry is a move
// from a node, simulated only when it is taken (lazy). Each move holds only what its kind
// needs; the search loop (Search::advance) dispatches on them in its one std::visit.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "node.h"

namespace fingergait::plan::internal {

// Expand the node: its re-grasps go to the open list (Search::expand).
struct Expand {};

// The re-grasp `regrasp` from the node, then the roll after it with rolling_weight 0; the
// same roll with the other rolling weights goes to the open list (Search::regrasp_and_roll).
struct RegraspThenRoll {
  Regrasp regrasp;
};

// The roll after a re-grasp (the node) again, with another rolling_weight (Search::roll_after).
struct Reweight {
  double weight = 0.0;
};

// The roll after a re-grasp (the node) cut short: by exactly `progress` along the goal's path
// (goal_path.h: σ, signed; the rotation where it leads), with rolling_weight `weight`
// (Search::cut).
struct CutRoll {
  double progress = 0.0;
  double weight = 0.0;
};

// The roll after a re-grasp (the node) by `rotation` (a period's path is a pure rotation: its
// progress), to where the waypoint `back` stands turned by the object's period, then the gaits
// back to its grasp and the period repeated to the goal (Search::close).
struct ClosePeriod {
  double rotation = 0.0;
  double weight = 0.0;
  std::shared_ptr<const Waypoint> back;
};

using Move = std::variant<Expand, RegraspThenRoll, Reweight, CutRoll, ClosePeriod>;

// An entry of the open list: a move from `from`, with the search's estimate of the stages of
// the plan it leads to.
struct Entry {
  double f = 0.0;       // the stages expected in all
  double margin = 0.0;  // ties: the larger first
  long order = 0;       // then the earlier
  int crowd = 0;        // the crowding of its bin when pushed
  std::shared_ptr<const Node> from;
  Move move;
};

// The open list's order, as std::priority_queue wants it: whether a is taken after b. The
// entry with the fewest stages expected first, ties to the larger margin, then to the
// earlier entry, so that the search is deterministic.
struct Later {
  bool operator()(const Entry& a, const Entry& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.margin != b.margin) return a.margin < b.margin;
    return a.order > b.order;
  }
};
using Open = std::priority_queue<Entry, std::vector<Entry>, Later>;

// One best-first search at one margin target, kept between its turns (Search::advance): its
// open list, the nodes met, the crowding of each bin, and the plan found.
struct Frontier {
  explicit Frontier(double margin_target) : target(margin_target) {}
  double target = 0.0;
  bool started = false;  // the roots pushed
  Open open;
  long order = 0;
  // Nodes already met, by what matters for what can follow (Search::key_of).
  std::set<std::string> seen;
  // The nodes expanded so far per bin of progress (Search::advance).
  std::map<long, int> crowd;
  std::optional<Node> plan;
  long spent = 0;       // the rows this search simulated
  long closed_by = -1;  // `spent` when a period closed, else −1
  // Whether it can go on: its open list not empty and, with a plan, the search for a shorter
  // one not over (a closed period's plan is searched past for as many rows again).
  bool open_ended() const {
    if (started && open.empty()) return false;
    return !plan || (closed_by >= 0 && spent < 2 * closed_by);
  }
};

}  // namespace fingergait::plan::internal
