// Private to plan. What the search (search.h) builds: the nodes of its tree, the waypoints of
// their paths, and the candidate re-grasps it tries from a node.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fingergait/plan/planner.h"
#include "fingergait/sim/simulator.h"

namespace fingergait::plan::internal {

using Joints = std::array<double, 3>;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// A state a plan passed through after one of its stages (or at its start), which a later
// state turned by the period may return to (close_to).
struct Waypoint {
  sim::State state;
  double rotation = 0.0;
  std::size_t phases = 0;  // the plan's phases and stages up to it
  std::size_t stages = 0;
};

// A node of the search: the state after a stage and the plan that led there.
struct Node {
  sim::State state;
  std::vector<sim::Phase> phases;
  std::vector<StageRecord> stages;
  double min_epsilon = kInf;
  double min_clearance = kInf;
  double rotation = 0.0;  // achieved so far (rad, signed)
  double progress = 0.0;  // along the goal's path (goal_path.h: σ; the rotation where it leads)
  int gaits = 0;
  int slides = 0;
  int rolls = 0;
  int root = 0;  // the initial grasp it starts from (Search::roots_)
  std::vector<std::shared_ptr<const Waypoint>> path;  // after each stage, and the start
};

// Records where n stands as a waypoint of its path.
void mark(Node& n);

// What simulating phases from a node gave.
struct Simulated {
  sim::State state;
  sim::Trajectory trajectory;
  std::optional<sim::RunError> failure;
};

// One single-finger move of a re-grasp while the search builds it (Search::regrasps): made
// into its phase only when the re-grasp is complete (a level holds thousands of partial ones).
struct RegraspStep {
  enum class Kind { park, slide, move, place };
  Kind kind = Kind::park;
  int finger = 0;
  double u = 0.0;  // the contact moved to (not for park)
};

// The candidate re-grasps of a node as the search finds them (Search::regrasps), each a run
// of steps in one pool with its margin: a node has thousands, and only the few it keeps are
// made into their phases (a Regrasp).
struct RegraspOptions {
  struct Option {
    std::size_t first = 0, count = 0;  // its steps: steps[first, first + count)
    double margin = 0.0;               // as Regrasp::margin
  };
  std::vector<RegraspStep> steps;
  std::vector<Option> list;

  void add(std::span<const RegraspStep> s, double margin) {
    list.push_back(Option{steps.size(), s.size(), margin});
    steps.insert(steps.end(), s.begin(), s.end());
  }
  std::span<const RegraspStep> steps_of(std::size_t k) const {
    return {steps.data() + list[k].first, list[k].count};
  }
  std::size_t size() const { return list.size(); }
};

// One candidate re-grasp: its phases in order, single-finger gaits and (with
// planner.allow_slide) slides, and the grasp they are predicted to leave.
struct Regrasp {
  std::vector<sim::Phase> moves;
  std::string words;    // "place 3, move 1, park 3", "place 3, slide 1, park 3"
  double margin = 0.0;  // the least ε of the grasps that hold alone while a finger moves
};

}  // namespace fingergait::plan::internal
