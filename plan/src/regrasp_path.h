// Private to plan. The shortest sequence of single-finger gaits from one grasp to another
// with the object held still: the connection the planner needs when a plan must arrive at
// a given grasp (planner.h: a period of a symmetric object ends in the grasp it started
// from, turned by the period).
//
// A grasp gives each finger a spot: parked (kParked), or in contact at one of the finger's
// spots (indices into spots[f], each a contact parameter u). A gait moves one finger f
// from its spot to another: when f touches, the other touching fingers hold the object
// alone while it moves, so they must be force-closure with ε ≥ target (and ε > 0); f then
// parks or is put down at the new spot. Every grasp on the way is force-closure: it
// contains the grasp that held while the last finger moved.
//
// The search is A* over grasps (Hart, Nilsson & Raphael 1968), one gait costing one, with
// the number of fingers not yet at their spot in `to` as the heuristic — admissible and
// consistent, since a gait moves one finger. Entries with equal estimates go by the larger
// margin (the least ε of the holds so far), then by the order they were found, so the
// result is deterministic. A grasp is closed when it is first taken.
#pragma once

#include <functional>
#include <optional>
#include <vector>

namespace fingergait::plan {

inline constexpr int kParked = -1;

struct RegraspPathProblem {
  std::vector<std::vector<double>> spots;  // per finger, the contacts (u) it may take
  std::vector<int> from, to;               // per finger, a spot index or kParked
  // ε of the fingers that touch in a grasp (spot indices per finger), 0 when they are not
  // force-closure. Called once per distinct grasp.
  std::function<double(const std::vector<int>& grasp)> epsilon;
  // Whether finger f may go to spot s from grasp g (f's tip clear of the other contacts, a
  // path not known to fail, …); nullptr allows every move.
  std::function<bool(const std::vector<int>& g, int f, int s)> allowed;
  double target = 0.0;
  int max_gaits = 6;
  long max_expansions = 400000;
};

struct RegraspMove {
  int finger = 0;
  int spot = kParked;
};

struct RegraspPath {
  std::vector<RegraspMove> moves;
  double margin = 0.0;  // the least ε of the grasps that held while a finger moved
  long expansions = 0;
};

// The shortest path of gaits from problem.from to problem.to, or nullopt when there is
// none within max_gaits gaits and max_expansions grasps taken.
std::optional<RegraspPath> find_regrasp_path(const RegraspPathProblem& problem);

}  // namespace fingergait::plan
