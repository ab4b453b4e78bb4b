// What the tests of the search's moves (moves_test, search_test, search_rolls_test,
// search_regrasps_test) start from: the paper's task and its first node. Private to tests/plan.
#pragma once

#include <filesystem>
#include <memory>

#include "fingergait/plan/task.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/simulator.h"
#include "node.h"
#include "support/test_paths.h"

namespace fingergait::plan::internal {

// scenarios/tasks/ellipse_rotate_120.yaml: the ellipse (4, 2.5) turned 120°, μ 0.3, three fingers.
inline Task paper_task() {
  return load_task(
      (std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios/tasks/ellipse_rotate_120.yaml")
          .lexically_normal()
          .string());
}

// The node at the task's initial grasp, as the search starts from it.
inline std::shared_ptr<Node> start_node(const Task& task) {
  auto n = std::make_shared<Node>();
  n->state = sim::initial_state(task.scenario);
  n->min_epsilon = sim::grasp_report(task.scenario.model, n->state).epsilon;
  mark(*n);
  return n;
}

}  // namespace fingergait::plan::internal
