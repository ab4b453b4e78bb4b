// The search loop of search.h and its bookkeeping.
#include "search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <tuple>
#include <utility>

#include "finger_roll.h"
#include "fingergait/core/error.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/friction_margin.h"
#include "fingergait/core/io.h"
#include "fingergait/core/wrench.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/load.h"
#include "fingergait/sim/placement.h"
#include "regrasp_path.h"
#include "simulation_memo.h"

namespace fingergait::plan::internal {

std::string modes_of(const sim::Model& model, const State& s) {
  return sim::modes_string(sim::grasp_report(model, s).modes);
}

void mark(Node& n) {
  n.path.push_back(std::make_shared<const Waypoint>(
      Waypoint{n.state, n.rotation, n.phases.size(), n.stages.size()}));
}

std::optional<PlanResult> Search::start() {
  if (task_.initial_given) {
    roots_.push_back(
        {task_.scenario.initial, sim::initial_state(task_.scenario, runner_.checker())});
    const State& initial = roots_[0].state;
    if (sim::touching_fingers(initial).size() < 2 || !sim::grasp_report(model_, initial).fc)
      return no_plan("the initial grasp " +
                     sim::contact_list(initial, sim::touching_fingers(initial)) +
                     " is not force-closure with mu = " + format_double(model_.mu));
    // Parking postures: a finger in the air parks where it starts; one in contact at the
    // clearest posture of the joint grid.
    homes_ = home_postures(initial);
  } else {
    roots_ = initial_grasps();  // parks every finger in homes_
    if (roots_.empty()) {
      // The partial plan: every finger parked, and the roll that cannot start.
      sim::Scenario parked = task_.scenario;
      parked.initial.assign(homes_.size(), sim::FingerPlacement{});
      for (std::size_t i = 0; i < homes_.size(); ++i) parked.initial[i].joints = homes_[i];
      roots_.push_back({parked.initial, sim::initial_state(parked, runner_.checker())});
      return no_plan(
          "no pair of fingers reaches a force-closure grasp clear of interference "
          "from the initial pose");
    }
  }
  // planner.mu_margin: a plan's first row is its initial grasp, which must hold at
  // mu / mu_margin itself.
  double least_mu = kInf;
  for (const Root& r : roots_) least_mu = std::min(least_mu, grasp_mu_critical(r.state));
  if (!(least_mu * task_.planner.mu_margin < model_.mu) && task_.planner.mu_margin != 1.0)
    return no_plan(
        std::string(task_.initial_given ? "the initial grasp" : "every initial grasp tried") +
        " is force-closure only for mu > " + format_significant(least_mu, 4) +
        ", above mu / planner.mu_margin = " +
        format_significant(model_.mu / task_.planner.mu_margin, 4) + " (a mu_margin below " +
        format_significant(model_.mu / least_mu, 4) +
        (task_.initial_given ? " or another initial grasp may help)" : " may help)"));

  // A load: the initial grasp must carry it within the hand's limits (sim/load.h).
  if (!model_.loads.empty()) {
    std::optional<std::string> why;
    bool any = false;
    for (const Root& r : roots_) {
      const sim::LoadReport load =
          sim::load_report(model_, r.state, sim::touching_fingers(r.state));
      if (!load.past_limit) any = true;
      if (!why) why = load.past_limit;
    }
    if (!any && why)
      return no_plan(
          std::string(task_.initial_given ? "the initial grasp" : "every initial grasp tried") +
          " cannot carry the load: " + *why);
  }
  return std::nullopt;
}

PlanResult Search::run() {
  if (std::optional<PlanResult> none = start()) return std::move(*none);
  Node furthest;
  furthest.state = roots_[0].state;
  std::string blocked = "no stage could be simulated";
  // The margin targets, best first (planner.h): the ladder's values up to tuning_.start_fraction of
  // the initial grasp's ε and down to planner.min_epsilon, which is the last target. Each is
  // one best-first search, kept between turns; the first that finds a plan ends the search.
  double root_eps = 0.0;
  for (const Root& r : roots_)
    root_eps = std::max(root_eps, sim::grasp_report(model_, r.state).epsilon);
  const double floor = task_.planner.min_epsilon;
  std::vector<Frontier> frontiers;
  for (const double t : tuning_.margin_targets)
    if (t <= tuning_.start_fraction * root_eps && t > floor) frontiers.emplace_back(t);
  frontiers.emplace_back(floor);
  const std::optional<Node> best_plan = schedule(frontiers, furthest, blocked);
  PlanResult result;
  const Node& chosen = best_plan ? *best_plan : furthest;
  result.found = best_plan.has_value();
  result.scenario = scenario_of(chosen);
  result.stats = stats_of(chosen);
  if (!result.found) {
    result.stats.blocked_by = stopped_ ? stop_cause_
                              : out_of_budget()
                                  ? "the budget of " + std::to_string(budget()) +
                                        " simulated rows ran out at " +
                                        format_significant(furthest.rotation / kDeg, 4) + "°" +
                                        translation_words(furthest) + " (raise planner.budget)"
                                  : blocked;
  }
  return result;
}

long Search::budget() const {
  if (task_.planner.budget > 0) return task_.planner.budget;
  constexpr long kDefaultBudget = 600000;
  const double turns = std::abs(path_.goal) / kTwoPi;
  return kDefaultBudget * std::max(1L, static_cast<long>(std::ceil(turns - 1e-9)));
}

std::optional<Node> Search::schedule(std::vector<Frontier>& frontiers, Node& furthest,
                                     std::string& blocked) {
  // Rounds of doubling allowance: in each, the search at target k goes on (from where its
  // last turn left it) until it has simulated allowance · margin_share^k rows in all, best
  // target first. A search that finds a plan goes on alone to its end. A search's moves do
  // not depend on its turns (advance), so the one that plans costs what it costs alone, plus
  // the others' turns: with margin_share 1/2, a plan of the first target costs at most about
  // twice its own rows, and a lower target's plan is not held up behind a higher target
  // spending the budget in vain (the cam of tests/plan/hidden: 17,708 rows, not 151,773).
  for (double allowance = tuning_.first_allowance; !out_of_budget() && !stopped_;
       allowance *= 2.0) {
    bool any_open = false;
    double share = allowance;
    for (Frontier& f : frontiers) {
      const long until = static_cast<long>(share);
      share *= tuning_.margin_share;
      if (!f.open_ended()) continue;
      any_open = true;
      if (f.spent >= until) continue;
      advance(f, until, furthest, blocked);
      if (f.plan) {
        advance(f, std::numeric_limits<long>::max(), furthest, blocked);
        return std::move(f.plan);
      }
      if (out_of_budget() || stopped_) break;
    }
    if (!any_open) break;
  }
  return std::nullopt;
}

void Search::advance(Frontier& s, long until, Node& furthest, std::string& blocked) {
  const auto bin_of = [this](const Entry& e) {
    return static_cast<long>(std::floor(std::abs(e.from->progress) / tuning_.crowd_bin));
  };
  const auto push = [&](Entry e) {
    e.order = s.order++;
    e.crowd = s.crowd[bin_of(e)];
    s.open.push(std::move(e));
  };
  // A node after a roll: the plan, or a node to expand.
  const auto arrive = [&](Node c) {
    if (std::abs(c.progress) > std::abs(furthest.progress)) furthest = c;
    if (reached(c)) {
      if (!s.plan || better(c, *s.plan)) s.plan = std::move(c);
      return;
    }
    if (static_cast<int>(c.stages.size()) + 2 > task_.planner.max_stages ||
        !s.seen.insert(key_of(c)).second)
      return;
    const double f = expected_stages(c, 0.0);
    const double margin = c.min_epsilon;
    push(Entry{f, margin, 0, 0, std::make_shared<const Node>(std::move(c)), Expand{}});
  };
  aim(s.target);
  if (!s.started) push_roots(s, push);
  while (s.open_ended() && s.spent < until && !out_of_budget() && !check_stop()) {
    const long rows_before = rows_;
    Entry e = s.open.top();
    s.open.pop();
    // Crowding: an entry from a bin expanded again since it was pushed is put back with its
    // estimate raised by tuning_.crowding a node, so that a rotation where every re-grasp
    // fails (the end of a long roll, the fingers cramped) does not hold the search.
    if (const int now = s.crowd[bin_of(e)]; now > e.crowd) {
      e.f += tuning_.crowding * (now - e.crowd);
      push(std::move(e));
      continue;
    }
    // The move taken: the one dispatch on the open list's moves.
    std::visit(
        Overloaded{
            [&](const Expand&) {
              ++s.crowd[bin_of(e)];
              expand(e.from, blocked, push);
            },
            [&](const RegraspThenRoll& m) { regrasp_and_roll(e.from, m, blocked, arrive, push); },
            [&](const Reweight& m) { roll_after(e.from, m.weight, arrive, push); },
            [&](const CutRoll& m) { cut(*e.from, m, arrive); },
            [&](const ClosePeriod& m) {
              std::optional<Node> whole = close(*e.from, m, blocked);
              if (!whole) return;
              if (std::abs(whole->progress) > std::abs(furthest.progress)) furthest = *whole;
              if (!s.plan || better(*whole, *s.plan)) s.plan = std::move(*whole);
              if (s.closed_by < 0) s.closed_by = s.spent + (rows_ - rows_before);
            },
        },
        e.move);
    s.spent += rows_ - rows_before;
    report();
  }
}

void Search::push_roots(Frontier& s, const Push& push) {
  s.started = true;
  // The roots: the initial grasp, or those chosen for a task without one.
  for (std::size_t k = 0; k < roots_.size(); ++k) {
    auto root = std::make_shared<Node>();
    root->state = roots_[k].state;
    root->root = static_cast<int>(k);
    root->min_epsilon = sim::grasp_report(model_, root->state).epsilon;
    mark(*root);
    sim::TrajectoryRow grasp;
    grasp.mu_critical = grasp_mu_critical(root->state);
    if (root->min_epsilon < target_ || !holds(grasp) || !s.seen.insert(key_of(*root)).second)
      continue;
    push(Entry{expected_stages(*root, 0.0) + roots_[k].extra_stages, root->min_epsilon, 0, 0, root,
               Expand{}});
  }
}

void Search::regrasp_and_roll(const std::shared_ptr<const Node>& from, const RegraspThenRoll& move,
                              std::string& blocked, const Arrive& arrive, const Push& push) {
  std::optional<Node> after = regrasp(*from, move.regrasp, blocked);
  if (!after) return;
  auto shared = std::make_shared<const Node>(std::move(*after));
  roll_after(shared, 0.0, arrive, push);
  // The roll again with each other redundancy resolution, for later, estimated from its
  // look-ahead, from this node's memo (the expanded node's was the one in use).
  const double remaining = path_.goal - shared->progress;
  look_from(shared->state, remaining);
  for (const double weight : tuning_.rolling_weights) {
    if (weight == 0.0) continue;
    const double reach = look_ahead(shared->state, {}, weight, remaining);
    if (reach <= 0.0) continue;
    push(Entry{expected_stages(*shared, reach) + 1.0 + tuning_.reweight_cost, shared->min_epsilon,
               0, 0, shared, Reweight{weight}});
  }
}

void Search::cut(const Node& from, const CutRoll& move, const Arrive& arrive) {
  const int index = static_cast<int>(from.phases.size());
  if (std::optional<RollOutcome> roll = cut_roll(from.state, move.progress, index, move.weight)) {
    Node c = from;
    add_roll(c, *roll, index);
    arrive(std::move(c));
  }
}

std::optional<Node> Search::close(const Node& from, const ClosePeriod& move, std::string& blocked) {
  const int index = static_cast<int>(from.phases.size());
  std::optional<RollOutcome> roll = cut_roll(from.state, move.rotation, index, move.weight);
  if (!roll) return std::nullopt;
  Node c = from;
  add_roll(c, *roll, index);
  std::optional<Node> closed = close_to(c, *move.back, blocked);
  if (!closed) return std::nullopt;
  return repeat(*closed, *move.back);
}

void Search::roll_after(const std::shared_ptr<const Node>& after, double weight,
                        const Arrive& arrive, const Push& push) {
  const int index = static_cast<int>(after->phases.size());
  std::optional<RollOutcome> roll = roll_from(after->state, after->progress, index, weight);
  if (!roll) return;
  FINGERGAIT_DEMAND(!roll->sim.trajectory.rows.empty());
  const double reached = progress_to(roll->sim.trajectory, roll->sim.trajectory.rows.size() - 1);
  Node c = *after;
  add_roll(c, *roll, index);
  arrive(std::move(c));
  // A period closes where the roll passes a waypoint of the path turned by the period.
  for (const std::shared_ptr<const Waypoint>& back : after->path) {
    if (period_ == 0.0) break;
    const double rel = back->rotation + period_ - after->rotation;
    if (rel * reached <= 0.0 || std::abs(rel) < 0.5 * kDeg ||
        std::abs(rel) > std::abs(reached) + task_.goal.tolerance ||
        std::abs(task_.goal.rotation - back->rotation) < std::abs(period_))
      continue;
    FINGERGAIT_DEMAND(back->stages <= after->stages.size());  // a waypoint of this node's path
    // The stages of the whole plan: those up to the waypoint, then the period's (with the
    // roll and the closing re-grasp) as often as the goal takes it, a part of it last.
    const double cycle = static_cast<double>(after->stages.size() - back->stages) + 2.0;
    const double f = static_cast<double>(back->stages) +
                     cycle * (task_.goal.rotation - back->rotation) / period_;
    push(Entry{f, after->min_epsilon, 0, 0, after, ClosePeriod{rel, weight, back}});
  }
  for (const double fraction : tuning_.roll_cuts) {
    if (fraction == 1.0 || std::abs(reached * fraction) < 3.0 * kDeg) continue;
    const double progress = reached * fraction;
    push(Entry{expected_stages(*after, progress) + 1.0, after->min_epsilon, 0, 0, after,
               CutRoll{progress, weight}});
  }
}

double Search::grasp_mu_critical(const State& s) const {
  std::vector<double> u;
  for (const Contact& c : s.contacts)
    if (c.touching) u.push_back(c.u);
  return mu_critical(*model_.curve, u);
}

PlanResult Search::no_plan(std::string why) const {
  PlanResult none;
  none.scenario = scenario_of(Node{});
  none.stats = stats_of(Node{});
  none.stats.blocked_by = std::move(why);
  return none;
}

std::string Search::key_of(const Node& n) {
  std::string key = std::to_string(std::lround(n.progress / (0.25 * kDeg)));
  for (const Contact& c : n.state.contacts)
    key += c.touching ? "," + std::to_string(std::lround(wrap_parameter(c.u) / kDeg)) : ",-";
  return key;
}

bool Search::reached(const Node& n) const { return path_.at_goal(n.progress); }

std::string Search::translation_words(const Node& n) const {
  if (task_.goal.translation.norm() == 0.0) return "";
  const double moved =
      n.phases.empty() ? 0.0 : (n.state.X_WO.p - task_.scenario.initial_pose.p).norm();
  return " and " + format_significant(moved, 4) + " of the translation's " +
         format_significant(task_.goal.translation.norm(), 4);
}

bool Search::better(const Node& a, const Node& b) const {
  if (a.min_epsilon != b.min_epsilon) return a.min_epsilon > b.min_epsilon;
  return a.stages.size() < b.stages.size();
}

double Search::stages_left(double progress) const {
  return tuning_.greed * 2.0 * std::max(0.0, progress) / tuning_.expected_roll;
}

double Search::expected_stages(const Node& n, double rolled) const {
  return static_cast<double>(n.stages.size()) +
         stages_left(std::abs(path_.goal - n.progress) - std::abs(rolled));
}

void Search::report() const {
  if (control_.progress) control_.progress(best_progress_ / std::abs(path_.goal), rows_);
}

bool Search::check_stop() {
  if (stopped_) return true;
  if (control_.stop) {
    if (std::optional<std::string> cause = control_.stop()) {
      stopped_ = true;
      stop_cause_ = *cause;
    }
  }
  return stopped_;
}

Simulated Search::simulate(const State& from, const std::vector<Phase>& phases, int first_index) {
  std::string key = SimulationMemo::key_of(from, phases, first_index);
  // A repeat: the same result, its rows counted as if simulated again. Not where the search
  // stops or its budget would end within it: the simulation must then stop as it would.
  if (const SimulationMemo::Held* held = simulations_.find(key); held && !check_stop()) {
    const auto rows = static_cast<long>(held->result.trajectory.rows.size());
    if (rows_ + rows < budget()) {
      expansions_ += static_cast<long>(held->phases_run);
      rows_ += rows;
      repeated_rows_ += rows;
      return held->result;
    }
  }
  Simulated out{from, {}, std::nullopt};
  bool cut_short = false;
  sim::RunControl within;
  within.friction_margin = task_.planner.mu_margin != 1.0;  // Search::holds reads it then only
  within.stop = [&]() -> std::optional<std::string> {
    if (check_stop()) {
      cut_short = true;
      return stop_cause_;
    }
    if (rows_ + static_cast<long>(out.trajectory.rows.size()) >= budget()) {
      cut_short = true;
      return "the search's budget";
    }
    return std::nullopt;
  };
  std::size_t run = 0;
  for (; run < phases.size() && !out.failure; ++run) {
    ++expansions_;
    out.failure = runner_.run(phases[run], first_index + static_cast<int>(run), out.state,
                              out.trajectory, within);
  }
  rows_ += static_cast<long>(out.trajectory.rows.size());
  // The search reads the same rows whether they are simulated or repeated.
  SimulationMemo::slim(out.trajectory);
  if (!cut_short) simulations_.add(std::move(key), out, run);
  return out;
}

sim::Scenario Search::scenario_of(const Node& n) const {
  sim::Scenario sc = task_.scenario;
  sc.phases = n.phases;
  FINGERGAIT_DEMAND(n.root >= 0 && static_cast<std::size_t>(n.root) < roots_.size());
  const Root& root = roots_[static_cast<std::size_t>(n.root)];
  if (!task_.initial_given) sc.initial = root.placements;
  if (sc.phases.empty()) {
    // No stage: the grasp held still (a roll of nothing, at rest), so that even this partial
    // plan is a scenario that replays as it is and comes to rest, never `until: event`.
    sim::RollPhase hold;
    hold.center = root.state.X_WO.p;
    hold.duration = 0.5;
    sc.phases.push_back(hold);
  }
  return sc;
}

PlanStats Search::stats_of(const Node& n) const {
  PlanStats st;
  st.stages = static_cast<int>(n.stages.size());
  st.rolls = n.rolls;
  st.gaits = n.gaits;
  st.slides = n.slides;
  st.min_epsilon = std::isfinite(n.min_epsilon) ? n.min_epsilon : 0.0;
  st.min_clearance = std::isfinite(n.min_clearance) ? n.min_clearance : 0.0;
  st.rotation = n.rotation;
  if (!n.phases.empty()) st.translation = n.state.X_WO.p - task_.scenario.initial_pose.p;
  st.expansions = expansions_;
  st.simulated_rows = rows_;
  st.repeated_rows = repeated_rows_;
  st.look_ahead_steps = horizon_steps_;
  st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  st.stage_records = n.stages;
  return st;
}

}  // namespace fingergait::plan::internal
