// Private to plan. The search's tuning (search.h): the numbers that shape what it tries and in
// which order, none of them part of a task. A Search owns one; the defaults are the planner's.
#pragma once

#include <cstddef>
#include <vector>

#include "fingergait/core/types.h"

namespace fingergait::plan::internal {

struct PlannerTuning {
  // The contact grid and the re-grasps simulated per node.
  int contact_grid = 48;
  int candidates = 8;
  // A re-grasp's gaits at most — this or the hand's number of fingers, whichever is more —,
  // and the partial re-grasps kept per level of their search. With 3 gaits at most for every
  // hand, a five-finger superellipse turned 180° (tests/plan/hidden) took 79,830 simulated
  // rows and 3.9 s; with 5, 1.4 s, and a five-finger disk turned −720° planned at all.
  int max_gaits = 3;
  std::size_t kept_per_level = 60;
  // The look-ahead's step and reach (rad of rotation).
  double horizon_step = 6.0 * kDeg;
  double horizon_max = 60.0 * kDeg;
  // Where the goal's translation leads (goal_path.h), a finger stopped within its first
  // look-ahead step is measured by that step halved up to this often (finger_roll.h).
  int first_step_halvings = 3;
  // The margins tried, best first, from the first at most start_fraction of the initial
  // grasp's ε (a plan's least ε is at most the initial one, and its gaits lose some): a plan
  // whose every row keeps ε at or above the first that succeeds is returned. 0.031 is twice
  // the least ε of the hand-written example of the paper's task (0.0155).
  std::vector<double> margin_targets = {0.2, 0.1, 0.06, 0.045, 0.031, 0.02, 0.01};
  double start_fraction = 0.9;
  // The targets' searches take turns (Search::schedule): in round r the search at the k-th
  // target may go on until it has simulated first_allowance · 2^r · margin_share^k rows.
  double first_allowance = 4000.0;
  double margin_share = 0.5;
  // A chosen initial grasp's pair has at least this ε when one can.
  double initial_pair_epsilon = 0.02;
  // The stages a chosen initial grasp of every finger counts as more than its estimate
  // (Search::advance; negative: fewer, since any of its fingers lifts without a helper put
  // down first). Grasps of three fingers count as their estimate.
  double extra_root_cost = -1.0;
  // Chosen initial grasps of three fingers: every triple_stride-th candidate contact of each
  // finger, and the triples of largest ε judged by their look-ahead (Search::triple_grasps).
  std::size_t triple_stride = 2;
  std::size_t triples_judged = 64;
  // The gaits and rolls the plan is made of.
  double gait_duration = 0.5;
  double lift = 0.3;
  int gait_samples = 10;
  double roll_rate = 24.0 * kDeg;  // rad per second of roll duration
  // A roll that meets an event is cut this fraction of its rotation short of it and written
  // until: end, so that it comes to rest there (a roll's path does not depend on how far it
  // goes, so the cut roll is the same motion up to where it stops).
  double event_backoff = 1e-3;
  // A slide (planner.allow_slide): its duration, and the step along its arc at which the
  // arc is checked to keep clear of the other contacts. Its path does not depend on the
  // duration (the rates are linear in the profile's rate), only the time it takes.
  double slide_duration = 0.5;
  double slide_arc_step = 2.0 * kDeg;
  // The redundancy resolutions a roll is tried with (the roll phase's rolling_weight): least
  // joint speed, and rolling penalised. How far a grasp rolls depends on it as
  // much as on the grasp: on the paper's task the initial grasp rolls 12.7° clockwise with
  // weight 0 (finger 2's second link meets the object) and 23.5° with weight 10. A weight of 1
  // between them was tried as well until 95b11e6: 5 % of the rolls of the random queries'
  // plans (bench/README.md) took it, but without it 389 of their 400 tasks plan instead of 387,
  // in 5 % less time, and the five-finger cam of tests/plan/hidden turned −240° takes 92,647
  // simulated rows instead of 181,045.
  std::vector<double> rolling_weights = {0.0, 10.0};
  // The stages a roll with rolling_weight > 0 counts as more than one (the search tries them
  // after the rolls of least joint speed that look as good).
  double reweight_cost = 1.0;
  // Crowding (Search::advance): the bin of rotation, and the stages added to an entry's
  // estimate per node expanded in its bin since it was pushed.
  double crowd_bin = 1.0 * kDeg;
  double crowding = 0.25;
  // The rotation a roll is expected to reach, for the search's estimate of the stages left.
  double expected_roll = 24.0 * kDeg;
  double greed = 1.0;
  // A roll is also offered cut at these fractions of the rotation its event allows, since
  // the furthest roll can leave the object where no re-grasp is possible.
  std::vector<double> roll_cuts = {1.0, 0.7, 0.45};

  // The least |sin q_2| of a rolling finger in a plan (Search::usable).
  double singular_margin = 0.02;
  // The most the plan's last roll is lengthened or shortened by after its replay, to take up
  // what a repeated period's copies turned more or less than the period (planner.cpp): a
  // rounding error's consequence, never a plan's shortfall.
  double trimmable = 1e-4;
  // The states whose look-ahead memos are kept (Search::look_from).
  std::size_t look_ahead_states = 256;
  // The rows the memo of simulations holds at most (simulation_memo.h): about 0.3 GB.
  std::size_t memo_rows = 600000;
  // A period's closing gaits at most, and the paths of them tried (close_to).
  int max_close_gaits = 10;
  int close_attempts = 12;
};

}  // namespace fingergait::plan::internal
