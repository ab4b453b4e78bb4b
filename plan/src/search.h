// Private to plan. The best-first search over stages of planner.h, as one class whose
// members live in files by concern: the search loop and its bookkeeping (search.cpp), rolls
// and the single-finger look-ahead (search_rolls.cpp), contacts, re-grasps and a node's
// expansion (search_regrasps.cpp), the initial grasps it chooses (search_initial.cpp), and
// periods (search_periods.cpp).
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <set>
#include <span>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "dispatch.h"
#include "fingergait/core/wrench.h"
#include "fingergait/plan/planner.h"
#include "fingergait/sim/simulator.h"
#include "goal_path.h"
#include "moves.h"
#include "node.h"
#include "regrasp_path.h"
#include "simulation_memo.h"
#include "tuning.h"

namespace fingergait::plan::internal {

using sim::Contact;
using sim::GaitPhase;
using sim::Phase;
using sim::RollPhase;
using sim::SlidePhase;
using sim::State;
// The object's symmetry period: π when the curve is centrally symmetric in its
// parametrisation, p(u + π) = −p(u) (an ellipse, a superellipse, a circle: turned by π the
// object covers itself, and its point at u + π is where the point at u was), checked on 64
// points to 1e-12 of its size; 0 otherwise.
double symmetry_period(const Curve& curve);

// Whether the task's plans may close a period (planner.h): the object symmetric, the goal a
// rotation beyond one period and without a displacement (a closed period must leave the
// object where it was).
bool periodic_task(const Task& task);

// An angle the scenario file writes exactly: d · (π/180) for a double d, as the loader
// reads `_deg` keys (record/scenario_yaml.h: scenario_to_yaml writes d back). A plan's angles are
// taken through it, so that plan.yaml replays the very motion that was simulated.
inline double file_angle(double rad) { return (rad / kDeg) * kDeg; }

// The FC modes of the grasp in s, "12 23".
std::string modes_of(const sim::Model& model, const State& s);

// An initial grasp of the search: the fingers' placements and the state they give.
struct Root {
  std::vector<sim::FingerPlacement> placements;
  sim::State state;
  // The stages the search counts it as more than its estimate (a grasp of every finger:
  // tuning_.extra_root_cost).
  double extra_stages = 0.0;
};

class Search {
 public:
  Search(const Task& task, const PlanControl& control, PlannerTuning tuning = {})
      : tuning_(std::move(tuning)),
        task_(task),
        model_(task.scenario.model),
        runner_(model_),

        control_(control),
        start_(std::chrono::steady_clock::now()),
        path_(goal_path(task)),
        period_(periodic_task(task)
                    ? std::copysign(symmetry_period(*task.scenario.model.curve), task.goal.rotation)
                    : 0.0) {}

  PlanResult run();
  // The roots (the task's initial grasp, or those chosen: initial_grasps) and the checks on
  // them before any search: the no-plan result where none can start, else nullopt. run()
  // calls it first.
  std::optional<PlanResult> start();
  const PlannerTuning& tuning() const { return tuning_; }

  // Where a move sends a node after a roll, and an entry for the open list.
  using Arrive = std::function<void(Node)>;
  using Push = std::function<void(Entry)>;

  // --- The moves, each taken alone (search.cpp; moves.h); advance() takes them in turn ---

  // Sets the margin target the moves keep ε at or above.
  void aim(double target) { target_ = target; }
  // The re-grasp from `from`, then roll_after with rolling_weight 0; the roll with each other
  // rolling weight goes to the open list as a Reweight, estimated from its look-ahead.
  void regrasp_and_roll(const std::shared_ptr<const Node>& from, const RegraspThenRoll& move,
                        std::string& blocked, const Arrive& arrive, const Push& push);
  // The roll from `from` cut at move.progress (cut_roll): the node it leads to arrives.
  void cut(const Node& from, const CutRoll& move, const Arrive& arrive);
  // The roll from `from` to the waypoint turned by the period, the gaits back to its grasp
  // (close_to) and the period repeated (repeat): the whole plan, or nullopt.
  std::optional<Node> close(const Node& from, const ClosePeriod& move, std::string& blocked);

  // --- The memos of the contacts' geometry (search_regrasps.cpp) ---

  // ε of the contacts at u (epsilon_l1 of their grasp map; 0 when not force-closure),
  // memoised by the contacts; min(ε, cap) where a cap is given, which costs less where ε is
  // the larger (epsilon_afresh), and is computed again only for a cap above one it met.
  double epsilon_of(std::span<const double> u, double cap = kInf) const;
  // The curve's point p(u) and edge wrenches at u, memoised by u: the search meets the same
  // contacts (the grid's, where a finger stands, its look-ahead roll's) many times over.
  const Vec2& point_at(double u) const;
  // ε of the contacts at u as epsilon_of, computed afresh, for contacts met once (a look-ahead
  // roll's steps), which the memo would only fill; capped at `cap` (core/force_closure.h:
  // epsilon_l1_capped), so that a margin test costs less than the margin.
  double epsilon_afresh(std::span<const double> u, double cap = kInf) const;
  const EdgeWrenches& wrenches_at(double u) const;

  // The re-grasps of node n (planner.h, step 2): sequences of up to tuning_.max_gaits (or as
  // many as the hand has fingers, if more) single-finger gaits — put a free finger down at u,
  // move a touching finger to u, park a touching finger — each lift leaving a force-closure
  // grasp with ε ≥ target, and the grasp at the end force-closure with ε ≥ target; no finger
  // moved twice, except a helper put down and parked again. With planner.allow_slide a
  // touching finger may also slide to u along the curve where it would move (the same
  // holders, so the same margin; offered first, so that a slide wins a tie with the gait it
  // replaces). Built level by level, keeping the tuning_.kept_per_level best by margin at each
  // level; ranked by margin, best first (search_regrasps.cpp).
  RegraspOptions regrasps(const Node& n) const;

  // --- The searches (search.cpp) ---

  // The searches at every margin target in turns (one Frontier each, best target first),
  // until one finds a plan, every open list empties or the budget ends: the plan, or nullopt.
  std::optional<Node> schedule(std::vector<Frontier>& frontiers, Node& furthest,
                               std::string& blocked);
  // One best-first search at margin target_ = s.target, taken on from where it stopped until
  // it has simulated `until` rows in all (s.spent), it ends (Frontier::open_ended) or the budget
  // does: the entry with the fewest stages expected in all first (the estimate of a re-grasp
  // from its look-ahead), ties to the larger margin, then to the earlier entry, so it is
  // deterministic. The moves it takes do not depend on where its turns end.
  void advance(Frontier& s, long until, Node& furthest, std::string& blocked);

  // The initial grasps when the task leaves them to the planner: two fingers on contacts of
  // the grid, each in the posture whose look-ahead roll reaches furthest (roll_placed), the
  // others at their clearest parking posture, every body clear by the clearance threshold.
  // A pair is judged by its roll toward the goal: the lesser of the two fingers' reaches,
  // kept while the pair's ε stays at least tuning_.initial_pair_epsilon (or above 0 for a
  // pair that starts below it). The pairs that start at or above it come first, then the
  // furthest roll, then the larger ε, then grid order; the first tuning_.candidates of them
  // are returned, each at least two grid steps from the earlier ones of the same two fingers.
  // Then, with more than two fingers, each pair's grasp with every other finger put down too
  // (with_every_finger_down), and grasps of three fingers, the others parked (triple_grasps).
  // (search_initial.cpp)
  std::vector<Root> initial_grasps();

 private:
  // A roll and its simulation (roll_from, cut_roll).
  struct RollOutcome {
    RollPhase roll;
    Simulated sim;
    // A roll cut just before the event that stopped it (roll_from): the event's words
    // ("clearance: finger 2 link 2 / object"); empty for a roll that ran as simulated.
    std::string cut_before;
  };
  // A finger's look-ahead roll (finger_roll.h), with the placement it was judged in.
  struct FingerRoll {
    double reach = 0.0;                             // |σ| reached (goal_path.h), ≥ 0
    std::vector<double> alpha;                      // |σ| after each step
    std::vector<double> u;                          // u after each step
    std::optional<sim::FingerPlacement> placement;  // the posture asked for (moved fingers)
  };

  // --- The search (search.cpp) ---

  // The search's first entries: the roots at least target_ and holding.
  void push_roots(Frontier& s, const Push& push);
  // The roll toward the goal from `after` (a node after a re-grasp) with rolling_weight
  // `weight`, to its event: the node it leads to arrives, and the same roll cut short at
  // tuning_.roll_cuts of its progress goes to the open list.
  void roll_after(const std::shared_ptr<const Node>& after, double weight, const Arrive& arrive,
                  const Push& push);
  // No plan at all: the partial plan is the roll toward the goal from the start.
  PlanResult no_plan(std::string why) const;
  static std::string key_of(const Node& n);
  // The goal reached: its rotation and translation each within its tolerance.
  bool reached(const Node& n) const;
  // How far n moved the object, for a goal with a translation: " and 0.31 of the
  // translation's 0.58"; "" for a goal without one.
  std::string translation_words(const Node& n) const;
  bool better(const Node& a, const Node& b) const;
  // The budget counts the simulator's rows (CVODE steps and gait samples); the look-ahead's
  // steps are reported apart (their number is bounded by the expansions').
  bool out_of_budget() const { return rows_ >= budget(); }
  // planner.budget, or where it is 0 (the default) kDefaultBudget, and as much again per
  // further 2π of the goal's path (its rotation where it leads): a 720° turn gets 1200000 rows.
  long budget() const;
  // The stages a progress still to make should take (the rotation to turn, where it leads): a
  // re-grasp and a roll per tuning_.expected_roll, weighted by tuning_.greed (> 1: the search
  // prefers progress to few stages).
  double stages_left(double progress) const;
  // The stages of n, plus a roll of `rolled` more, plus those the rest should take.
  double expected_stages(const Node& n, double rolled) const;
  void report() const;
  bool check_stop();
  // Simulates `phases` from `from`, numbered from `first_index`. The simulation itself stops
  // (an interrupted phase) when the caller stops the search or its rows would take the
  // search past its limit: one roll that crawls near a singularity in tiny steps cannot
  // outrun the budget or SIGINT.
  Simulated simulate(const State& from, const std::vector<Phase>& phases, int first_index);
  sim::Scenario scenario_of(const Node& n) const;
  PlanStats stats_of(const Node& n) const;

  // --- Rolls and the look-ahead (search_rolls.cpp) ---

  // The roll from `s`, at progress `done`, along the goal's path to its end, stopped at its
  // first event.
  RollPhase roll_toward(const State& s, double done, double weight) const;
  // Whether a roll's row may stay in a plan: force-closure with ε ≥ target, and every
  // touching finger's elbow bent by at least tuning_.singular_margin (|sin q_2|): near the
  // kinematic singularity of a straight elbow the rolling rates grow without bound and a
  // replay from a state a rounding error away can meet it (sim/rolling.h).
  bool usable(const sim::TrajectoryRow& r) const;
  // A roll from `s` that keeps force closure with ε ≥ target at every row, always until: end
  // so that it comes to rest: the roll to its commanded end, or the roll cut just before the
  // event that stops it (at 1 − tuning_.event_backoff of the progress the event allows; the
  // last row before the event where that does not complete), or, where ε falls below the
  // target or force closure is lost first (or the roll fails), the roll cut at the last row
  // before that. nullopt: no useful roll.
  std::optional<RollOutcome> roll_from(const State& s, double done, int index, double weight);
  // The roll from `s` by exactly `progress` along the path (until: end), when it completes keeping
  // force closure with ε ≥ target at every row.
  std::optional<RollOutcome> cut_roll(const State& s, double progress, int index, double weight);
  // The progress of a roll's trajectory: from its first row to its row k.
  double progress_to(const sim::Trajectory& tr, std::size_t k) const;
  // The least ε and clearance of a trajectory's rows.
  static std::pair<double, double> margins(const sim::Trajectory& tr);
  // Whether a row keeps force closure at μ / planner.mu_margin (its mu_critical below it;
  // with mu_margin 1 every force-closure row does: the row's fc decides, as without it) and
  // carries the task's loads within the hand's limits (sim/load.h).
  bool holds(const sim::TrajectoryRow& r) const {
    return !r.past_limit &&
           (task_.planner.mu_margin == 1.0 || r.mu_critical * task_.planner.mu_margin < model_.mu);
  }
  // Whether every row of `tr` does.
  bool holds(const sim::Trajectory& tr) const;
  // The mu_critical of the grasp of the fingers touching in s (core/friction_margin.h).
  double grasp_mu_critical(const State& s) const;
  FingerRoll horizon(const State& s, int f, const Joints& q0, const Contact& c0, double remaining,
                     double weight);
  // A finger's roll where it stands (memoised per node).
  const FingerRoll& roll_in_place(const State& s, int f, double remaining, double weight);
  // The best posture to put finger f down at u in, for the roll after: among link 3 at the
  // inward normal ± 60° in 20° steps and both elbows, the reachable one (with its approach)
  // whose roll reaches furthest (memoised per node).
  const FingerRoll& roll_placed(const State& s, int f, double u, double remaining, double weight);
  // The look-ahead of a re-grasp (its steps, the roll after it with rolling_weight `weight`):
  // the roll after it reaches the least of its rolling fingers' reaches, and no further than
  // the grasp keeps force closure with ε ≥ target (from the fingers' u along their rolls).
  double look_ahead(const State& s, std::span<const RegraspStep> steps, double weight,
                    double remaining);
  // look_ahead in two parts. The rolls: each finger down after the steps with the roll it
  // would roll (nullptr: in the air), the one with the fewest steps, and the bound that puts
  // on the reach (its last step; nullopt: no finger down, or one put down where no posture
  // rolls).
  struct LookAhead {
    std::vector<const FingerRoll*> rolls;
    const FingerRoll* shortest = nullptr;
    double bound = 0.0;
  };
  std::optional<LookAhead> look_ahead_rolls(const State& s, std::span<const RegraspStep> steps,
                                            double weight, double remaining);
  // The reach of the rolls: their steps up to the first where the grasp's ε falls below
  // target_ (memoised in look_memo_).
  double look_ahead_reach(const LookAhead& a);
  void add_roll(Node& c, const RollOutcome& roll, int index);

  // --- Contacts, re-grasps and the expansion of a node (search_regrasps.cpp) ---

  // Whether finger f reaches the contact at u, with its approach, the object at X_WO.
  bool reaches(const Pose2& X_WO, int f, double u) const;
  // The contacts of the grid that finger f reaches in s.
  std::vector<double> reachable_contacts(const State& s, int f) const;
  // Whether finger f's tip at the contact u_f keeps clear of the other contacts of `u`
  // (nullopt: in the air): the contact points at least the two tips' radii and the
  // clearance threshold apart.
  bool tip_clear(std::span<const std::optional<double>> u, int f, double u_f) const;
  // The candidate contacts of finger f with the object at X_WO: reachable with their
  // approach, the tip clear of the other touching contacts (tip_clear).
  std::vector<double> contact_candidates(const State& s, int f) const;
  GaitPhase gait_to(int finger, std::optional<double> u) const;
  // The slide of finger f to u, the object held still (the shorter way around).
  SlidePhase slide_to(int finger, double u) const;
  // Whether finger f's contact can slide from u0 to u1 the shorter way with its tip clear of
  // the other contacts of `u` (tip_clear, every tuning_.slide_arc_step of the arc).
  bool slide_clear(std::span<const std::optional<double>> u, int f, double u0, double u1) const;
  // The words of a re-grasp's steps, "place 3, move 1, park 3": its kind.
  static std::string words_of(std::span<const RegraspStep> steps);
  // The re-grasp of `steps` (regrasps builds them): each step's gait or slide, and their words.
  Regrasp regrasp_of(std::span<const RegraspStep> steps, double margin) const;
  // Expands n: its re-grasps (at the root also the roll straight away), ranked by the
  // look-ahead; the best tuning_.candidates of them (at most two of a kind, "place 3, move 1,
  // park 3", …) go to the open list, each estimated from its look-ahead's reach.
  void expand(const std::shared_ptr<const Node>& n, std::string& blocked, const Push& push);
  // The gaits of re-grasp r from node n, simulated: the node they lead to (no roll yet), or
  // nullopt when a gait fails (`blocked` says why).
  std::optional<Node> regrasp(const Node& n, const Regrasp& r, std::string& blocked);
  // --- Parking and the initial grasps (search_initial.cpp) ---

  // The clearest posture of finger i on a grid of 30° per joint, each turned into its joint
  // range (hand.h: into_limits) or passed over, in the air, against the object and the other
  // fingers as they stand in s (the first of equals in grid order).
  Joints clearest_posture(const State& s, std::size_t i) const;
  // Each finger's parking posture: where it starts when it starts in the air; else its
  // clearest posture with the object where it starts.
  std::vector<Joints> home_postures(const State& s) const;
  // Every finger at its parking posture (homes_): where a chosen initial grasp starts from.
  std::vector<sim::FingerPlacement> parked_placements() const;
  // The initial grasp of `placements` as a root, or nullopt unless every body is clear by
  // the clearance threshold.
  std::optional<Root> clear_root(std::vector<sim::FingerPlacement> placements) const;
  // A pair of fingers on candidate contacts and how far it rolls toward the goal (initial_grasps).
  struct PairGrasp {
    bool preferred;  // its ε at least tuning_.initial_pair_epsilon
    double reach, eps;
    std::size_t a, b;
    double ua, ub;
    double weight;  // the redundancy resolution its reach is for
  };
  // Every pair of fingers on every two candidate contacts clear of each other with ε above
  // planner.min_epsilon, judged by its roll and ranked as initial_grasps says.
  std::vector<PairGrasp> ranked_pairs(const State& s, const std::vector<std::vector<double>>& cand,
                                      double remaining);
  // The first tuning_.candidates of the ranked pairs whose placements are clear of
  // interference, each at least two grid steps from the earlier ones of the same two fingers.
  std::vector<Root> pair_roots(const State& s, const std::vector<PairGrasp>& pairs,
                               double remaining);
  // Roots of three fingers, the others parked (initial_grasps): every triple of fingers on
  // every tuning_.triple_stride-th candidate contact that is force-closure with ε above
  // planner.min_epsilon, the tuning_.triples_judged of largest ε judged by their roll as a
  // pair is, the first tuning_.candidates of them (clear of interference) returned.
  std::vector<Root> triple_grasps(const State& s, const std::vector<std::vector<double>>& cand,
                                  double remaining);
  // A pair's root with every other finger put down as well (initial_grasps), or nullopt
  // when some finger finds no clear contact that keeps the grasp force-closure.
  std::optional<Root> with_every_finger_down(const Root& pair, const State& parked,
                                             const std::vector<std::vector<double>>& cand,
                                             double remaining);

  // --- Periods (search_periods.cpp) ---

  // The whole plan from a closed period: n's plan up to the waypoint `back`, then the period
  // (n's phases from the waypoint on, ending where the waypoint stood, turned) as often as
  // the goal holds it whole, each time with the object turned by one more period, and last
  // the period's phases up to the rest of the goal, the roll that passes it cut there
  // (until: end; a roll's path does not depend on how far it goes).
  Node repeat(const Node& n, const Waypoint& back) const;
  // Counts the rolls, gaits and slides of stage st (n's phases first … last) into n.
  static void count(Node& n, const StageRecord& st);
  // Appends to `to` the phases of n from the waypoint `back` on as they run with the object
  // turned by `by` (a multiple of the period): the same phases, the gaits' contacts moved
  // along the curve with the object (the point at u + by of the turned object is where the
  // point at u was), up to a rotation of `upto` (kInf: all of them).
  void append_turned(Node& to, const Node& n, const Waypoint& back, double by, double upto) const;
  // Ends a period: from node n, which stands at the waypoint `back` turned by the period,
  // single-finger gaits with the object held still (regrasp_path.h) to the waypoint's grasp
  // turned by the period — the same contacts in the world, the same joints. Each gait is
  // simulated; one that fails is barred from the grasp it left and the path searched
  // again. nullopt: no such gaits.
  std::optional<Node> close_to(const Node& n, const Waypoint& back, std::string& blocked);
  // A period's closing re-grasp as a search over grasps (regrasp_path.h): the spots of every
  // finger (its reachable grid contacts, where it stands, and the waypoint's contact turned
  // by the period, placed exactly as there), the grasps it starts from and must reach, and the
  // moves found to fail.
  struct Closing {
    RegraspPathProblem problem;
    std::vector<std::optional<sim::FingerPlacement>> exact;  // the target spots' placements
    std::vector<int> target_spot;
    std::set<std::pair<std::vector<int>, std::pair<int, int>>> failed;  // (grasp, (f, spot))
  };
  // close_to's problem from n to the waypoint turned by the period; nullopt when a finger is
  // parked elsewhere than where the period must end.
  std::optional<Closing> closing_of(const Node& n, const Waypoint& back) const;
  // The gaits of `path`, simulated from n: the node after them (with its re-grasp stage), or
  // nullopt when one fails (the move then barred in cl.failed; `blocked` says why).
  std::optional<Node> follow(const Node& n, Closing& cl, const RegraspPath& path,
                             std::string& blocked);

  // --- State ---

  const PlannerTuning tuning_;
  const Task& task_;
  const sim::Model& model_;
  sim::PhaseRunner runner_;
  // The look-ahead's memos of one state: its rolls in place by (f, weight), its placed rolls
  // by (f, u, weight), and the reaches (look_ahead) by the margin target and the roll of each
  // finger down after the re-grasp (nullptr: in the air), those rolls this memo's. Each is a
  // function of the state and the path still to go alone, and states recur: the searches at
  // the several margin targets expand the same nodes (the five-finger superellipse turned
  // 360° of tests/plan/hidden expands 12 states 40 times).
  using LookAheadKey = std::pair<double, std::vector<const FingerRoll*>>;
  struct LookAheadMemo {
    std::map<std::pair<int, double>, std::optional<FingerRoll>> in_place;
    std::map<std::tuple<int, double, double>, std::optional<FingerRoll>> placed;
    std::map<LookAheadKey, double> reach;
  };
  // Makes the memo of state s, `remaining` of the path still to go, the look-ahead's (look_);
  // the memos of the last tuning_.look_ahead_states states are kept, the oldest dropped first.
  void look_from(const State& s, double remaining);
  LookAheadMemo* look_ = nullptr;
  std::unordered_map<std::string, std::unique_ptr<LookAheadMemo>> look_memos_;
  std::deque<std::string> look_order_;  // their keys, oldest first
  // The memos of epsilon_of, point_at and wrenches_at, by the contacts' exact u.
  struct ContactsHash {
    using is_transparent = void;
    std::size_t operator()(std::span<const double> u) const;
  };
  struct ContactsEqual {
    using is_transparent = void;
    bool operator()(std::span<const double> a, std::span<const double> b) const {
      return std::ranges::equal(a, b);
    }
  };
  // ε, or where `exact` is false only that ε ≥ value (found with the cap `value`).
  struct KnownEpsilon {
    double value = 0.0;
    bool exact = true;
  };
  mutable std::unordered_map<std::vector<double>, KnownEpsilon, ContactsHash, ContactsEqual>
      epsilon_memo_;
  mutable std::unordered_map<double, Vec2> point_memo_;
  mutable std::unordered_map<double, EdgeWrenches> wrench_memo_;
  // The simulations done, for the searches that repeat them (simulation_memo.h).
  SimulationMemo simulations_{tuning_.memo_rows};
  PlanControl control_;
  std::chrono::steady_clock::time_point start_;
  // The line from the start pose to the goal's along which every roll moves the object, and
  // the progress σ along it by which the search measures a node (goal_path.h).
  const GoalPath path_;
  std::vector<Joints> homes_;
  // The initial grasps the search starts from: the task's, or those chosen (initial_grasps).
  std::vector<Root> roots_;
  double target_ = 0.0;
  // The object's symmetry period signed as the goal (symmetry_period); 0 when it has none
  // or the goal is not a rotation beyond it alone (period closures are then not tried).
  double period_ = 0.0;
  long rows_ = 0;
  long repeated_rows_ = 0;  // of rows_, those of repeats answered from simulations_
  long horizon_steps_ = 0;
  long expansions_ = 0;
  double best_progress_ = 0.0;  // |σ|
  bool stopped_ = false;
  std::string stop_cause_;
};

}  // namespace fingergait::plan::internal
