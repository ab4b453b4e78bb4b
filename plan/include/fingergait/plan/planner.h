// Roll-and-gait planning over the contact C-space: from a task (task.h: Task) to a
// scenario that `fingergait run` replays, rolling the object to its goal rotation with
// finger gaits between the rolls.
//
// The search is a best-first search over stages (Goodwine & Burdick 2002's strata: a stage either
// rolls with the set of touching fingers fixed, or re-grasps by single-finger gaits that
// switch between FC contact modes; Leveroni & Salisbury 1996 plan such re-grasps in contact
// space). A node is the state after a roll; expanding it ranks its re-grasps, each to be
// followed by a roll:
//   1. the fingers' candidate contacts: u on a grid of contact_grid values, kept when the
//      finger reaches the contact and its approach (placement.h) and the tip keeps clear of
//      the other contacts;
//   2. the re-grasps: relocate one touching finger f to u_f'. When the other touching
//      fingers do not hold the object alone, a free helper h is put down first at u_h such
//      that (T ∪ {h}) \ {f} is force-closure — the grasp is then in the gait transition
//      region of Definition 6.2, two FC modes — and after f's move the helper is lifted and
//      parked again when the new grasp holds without it (or it stays and rolls too);
//      ranked by the static margin, the least ε (core/force_closure.h: epsilon_l1) of the
//      grasps that hold alone while a finger moves, best first;
//   3. for every re-grasp, a cheap look-ahead: the grasp the gaits will leave, by the
//      placement rules, and how far each of its fingers rolls from there alone
//      (finger_roll.h), the least of them kept while the grasp stays force-closure with
//      ε ≥ target;
//   4. the `candidates` that the look-ahead says roll furthest (at most two of a kind) go to
//      the open list unsimulated (lazy evaluation). When one is taken, its gaits and the
//      roll after them are simulated by the simulator itself (sim/simulator.h:
//      PhaseRunner), so every transfer is interference-checked, every lift tested for
//      force closure, and the roll ends where the paper's rolls end — at the impending
//      interference, the loss of force closure or a joint limit. The same roll cut at
//      roll_cuts of its rotation goes to the open list too, simulated when taken (the
//      furthest roll can leave the object where no re-grasp is possible);
//   5. rolls are simulated with the least joint speed first (rolling_weight 0). How far a
//      grasp rolls depends on the redundancy resolution as much as on the grasp — a
//      finger that curls into the object under least joint speed stays clear when rolling
//      is penalised — so the same roll with rolling_weight 10 (rolling_weights) goes
//      to the open list too, estimated by the look-ahead under that weight and counted as
//      one stage more (reweight_cost). A task's initial grasp is chosen under the weight
//      whose look-ahead reaches furthest.
// The entry taken next is the one with the fewest stages expected in all: the stages so far,
// plus the re-grasp and roll it adds, plus a re-grasp and a roll per 24° still to turn
// (for an unsimulated re-grasp, after the look-ahead's rotation); ties to the larger ε.
// Crowding keeps one rotation from holding the search: an entry taken from a 1° bin of
// rotation in which nodes were expanded since it was pushed goes back with a quarter of a
// stage more per such node (at the end of a long roll the fingers can be so cramped that
// every re-grasp fails, and the rolls cut shorter are the way on).
// Nodes already met (the same rotation to 0.25°, the same contacts to 1°) are not opened
// twice. A task without an initial grasp starts from several (Search::initial_grasps): pairs of
// fingers on grid contacts with the others parked, ranked by the look-ahead of their roll, and
// each of those pairs with every other finger put down too, at the contact that leaves the
// largest ε; these are estimated a stage ahead of the pairs (a grasp of every finger lifts any
// of them without a helper put down first), so the search takes them first. Every row must
// keep ε at or above a margin target (PlannerTuning::margin_targets, from 0.9 of the initial
// grasp's ε down to planner.min_epsilon). Each target has its own best-first search, and the
// searches take turns, best target first, each taken on where it stopped: in round r the
// k-th may reach first_allowance · 2^r · margin_share^k simulated rows (Search::schedule).
// The first that gives a plan ends the search, so a low target that plans at once is not
// kept waiting behind a higher one that would spend the budget in vain.
// Among the plans of one target the first found is taken (the fewest stages expected).
// A re-grasp moves each finger once, except a helper put down in it, which may be lifted
// and parked again (the paper's stages: place 3, move 1, park 3). A roll that loses force
// closure, drops below the target or fails (a singular Jacobian) is cut just before that
// point (until: end at the rotation reached there): the rates of rolling are linear in
// the object's velocity, so the shorter roll follows the same path. A roll that meets an
// event (a clearance at its threshold, a joint limit) is cut the same way, a thousandth of
// its rotation short of it, so that every roll of a plan comes to rest: a plan never holds
// `until: event`.
//
// Rolls are kept only while every rolling finger's elbow stays bent, |sin q_2| ≥ 0.02: a
// roll that passes closer to the straight-elbow singularity is cut before it, since a
// replay a rounding error away can meet the singularity itself.
//
// Periods. An object that covers itself turned by π (p(u + π) = −p(u): ellipses,
// superellipses, circles) brings the world back to where it was after a half turn, so a
// turn beyond π can be planned as a period repeated — the finger gait as a cycle. Where a
// roll passes the rotation of an earlier waypoint of its plan (the start, or the state
// after any stage) plus π, the search also tries the roll cut there followed by the
// single-finger gaits, with the object still, that return every finger to the waypoint's
// contacts (moved by π along the curve: the same points in the world) and joints — an A*
// search over grasps (plan/src/regrasp_path.h) in which every lift leaves a force-closure
// grasp with ε ≥ target, each gait simulated. The plan is then the stages up to the
// waypoint, the period as often as the goal holds it (its gaits' contacts moved by π each
// time), and the period's stages up to the rest of the goal, the roll that passes it cut.
// Such a plan is estimated by its whole stage count; when one is found the search goes on
// for as many simulated rows again, for a plan of fewer stages. The margins reported are
// the replay's. A copy of the period replays a rounding error away from the period (a
// slide carries its slider's posture over, where a gait sets it afresh), so a roll that
// ends at an event in a copy may turn a hair more or less than in the period: the plan's
// last roll, which ends the goal, is then lengthened or shortened by what the replay missed
// (at most 1e-4 rad) and the plan replayed again.
//
// Slides (planner.allow_slide: true; section 7.4). Where a re-grasp would move a touching
// finger f to u (lift it, carry it, put it down), f may instead slide to u along the curve
// the shorter way (sim/scenario.h: SlidePhase, the object held still): the same fingers
// hold meanwhile, so the move and the slide have the same margin, and the slide is offered
// first (it wins a tie). A slide is offered only where its arc keeps f's tip clear of the
// other contacts (checked every 2°); it is estimated by the same look-ahead (the best
// posture at u standing in for the one the slide leaves), simulated by the slide phase,
// and kept only when it reaches u with every row usable as a roll's (the holders
// force-closure with ε ≥ target, every elbow bent). Its words are "slide f".
//
// Poses. The goal is a rotation, a translation, both, or an absolute pose (record: goal.pose,
// read as the rotation and translation from the initial pose). The search moves the object
// along the straight line in (x, y, θ) from its start to the goal pose (plan/src/goal_path.h):
// every roll moves it along the line, its rotation and translation in the goal's proportion
// (they follow one motion profile, so a roll stopped at an event has done the same fraction
// of both), and the search measures a node by its progress σ along the line — the rotation
// where the rotation leads, |Δθ| ≥ |Δp| / ℓ, else the distance moved in units of
// ℓ = max(1, the object's largest radius). Everything above said of "rotation" holds of σ: a
// pure translation or one beyond a roll's reach is planned as a long turn is, roll, re-grasp,
// roll again, each roll to where the workspace or the grasp ends it. Periods are closed for
// pure rotations only.
//
// The plan is then replayed from the start by run_scenario (simulator.h): a plan is returned
// only when that replay succeeds and reaches the goal — the rotation within
// goal.tolerance (1e-6 rad by default), the displacement within goal.position_tolerance
// (by default goal.tolerance · ℓ, the distance that angle moves the object's farthest point).
// Every row of the replay keeps the contact constraints within 1e-8 (its residual, sim/
// trajectory.h): where a long roll drifts to half that at the task's integrator.rtol, the
// plan's rtol is quartered (twice at most) and the plan replayed again; plan.yaml then
// carries it.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fingergait/plan/task.h"
#include "fingergait/sim/scenario.h"

namespace fingergait::plan {

// Why a stage ended, and the FC modes it used, for plan.json.
struct StageRecord {
  std::string kind;     // "roll" or "regrasp"
  int first_phase = 0;  // the phases of the plan it spans
  int last_phase = 0;
  std::string ended_by;      // a roll's stopped_by ("end", "fc_lost", "clearance: …", …;
                             // "end, cut before clearance: …" for a roll cut just short
                             // of the event that would stop it in motion);
                             // a re-grasp's gaits and slides, "place 3, move 1, park 3",
                             // "place 3, slide 1, park 3"
  std::string modes;         // the FC modes of the grasp it ends in, "12 23"
  double rotation = 0.0;     // rad, a roll's achieved rotation
  double min_epsilon = 0.0;  // over the stage's rows
  double min_clearance = 0.0;
};

struct PlanStats {
  int stages = 0;
  int rolls = 0;
  int gaits = 0;
  int slides = 0;            // planner.allow_slide
  double min_epsilon = 0.0;  // over every row of the plan
  double min_clearance = 0.0;
  // The friction the plan needs: the largest mu_critical over its rows (sim/trajectory.h),
  // +∞ when a row is force-closure at no μ; its friction margin is mu / mu_critical.
  double mu_critical = std::numeric_limits<double>::infinity();
  double rotation = 0.0;            // reached (rad)
  Vec2 translation = Vec2::Zero();  // reached: the object's displacement
  long expansions = 0;              // simulated phases
  long simulated_rows = 0;          // rows the simulations produced (the budget's unit)
  // Of them, the rows of simulations repeated (the same phases from the same state): answered
  // from the search's memo, not simulated again, and counted as if they were.
  long repeated_rows = 0;
  // Steps of the single-finger look-ahead rolls computed (a state expanded again, by the search
  // at another margin target, reuses its rolls).
  long look_ahead_steps = 0;
  double wall_s = 0.0;
  std::vector<StageRecord> stage_records;
  std::string blocked_by;  // when no plan: what stopped the furthest partial plan
};

struct PlanResult {
  bool found = false;
  // The plan (found) or the best partial plan, a scenario either way (at least one phase).
  sim::Scenario scenario;
  PlanStats stats;
  // A partial plan's replay, where the loader accepts it: how it fails, "at t = T (kind):
  // cause", or "" when it replays to its end (plan_yaml's header says which).
  std::string partial_fails;
};

// What a caller can do to a search from outside: `stop` is asked between simulations and
// before every step of one (a cause ends the search: the result is then not found,
// stats.blocked_by the cause), and
// `progress` is told the share of the goal's path made so far (0 … 1: of its rotation, where
// the rotation leads) and the rows simulated.
struct PlanControl {
  std::function<std::optional<std::string>()> stop;
  std::function<void(double share, long rows)> progress;
};

// Plans the task. Deterministic: the same task gives the same plan, bit for bit (the search
// counts simulated rows, never time). An initial grasp that is not force-closure is a
// task without a plan (found = false, blocked_by says so). A task without initial.fingers
// gets one chosen: two fingers on grid contacts in the postures whose look-ahead rolls
// reach furthest, the pair with ε ≥ 0.02 (else any force-closure pair) that rolls furthest,
// the other fingers parked, or such a pair with every other finger down too (see above);
// the plan writes it out.
PlanResult plan(const Task& task, const PlanControl& control = {});

}  // namespace fingergait::plan
