// Private to plan. The search's memo of simulations (Search::simulate). The same phases run
// from the same state, numbered from the same index, give the same result bit for bit
// (sim/simulator.h: PhaseRunner), and the searches at the several margin targets
// (search.h: Search::schedule) take many of the same moves from the same nodes: on the
// five-finger cam turned −240° of tests/plan/hidden, 29 % of the rows simulated were such
// repeats. A repeat is answered from the memo, and the search counts its rows as if they
// were simulated again, so that its budget, its moves and its plan are the same as without
// the memo.
//
// The key holds every number the result depends on, as its bytes: the state (time, pose,
// joints, contacts), the index of the first phase, and every field of every phase (a field
// added to a phase must be added to phase_key: static_asserts on the phases' sizes say so).
// Only complete simulations are kept (not one that a stop or the budget cut short), with
// their rows slimmed to what the search reads (Search::usable, margins, holds, progress_to):
// modes, slip and torques dropped. The memo keeps at most max_rows rows, dropping the oldest
// entries first, so that its memory is bounded and what it holds depends only on the
// sequence of simulations, not on the machine.
#pragma once

#include <cstddef>
#include <deque>
#include <span>
#include <string>
#include <unordered_map>

#include "fingergait/sim/simulator.h"
#include "node.h"

namespace fingergait::plan::internal {

class SimulationMemo {
 public:
  explicit SimulationMemo(std::size_t max_rows) : max_rows_(max_rows) {}

  // The key of `phases` simulated from `from`, numbered from first_index.
  static std::string key_of(const sim::State& from, std::span<const sim::Phase> phases,
                            int first_index);
  // The simulation of `key` and the number of phases it ran (the last one the one that failed,
  // if any); nullptr when it is not held.
  struct Held {
    Simulated result;
    std::size_t phases_run = 0;
  };
  const Held* find(const std::string& key) const;
  // Keeps `result` under `key`, its rows slimmed; drops the oldest entries past max_rows.
  void add(std::string key, Simulated result, std::size_t phases_run);

  // Rows of a trajectory with only what the search reads: modes, slip and torques dropped.
  static void slim(sim::Trajectory& trajectory);

 private:
  std::size_t max_rows_;
  std::size_t rows_ = 0;
  std::unordered_map<std::string, Held> held_;
  std::deque<std::string> order_;  // the keys, oldest first
};

}  // namespace fingergait::plan::internal
