// Roll-and-gait planning: the beam search of planner.h.
#include "fingergait/plan/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <set>
#include <tuple>
#include <utility>

#include "finger_roll.h"
#include "fingergait/core/error.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/io.h"
#include "fingergait/core/wrench.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/placement.h"
#include "fingergait/sim/simulator.h"
#include "regrasp_path.h"

namespace fingergait::plan {
namespace {

using sim::Contact;
using sim::GaitPhase;
using sim::Phase;
using sim::RollPhase;
using sim::State;
using Joints = std::array<double, 3>;

constexpr double kInf = std::numeric_limits<double>::infinity();
// The contact grid and the re-grasps simulated per node.
constexpr int kContactGrid = 48;
constexpr int kCandidates = 8;
// A re-grasp's gaits at most, and the partial re-grasps kept per level of their search.
constexpr int kMaxGaits = 3;
constexpr std::size_t kKeptPerLevel = 60;
// The look-ahead's step and reach (rad of rotation).
constexpr double kHorizonStep = 6.0 * kDeg;
constexpr double kHorizonMax = 60.0 * kDeg;
// The margins tried, best first, from the first at most kStartFraction of the initial
// grasp's ε (a plan's least ε is at most the initial one, and its gaits lose some): a plan
// whose every row keeps ε at or above the first that succeeds is returned. 0.031 is twice
// the least ε of the hand-written example of the paper's task (0.0155).
constexpr double kMarginTargets[] = {0.2, 0.1, 0.06, 0.045, 0.031, 0.02, 0.01};
constexpr double kStartFraction = 0.9;
// A chosen initial grasp's pair has at least this ε when one can.
constexpr double kInitialPairEpsilon = 0.02;
// The gaits and rolls the plan is made of.
constexpr double kGaitDuration = 0.5;
constexpr double kLift = 0.3;
constexpr int kGaitSamples = 10;
constexpr double kRollRate = 24.0 * kDeg;  // rad per second of roll duration
// The redundancy resolutions a roll is tried with (the roll phase's rolling_weight): least
// joint speed, and rolling penalised more and more. How far a grasp rolls depends on it as
// much as on the grasp: on the paper's task the initial grasp rolls 12.7° clockwise with
// weight 0 (finger 2's second link meets the object) and 23.5° with weight 10.
constexpr double kRollingWeights[] = {0.0, 1.0, 10.0};
// The stages a roll with rolling_weight > 0 counts as more than one (the search tries them
// after the rolls of least joint speed that look as good).
constexpr double kReweightCost = 1.0;
// Crowding (Search::search): the bin of rotation, and the stages added to an entry's
// estimate per node expanded in its bin since it was pushed.
constexpr double kCrowdBin = 1.0 * kDeg;
constexpr double kCrowding = 0.25;
// The rotation a roll is expected to reach, for the search's estimate of the stages left.
constexpr double kExpectedRoll = 24.0 * kDeg;
constexpr double kGreed = 1.0;
// A roll is also offered cut at these fractions of the rotation its event allows, since
// the furthest roll can leave the object where no re-grasp is possible.
constexpr double kRollCuts[] = {1.0, 0.7, 0.45};

// The least |sin q_2| of a rolling finger in a plan (Search::usable).
constexpr double kSingularMargin = 0.02;
// A period's closing gaits at most, and the paths of them tried (close_to).
constexpr int kMaxCloseGaits = 10;
constexpr int kCloseAttempts = 12;

// The object's symmetry period: π when the curve is centrally symmetric in its
// parametrisation, p(u + π) = −p(u) (an ellipse, a superellipse, a circle: turned by π the
// object covers itself, and its point at u + π is where the point at u was), checked on 64
// points to 1e-12 of its size; 0 otherwise.
double symmetry_period(const Curve& curve) {
  for (int k = 0; k < 64; ++k) {
    const double u = kTwoPi * (k + 0.5) / 64.0;
    if ((curve.point(u + kPi) + curve.point(u)).norm() > 1e-12 * curve.max_radius()) return 0.0;
  }
  return kPi;
}

// Whether the task's plans may close a period (planner.h): the object symmetric, the goal a
// rotation beyond one period and without a displacement (a closed period must leave the
// object where it was).
bool periodic_task(const sim::Task& task) {
  const double period = symmetry_period(*task.scenario.model.curve);
  return period > 0.0 && task.goal.translation.norm() == 0.0 &&
         std::abs(task.goal.rotation) > period + task.goal.tolerance;
}

// A state a plan passed through after one of its stages (or at its start), which a later
// state turned by the period may return to (close_to).
struct Waypoint {
  State state;
  double rotation = 0.0;
  std::size_t phases = 0;  // the plan's phases and stages up to it
  std::size_t stages = 0;
};

// A node of the search: the state after a stage and the plan that led there.
struct Node {
  State state;
  std::vector<Phase> phases;
  std::vector<StageRecord> stages;
  double min_epsilon = kInf;
  double min_clearance = kInf;
  double rotation = 0.0;  // achieved so far (rad, signed)
  int gaits = 0;
  int rolls = 0;
  int root = 0;  // the initial grasp it starts from (Search::roots_)
  std::vector<std::shared_ptr<const Waypoint>> path;  // after each stage, and the start
};

// Records where n stands as a waypoint of its path.
void mark(Node& n) {
  n.path.push_back(std::make_shared<const Waypoint>(
      Waypoint{n.state, n.rotation, n.phases.size(), n.stages.size()}));
}

// What simulating phases from a node gave.
struct Simulated {
  State state;
  sim::Trajectory trajectory;
  std::optional<sim::RunError> failure;
};

// One candidate re-grasp: the gaits, in order, and the grasp they are predicted to leave.
struct Regrasp {
  std::vector<GaitPhase> gaits;
  std::string words;    // "place 3, move 1, park 3"
  double margin = 0.0;  // the least ε of the grasps that hold alone while a finger moves
  double score = 0.0;   // the look-ahead's reach (rad)
  double weight = 0.0;  // the rolling_weight of the roll after it
};

// An angle the scenario file writes exactly: d · (π/180) for a double d, as the loader
// reads `_deg` keys (sim/scenario.h: scenario_to_yaml writes d back). A plan's angles are
// taken through it, so that plan.yaml replays the very motion that was simulated.
double file_angle(double rad) { return (rad / kDeg) * kDeg; }

std::string modes_of(const sim::Model& model, const State& s) {
  return sim::modes_string(sim::grasp_report(model, s).modes);
}

// An initial grasp of the search: the fingers' placements and the state they give.
struct Root {
  std::vector<sim::FingerPlacement> placements;
  sim::State state;
};

class Search {
 public:
  Search(const sim::Task& task, const PlanControl& control)
      : task_(task),
        model_(task.scenario.model),
        runner_(model_),

        control_(control),
        start_(std::chrono::steady_clock::now()),
        translation_per_rad_(task.goal.rotation != 0.0
                                 ? Vec2(task.goal.translation / task.goal.rotation)
                                 : Vec2::Zero()),
        period_(periodic_task(task)
                    ? std::copysign(symmetry_period(*task.scenario.model.curve), task.goal.rotation)
                    : 0.0) {}

  PlanResult run() {
    if (task_.initial_given) {
      roots_.push_back({task_.scenario.initial, sim::initial_state(task_.scenario)});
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
        roots_.push_back({parked.initial, sim::initial_state(parked)});
        return no_plan(
            "no pair of fingers reaches a force-closure grasp clear of interference "
            "from the initial pose");
      }
    }
    // A displacement goes along with the rotation (translation_per_rad_): one without a
    // rotation is not planned for.
    if (task_.goal.translation.norm() > 0.0 && task_.goal.rotation == 0.0)
      return no_plan(
          "a goal.translation without a goal rotation is not planned for yet (the planner "
          "moves the object along as it turns it)");

    std::optional<Node> best_plan;
    Node furthest;
    furthest.state = roots_[0].state;
    std::string blocked = "no stage could be simulated";
    // The margin targets, best first (planner.h): the ladder's values up to kStartFraction of
    // the initial grasp's ε and down to planner.min_epsilon, which is the last target. The
    // first target that gives a plan ends the search; each search gets at most half of the
    // budget left (all of it for the last), so that a failing one cannot starve the next.
    double root_eps = 0.0;
    for (const Root& r : roots_)
      root_eps = std::max(root_eps, sim::grasp_report(model_, r.state).epsilon);
    const double floor = task_.planner.min_epsilon;
    std::vector<double> targets;
    for (const double t : kMarginTargets)
      if (t <= kStartFraction * root_eps && t > floor) targets.push_back(t);
    targets.push_back(floor);
    for (std::size_t k = 0; k < targets.size() && !best_plan && !out_of_budget() && !stopped_;
         ++k) {
      target_ = targets[k];
      const long left = task_.planner.budget - rows_;
      const long limit = rows_ + (k + 1 == targets.size() ? left : std::max(1L, left / 2));
      limit_ = limit;
      best_plan = search(limit, furthest, blocked);
    }

    PlanResult result;
    const Node& chosen = best_plan ? *best_plan : furthest;
    result.found = best_plan.has_value();
    result.scenario = scenario_of(chosen);
    result.stats = stats_of(chosen);
    if (!result.found) {
      result.stats.blocked_by = stopped_ ? stop_cause_
                                : out_of_budget()
                                    ? "the budget of " + std::to_string(task_.planner.budget) +
                                          " simulated rows ran out (" + blocked + ")"
                                    : blocked;
    }
    return result;
  }

 private:
  // An entry of the open list, simulated only when it is taken (lazy): a node to expand, a
  // re-grasp from a node with the roll after it, the roll after a re-grasp again with
  // another rolling_weight, or a roll cut short after a re-grasp.
  struct Entry {
    enum class Kind { expand, regrasp, reweight, cut, close };
    Kind kind = Kind::expand;
    double f = 0.0;                        // the stages expected in all
    double margin = 0.0;                   // ties: the larger first
    long order = 0;                        // then the earlier
    std::shared_ptr<const Node> node;      // expand: the node; regrasp: the parent; cut: the node
                                           // after the re-grasp
    Regrasp regrasp;                       // regrasp
    double rotation = 0.0;                 // cut: the roll's rotation
    double weight = 0.0;                   // reweight, cut, close: the roll's rolling_weight
    int crowd = 0;                         // the crowding of its bin when pushed
    std::shared_ptr<const Waypoint> back;  // close: the waypoint the period returns to
  };
  struct Later {
    bool operator()(const Entry& a, const Entry& b) const {
      if (a.f != b.f) return a.f > b.f;
      if (a.margin != b.margin) return a.margin < b.margin;
      return a.order > b.order;
    }
  };
  using Open = std::priority_queue<Entry, std::vector<Entry>, Later>;

  // One best-first search at margin target_, until a plan, an empty open list or `limit`
  // simulated rows: the entry with the fewest stages expected in all first (the estimate of
  // a re-grasp from its look-ahead), ties to the larger margin, then to the earlier entry,
  // so it is deterministic.
  std::optional<Node> search(long limit, Node& furthest, std::string& blocked) {
    Open open;
    long order = 0;
    // Nodes already met, by what matters for what can follow: the rotation reached (to
    // 0.25°), the touching fingers and their contacts (to 1°).
    std::set<std::string> seen;
    std::optional<Node> plan;
    // Crowding: the nodes expanded so far per kCrowdBin of rotation reached. An entry from
    // a bin expanded again since it was pushed is put back with its estimate raised by
    // kCrowding a node, so that a rotation where every re-grasp fails (the end of a long
    // roll, the fingers cramped) does not hold the search.
    std::map<long, int> crowd;
    const auto bin_of = [](const Entry& e) {
      return static_cast<long>(std::floor(std::abs(e.node->rotation) / kCrowdBin));
    };
    const auto push = [&](Entry e) {
      e.order = order++;
      e.crowd = crowd[bin_of(e)];
      open.push(std::move(e));
    };
    // A node after a roll: the plan, or a node to expand.
    const auto arrive = [&](Node c) {
      if (std::abs(c.rotation) > std::abs(furthest.rotation)) furthest = c;
      if (reached(c)) {
        if (!plan || better(c, *plan)) plan = std::move(c);
        return;
      }
      if (static_cast<int>(c.stages.size()) + 2 > task_.planner.max_stages ||
          !seen.insert(key_of(c)).second)
        return;
      Entry e;
      e.f = expected_stages(c, 0.0);
      e.margin = c.min_epsilon;
      e.node = std::make_shared<const Node>(std::move(c));
      push(std::move(e));
    };
    // The roots: the initial grasp, or those chosen for a task without one.
    for (std::size_t k = 0; k < roots_.size(); ++k) {
      auto root = std::make_shared<Node>();
      root->state = roots_[k].state;
      root->root = static_cast<int>(k);
      root->min_epsilon = sim::grasp_report(model_, root->state).epsilon;
      mark(*root);
      if (root->min_epsilon < target_ || !seen.insert(key_of(*root)).second) continue;
      Entry e;
      e.f = expected_stages(*root, 0.0);
      e.margin = root->min_epsilon;
      e.node = root;
      push(std::move(e));
    }
    // A plan that closes a period is found early (its estimate is the whole plan's stages,
    // while the search's estimate of the stages left is greedy): the search goes on for as
    // many rows again as it took, for a direct plan of fewer stages (better()).
    const long start_rows = rows_;
    long closed_by = -1;  // the rows at which a period closed, else −1
    const auto searching = [&] {
      if (!plan) return true;
      return closed_by >= 0 && rows_ < std::min(limit, closed_by + (closed_by - start_rows));
    };
    while (!open.empty() && rows_ < limit && searching() && !check_stop()) {
      Entry e = open.top();
      open.pop();
      if (const int now = crowd[bin_of(e)]; now > e.crowd) {
        e.f += kCrowding * (now - e.crowd);
        push(std::move(e));
        continue;
      }
      if (e.kind == Entry::Kind::expand) ++crowd[bin_of(e)];
      switch (e.kind) {
        case Entry::Kind::expand:
          expand(e.node, blocked, [&](Entry x) { push(std::move(x)); });
          break;
        case Entry::Kind::regrasp: {
          std::optional<Node> after = regrasp(*e.node, e.regrasp, blocked);
          if (!after) break;
          auto shared = std::make_shared<const Node>(std::move(*after));
          roll_after(shared, 0.0, arrive, push);
          // The roll again with each other redundancy resolution, for later, estimated
          // from its look-ahead.
          // The look-ahead's memo is the expanded node's: cleared for this one.
          const double remaining = task_.goal.rotation - shared->rotation;
          in_place_.clear();
          for (const double weight : kRollingWeights) {
            if (weight == 0.0) continue;
            Regrasp none;
            none.weight = weight;
            const double reach = look_ahead(shared->state, none, remaining);
            if (reach <= 0.0) continue;
            Entry again;
            again.kind = Entry::Kind::reweight;
            again.weight = weight;
            again.f = expected_stages(*shared, reach) + 1.0 + kReweightCost;
            again.margin = shared->min_epsilon;
            again.node = shared;
            push(std::move(again));
          }
          break;
        }
        case Entry::Kind::reweight:
          roll_after(e.node, e.weight, arrive, push);
          break;
        case Entry::Kind::cut: {
          const int index = static_cast<int>(e.node->phases.size());
          if (std::optional<RollOutcome> roll =
                  cut_roll(e.node->state, e.rotation, index, e.weight)) {
            Node c = *e.node;
            add_roll(c, *roll, index);
            arrive(std::move(c));
          }
          break;
        }
        case Entry::Kind::close: {
          const int index = static_cast<int>(e.node->phases.size());
          if (std::optional<RollOutcome> roll =
                  cut_roll(e.node->state, e.rotation, index, e.weight)) {
            Node c = *e.node;
            add_roll(c, *roll, index);
            if (std::optional<Node> closed = close_to(c, *e.back, blocked)) {
              Node whole = repeat(*closed, *e.back);
              if (std::abs(whole.rotation) > std::abs(furthest.rotation)) furthest = whole;
              if (!plan || better(whole, *plan)) plan = std::move(whole);
              if (closed_by < 0) closed_by = rows_;
            }
          }
          break;
        }
      }
      report();
    }
    return plan;
  }

  // The roll toward the goal from `after` (a node after a re-grasp) with rolling_weight
  // `weight`, to its event: the node it leads to arrives, and the same roll cut short at
  // kRollCuts of its rotation goes to the open list.
  template <class Arrive, class Push>
  void roll_after(const std::shared_ptr<const Node>& after, double weight, Arrive& arrive,
                  Push& push) {
    const int index = static_cast<int>(after->phases.size());
    std::optional<RollOutcome> roll = roll_from(after->state, after->rotation, index, weight);
    if (!roll) return;
    const double reached = roll->sim.trajectory.phases.back().rotation;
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
      Entry close;
      close.kind = Entry::Kind::close;
      close.rotation = rel;
      close.weight = weight;
      close.back = back;
      // The stages of the whole plan: those up to the waypoint, then the period's (with the
      // roll and the closing re-grasp) as often as the goal takes it, a part of it last.
      const double cycle = static_cast<double>(after->stages.size() - back->stages) + 2.0;
      close.f = static_cast<double>(back->stages) +
                cycle * (task_.goal.rotation - back->rotation) / period_;
      close.margin = after->min_epsilon;
      close.node = after;
      push(std::move(close));
    }
    for (const double fraction : kRollCuts) {
      if (fraction == 1.0 || std::abs(reached * fraction) < 3.0 * kDeg) continue;
      Entry cut;
      cut.kind = Entry::Kind::cut;
      cut.rotation = reached * fraction;
      cut.weight = weight;
      cut.f = expected_stages(*after, cut.rotation) + 1.0;
      cut.margin = after->min_epsilon;
      cut.node = after;
      push(std::move(cut));
    }
  }

  // The whole plan from a closed period: n's plan up to the waypoint `back`, then the period
  // (n's phases from the waypoint on, ending where the waypoint stood, turned) as often as
  // the goal holds it whole, each time with the object turned by one more period, and last
  // the period's phases up to the rest of the goal, the roll that passes it cut there
  // (until: end; a roll's path does not depend on how far it goes).
  Node repeat(const Node& n, const Waypoint& back) const {
    Node whole = n;
    whole.phases.resize(back.phases);
    whole.stages.resize(back.stages);
    whole.rotation = back.rotation;
    whole.gaits = whole.rolls = 0;
    for (const StageRecord& st : whole.stages) count(whole, st);
    const double left = task_.goal.rotation - back.rotation;
    const int periods =
        static_cast<int>(std::floor((std::abs(left) + task_.goal.tolerance) / std::abs(period_)));
    for (int k = 0; k < periods; ++k) append_turned(whole, n, back, k * period_, kInf);
    const double rest = left - periods * period_;
    if (std::abs(rest) > task_.goal.tolerance)
      append_turned(whole, n, back, periods * period_, rest);
    return whole;
  }

  // Counts stage st's rolls and gaits into n.
  static void count(Node& n, const StageRecord& st) {
    if (st.kind == "roll")
      ++n.rolls;
    else
      n.gaits += st.last_phase - st.first_phase + 1;
  }

  // Appends to `to` the phases of n from the waypoint `back` on as they run with the object
  // turned by `by` (a multiple of the period): the same phases, the gaits' contacts moved
  // along the curve with the object (the point at u + by of the turned object is where the
  // point at u was), up to a rotation of `upto` (kInf: all of them).
  void append_turned(Node& to, const Node& n, const Waypoint& back, double by, double upto) const {
    double turned = 0.0;
    for (std::size_t k = back.stages; k < n.stages.size(); ++k) {
      StageRecord st = n.stages[k];
      const int offset = static_cast<int>(to.phases.size()) - st.first_phase;
      bool last = false;
      for (int ph = st.first_phase; ph <= st.last_phase; ++ph) {
        Phase phase = n.phases[static_cast<std::size_t>(ph)];
        if (auto* g = std::get_if<GaitPhase>(&phase); g && g->target.u)
          g->target.u = wrap_parameter(*g->target.u + by);
        if (auto* r = std::get_if<RollPhase>(&phase);
            r && std::isfinite(upto) && std::abs(turned + st.rotation) >= std::abs(upto)) {
          // The roll that passes the rest of the goal, cut there.
          const double part = upto - turned;
          r->rotation = file_angle(part);
          r->duration = std::max(0.5, std::abs(part) / kRollRate);
          r->until = RollPhase::Until::end;
          st.rotation = part;
          st.ended_by = "end";
          last = true;
        }
        to.phases.push_back(std::move(phase));
      }
      st.first_phase += offset;
      st.last_phase += offset;
      turned += st.rotation;
      count(to, st);
      to.rotation += st.rotation;
      to.stages.push_back(std::move(st));
      if (last) break;
    }
  }

  // Ends a period: from node n, which stands at the waypoint `back` turned by the period,
  // single-finger gaits with the object held still (regrasp_path.h) to the waypoint's grasp
  // turned by the period — the same contacts in the world, the same joints. Each gait is
  // simulated; one that fails is barred from the grasp it left and the path searched
  // again. nullopt: no such gaits.
  std::optional<Node> close_to(const Node& n, const Waypoint& back, std::string& blocked) {
    const State& m = back.state;
    const State& s = n.state;
    const std::size_t nf = s.contacts.size();
    RegraspPathProblem problem;
    problem.spots.resize(nf);
    problem.from.assign(nf, kParked);
    problem.to.assign(nf, kParked);
    std::vector<std::optional<sim::FingerPlacement>> exact(nf);  // the target spots'
    std::vector<int> target_spot(nf, kParked);
    const auto same_joints = [](const Joints& a, const Joints& b) {
      for (int j = 0; j < 3; ++j)
        if (std::abs(std::remainder(a[j] - b[j], kTwoPi)) > 1e-7) return false;
      return true;
    };
    for (std::size_t i = 0; i < nf; ++i) {
      std::vector<double>& spots = problem.spots[i];
      spots = reachable_contacts(s, static_cast<int>(i));
      if (m.contacts[i].touching) {
        sim::FingerPlacement p;
        p.u = wrap_parameter(m.contacts[i].u + period_);
        p.phi3 = sim::forward_kinematics(model_.fingers[i], m.q[i]).phi[2];
        p.elbow = m.q[i][1] >= 0.0 ? 1 : -1;
        exact[i] = p;
        target_spot[i] = static_cast<int>(spots.size());
        problem.to[i] = target_spot[i];
        spots.push_back(*p.u);
      } else if (!s.contacts[i].touching && !same_joints(s.q[i], m.q[i])) {
        return std::nullopt;  // parked elsewhere than where the period must end
      }
      if (s.contacts[i].touching) {
        if (m.contacts[i].touching && same_joints(s.q[i], m.q[i])) {
          problem.from[i] = target_spot[i];
        } else {
          problem.from[i] = static_cast<int>(spots.size());
          spots.push_back(s.contacts[i].u);
        }
      }
    }
    const auto u_of = [&](const std::vector<int>& g) {
      std::vector<double> u;
      for (std::size_t i = 0; i < nf; ++i)
        if (g[i] != kParked) u.push_back(problem.spots[i][static_cast<std::size_t>(g[i])]);
      return u;
    };
    std::set<std::pair<std::vector<int>, std::pair<int, int>>> failed;
    problem.epsilon = [&](const std::vector<int>& g) { return epsilon_of(u_of(g)); };
    problem.allowed = [&](const std::vector<int>& g, int f, int spot) {
      if (failed.count({g, {f, spot}}) != 0) return false;
      if (spot == kParked) return true;
      const double uf = problem.spots[static_cast<std::size_t>(f)][static_cast<std::size_t>(spot)];
      const double r = model_.fingers[static_cast<std::size_t>(f)].tip_radius;
      for (std::size_t i = 0; i < nf; ++i) {
        if (static_cast<int>(i) == f || g[i] == kParked) continue;
        const double ui = problem.spots[i][static_cast<std::size_t>(g[i])];
        if ((model_.curve->point(uf) - model_.curve->point(ui)).norm() <
            r + model_.fingers[i].tip_radius + model_.clearance_threshold)
          return false;
      }
      return true;
    };
    problem.target = target_;
    problem.max_gaits = kMaxCloseGaits;
    for (int attempt = 0; attempt < kCloseAttempts; ++attempt) {
      const std::optional<RegraspPath> path = find_regrasp_path(problem);
      if (!path) {
        blocked = "no gaits return the grasp to its start after a period";
        return std::nullopt;
      }
      Node c = n;
      std::vector<int> g = problem.from;
      std::string words;
      bool ok = true;
      for (const RegraspMove& move : path->moves) {
        GaitPhase gait = gait_to(move.finger, std::nullopt);
        const auto fi = static_cast<std::size_t>(move.finger);
        const bool down = g[fi] != kParked;
        if (move.spot != kParked) {
          gait = gait_to(move.finger, problem.spots[fi][static_cast<std::size_t>(move.spot)]);
          if (move.spot == target_spot[fi]) gait.target = *exact[fi];
        }
        const int index = static_cast<int>(c.phases.size());
        Simulated sm = simulate(c.state, {gait}, index);
        const double eps = sm.failure ? 0.0 : margins(sm.trajectory).first;
        if (sm.failure || eps < target_) {
          if (sm.failure) blocked = std::string(sm.failure->what());
          failed.insert({g, {move.finger, move.spot}});
          ok = false;
          break;
        }
        c.phases.push_back(gait);
        c.state = sm.state;
        c.min_epsilon = std::min(c.min_epsilon, eps);
        c.min_clearance = std::min(c.min_clearance, margins(sm.trajectory).second);
        ++c.gaits;
        words += (words.empty() ? "" : ", ") +
                 std::string(move.spot == kParked ? "park"
                             : down               ? "move"
                                                  : "place") +
                 " " + std::to_string(move.finger + 1);
        g[fi] = move.spot;
      }
      if (!ok) continue;
      // The world as at the waypoint: the same joints and the same fingers in contact.
      for (std::size_t i = 0; i < nf; ++i)
        if (c.state.contacts[i].touching != m.contacts[i].touching ||
            !same_joints(c.state.q[i], m.q[i]))
          return std::nullopt;
      if (!path->moves.empty()) {
        StageRecord stage;
        stage.kind = "regrasp";
        stage.first_phase = static_cast<int>(n.phases.size());
        stage.last_phase = static_cast<int>(c.phases.size()) - 1;
        stage.ended_by = words;
        stage.modes = modes_of(model_, c.state);
        stage.min_epsilon = c.min_epsilon;
        stage.min_clearance = c.min_clearance;
        c.stages.push_back(stage);
      }
      return c;
    }
    return std::nullopt;
  }

  // No plan at all: the partial plan is the roll toward the goal from the start.
  PlanResult no_plan(std::string why) const {
    PlanResult none;
    none.scenario = scenario_of(Node{});
    none.stats = stats_of(Node{});
    none.stats.blocked_by = std::move(why);
    return none;
  }

  static std::string key_of(const Node& n) {
    std::string key = std::to_string(std::lround(n.rotation / (0.25 * kDeg)));
    for (const Contact& c : n.state.contacts)
      key += c.touching ? "," + std::to_string(std::lround(wrap_parameter(c.u) / kDeg)) : ",-";
    return key;
  }

  // The goal's rotation reached within tolerance.
  bool reached(const Node& n) const {
    return std::abs(task_.goal.rotation - n.rotation) <= task_.goal.tolerance;
  }

  bool better(const Node& a, const Node& b) const {
    if (a.min_epsilon != b.min_epsilon) return a.min_epsilon > b.min_epsilon;
    return a.stages.size() < b.stages.size();
  }

  // The budget counts the simulator's rows (CVODE steps and gait samples); the look-ahead's
  // steps are reported apart (their number is bounded by the expansions').
  bool out_of_budget() const { return rows_ >= task_.planner.budget; }

  // The stages a rotation still to turn should take: a re-grasp and a roll per
  // kExpectedRoll, weighted by kGreed (> 1: the search prefers progress to few stages).
  static double stages_left(double rotation) {
    return kGreed * 2.0 * std::max(0.0, rotation) / kExpectedRoll;
  }

  // The stages of n, plus a roll of `rolled` more, plus those the rest should take.
  double expected_stages(const Node& n, double rolled) const {
    return static_cast<double>(n.stages.size()) +
           stages_left(std::abs(task_.goal.rotation - n.rotation) - std::abs(rolled));
  }

  void report() const {
    if (control_.progress) control_.progress(best_rotation_, rows_);
  }

  bool check_stop() {
    if (stopped_) return true;
    if (control_.stop) {
      if (std::optional<std::string> cause = control_.stop()) {
        stopped_ = true;
        stop_cause_ = *cause;
      }
    }
    return stopped_;
  }

  // The clearest posture of finger i on a grid of 30° per joint, in the air, against the
  // object and the other fingers as they stand in s (the first of equals in grid order).
  Joints clearest_posture(const State& s, std::size_t i) const {
    std::vector<Joints> q = s.q;
    std::vector<bool> touching = sim::touching_mask(s);
    touching[i] = false;
    double best = -1.0;
    Joints home{};
    for (int a = -5; a <= 6; ++a)
      for (int b = -5; b <= 6; ++b)
        for (int c = -5; c <= 6; ++c) {
          q[i] = {file_angle(a * 30.0 * kDeg), file_angle(b * 30.0 * kDeg),
                  file_angle(c * 30.0 * kDeg)};
          const double cl =
              runner_.checker().check_finger(static_cast<int>(i), s.X_WO, q, touching).clearance;
          if (cl > best) {
            best = cl;
            home = q[i];
          }
        }
    return home;
  }

  // Each finger's parking posture: where it starts when it starts in the air; else its
  // clearest posture with the object where it starts.
  std::vector<Joints> home_postures(const State& s) const {
    std::vector<Joints> homes(s.q.size());
    for (std::size_t i = 0; i < s.q.size(); ++i)
      homes[i] = s.contacts[i].touching ? clearest_posture(s, i) : s.q[i];
    return homes;
  }

  // Simulates `phases` from `from`, numbered from `first_index`. The simulation itself stops
  // (an interrupted phase) when the caller stops the search or its rows would take the
  // search past its limit: one roll that crawls near a singularity in tiny steps cannot
  // outrun the budget or SIGINT.
  Simulated simulate(const State& from, const std::vector<Phase>& phases, int first_index) {
    Simulated out{from, {}, std::nullopt};
    sim::RunControl within;
    within.stop = [&]() -> std::optional<std::string> {
      if (check_stop()) return stop_cause_;
      if (rows_ + static_cast<long>(out.trajectory.rows.size()) >= limit_)
        return "the search's budget";
      return std::nullopt;
    };
    for (std::size_t k = 0; k < phases.size() && !out.failure; ++k) {
      ++expansions_;
      out.failure = runner_.run(phases[k], first_index + static_cast<int>(k), out.state,
                                out.trajectory, within);
    }
    rows_ += static_cast<long>(out.trajectory.rows.size());
    return out;
  }

  // The roll toward the remaining rotation from `s`, stopped at its first event.
  RollPhase roll_toward(const State& s, double done, double weight) const {
    RollPhase r;
    r.rotation = file_angle(task_.goal.rotation - done);
    r.center = s.X_WO.p;
    r.translation = translation_per_rad_ * r.rotation;
    r.duration = std::max(0.5, std::abs(r.rotation) / kRollRate);
    r.rolling_weight = weight;
    r.until = RollPhase::Until::event;
    return r;
  }

  // Whether a roll's row may stay in a plan: force-closure with ε ≥ target, and every
  // touching finger's elbow bent by at least kSingularMargin (|sin q_2|): near the
  // kinematic singularity of a straight elbow the rolling rates grow without bound and a
  // replay from a state a rounding error away can meet it (sim/rolling.h).
  bool usable(const sim::TrajectoryRow& r) const {
    if (!r.fc || r.epsilon < target_) return false;
    for (std::size_t i = 0; i < r.q.size(); ++i)
      if (r.contacts[i].touching && std::abs(std::sin(r.q[i][1])) < kSingularMargin) return false;
    return true;
  }

  // A roll from `s` that keeps force closure with ε ≥ target at every row: the roll to its
  // event, or, where ε falls below the target or force closure is lost first (or the roll
  // fails), the roll cut at the last row before that (until: end). nullopt: no useful roll.
  struct RollOutcome {
    RollPhase roll;
    Simulated sim;
  };
  std::optional<RollOutcome> roll_from(const State& s, double done, int index, double weight) {
    const RollPhase toward = roll_toward(s, done, weight);
    RollOutcome out{toward, simulate(s, {toward}, index)};
    const std::vector<sim::TrajectoryRow>& rows = out.sim.trajectory.rows;
    if (rows.size() < 2) return std::nullopt;
    std::size_t good = rows.size();
    for (std::size_t k = 0; k < rows.size(); ++k)
      if (!usable(rows[k])) {
        good = k;
        break;
      }
    if (good == rows.size() && !out.sim.failure) return out;
    // Cut: the rotation reached at the last good row.
    if (good < 2) return std::nullopt;
    return cut_roll(s, rows[good - 1].X_WO.theta - rows.front().X_WO.theta, index, weight);
  }

  // The roll from `s` by exactly `rotation` (until: end), when it completes keeping force
  // closure with ε ≥ target at every row.
  std::optional<RollOutcome> cut_roll(const State& s, double rotation, int index, double weight) {
    if (std::abs(rotation) < 0.5 * kDeg) return std::nullopt;
    RollPhase cut;
    cut.rotation = file_angle(rotation);
    cut.center = s.X_WO.p;
    cut.translation = translation_per_rad_ * cut.rotation;
    cut.duration = std::max(0.5, std::abs(rotation) / kRollRate);
    cut.rolling_weight = weight;
    cut.until = RollPhase::Until::end;
    Simulated again = simulate(s, {cut}, index);
    if (again.failure) return std::nullopt;
    for (const sim::TrajectoryRow& r : again.trajectory.rows)
      if (!usable(r)) return std::nullopt;
    return RollOutcome{cut, std::move(again)};
  }

  // The least ε and clearance of a trajectory's rows.
  static std::pair<double, double> margins(const sim::Trajectory& tr) {
    double eps = kInf, clear = kInf;
    for (const sim::TrajectoryRow& r : tr.rows) {
      eps = std::min(eps, r.epsilon);
      clear = std::min(clear, r.clearance);
    }
    return {eps, clear};
  }

  double epsilon_of(const std::vector<double>& u) const {
    if (u.size() < 2) return 0.0;
    const std::vector<Wrench> w = grasp_map(*model_.curve, u, model_.mu);
    if (!force_closure(w)) return 0.0;
    return epsilon_l1(w, model_.curve->max_radius());
  }

  // Whether finger f reaches the contact at u, with its approach, the object at X_WO.
  bool reaches(const Pose2& X_WO, int f, double u) const {
    sim::FingerPlacement p;
    p.choose_phi3 = true;
    p.choose_elbow = true;
    p.u = u;
    return !sim::reachable_postures(model_, f, X_WO, u, p, sim::Approach{kLift, kGaitSamples}, 1)
                .empty();
  }

  // The contacts of the grid that finger f reaches in s.
  std::vector<double> reachable_contacts(const State& s, int f) const {
    std::vector<double> out;
    for (int k = 0; k < kContactGrid; ++k) {
      const double u = kTwoPi * k / kContactGrid;
      if (reaches(s.X_WO, f, u)) out.push_back(u);
    }
    return out;
  }

  // The candidate contacts of finger f with the object at X_WO: reachable with their
  // approach, the tip clear of the other touching contacts.
  std::vector<double> contact_candidates(const State& s, int f) const {
    std::vector<double> out;
    const double r = model_.fingers[static_cast<std::size_t>(f)].tip_radius;
    for (int k = 0; k < kContactGrid; ++k) {
      const double u = kTwoPi * k / kContactGrid;
      bool apart = true;
      for (std::size_t i = 0; i < s.contacts.size(); ++i) {
        if (static_cast<int>(i) == f || !s.contacts[i].touching) continue;
        const double ri = model_.fingers[i].tip_radius;
        if ((model_.curve->point(u) - model_.curve->point(s.contacts[i].u)).norm() <
            r + ri + model_.clearance_threshold)
          apart = false;
      }
      if (apart && reaches(s.X_WO, f, u)) out.push_back(u);
    }
    return out;
  }

  GaitPhase gait_to(int finger, std::optional<double> u) const {
    GaitPhase g;
    g.finger = finger;
    if (u) {
      g.target.u = *u;
      g.target.choose_phi3 = true;
      g.target.choose_elbow = true;
    } else {
      g.target.joints = homes_[static_cast<std::size_t>(finger)];
    }
    g.duration = kGaitDuration;
    g.lift = kLift;
    g.samples = kGaitSamples;
    g.seed = task_.planner.seed;
    return g;
  }

  // A finger's look-ahead roll (finger_roll.h), with the placement it was judged in.
  struct FingerRoll {
    double reach = 0.0;                             // rad of rotation, ≥ 0
    std::vector<double> alpha;                      // the rotation after each step
    std::vector<double> u;                          // u after each step
    std::optional<sim::FingerPlacement> placement;  // the posture asked for (moved fingers)
  };
  FingerRoll horizon(const State& s, int f, const Joints& q0, const Contact& c0, double remaining,
                     double weight) {
    const FingerRollPath path =
        roll_alone(model_, runner_.checker(), s, f, q0, c0.u,
                   RollAlone{remaining, (remaining >= 0 ? 1.0 : -1.0) * translation_per_rad_,
                             kHorizonStep, kHorizonMax, model_.clearance_threshold, weight});
    horizon_steps_ += static_cast<long>(path.u.size());
    return FingerRoll{path.reach, path.alpha, path.u, std::nullopt};
  }

  // A finger's roll where it stands (memoised per node).
  const FingerRoll& roll_in_place(const State& s, int f, double remaining, double weight) {
    auto& memo = in_place_[{f, weight}];
    if (!memo)
      memo = horizon(s, f, s.q[static_cast<std::size_t>(f)],
                     s.contacts[static_cast<std::size_t>(f)], remaining, weight);
    return *memo;
  }

  // The best posture to put finger f down at u in, for the roll after: among link 3 at the
  // inward normal ± 60° in 20° steps and both elbows, the reachable one (with its approach)
  // whose roll reaches furthest (memoised per node).
  const FingerRoll& roll_placed(const State& s, int f, double u, double remaining, double weight) {
    auto& memo = placed_[{f, u, weight}];
    if (memo) return *memo;
    FingerRoll best;
    const Vec2 n_W = rotate(s.X_WO.theta, model_.curve->inward_normal(u));
    const double normal = std::atan2(n_W.y(), n_W.x());
    // A posture whose roll reaches the whole horizon cannot be bettered: the first wins.
    const double whole = std::min(std::abs(remaining), kHorizonMax);
    for (const int elbow : {1, -1}) {
      for (int k = -3; k <= 3 && !(best.placement && best.reach >= whole * (1 - 1e-12)); ++k) {
        sim::FingerPlacement p;
        p.u = u;
        p.phi3 = file_angle(std::remainder(normal + k * 20.0 * kDeg, kTwoPi));
        p.elbow = elbow;
        const std::vector<sim::Posture> at =
            sim::reachable_postures(model_, f, s.X_WO, u, p, sim::Approach{kLift, kGaitSamples});
        if (at.empty()) continue;
        const Joints q = at[0].approach.empty() ? at[0].q : at[0].approach.back();
        FingerRoll r = horizon(s, f, q, at[0].contact, remaining, weight);
        if (!best.placement || r.reach > best.reach) {
          best = std::move(r);
          best.placement = p;
        }
      }
    }
    memo = std::move(best);
    return *memo;
  }

  // The look-ahead of a re-grasp: the roll after it reaches the least of its rolling
  // fingers' reaches, and no further than the grasp keeps force closure with ε ≥ target
  // (from the fingers' u along their rolls). The gaits' targets get the postures chosen.
  double look_ahead(const State& s, Regrasp& r, double remaining) {
    std::vector<const FingerRoll*> rolls(s.contacts.size(), nullptr);
    std::vector<bool> down = sim::touching_mask(s);
    for (GaitPhase& g : r.gaits) {
      const auto fi = static_cast<std::size_t>(g.finger);
      if (!g.target.u) {
        down[fi] = false;
        rolls[fi] = nullptr;
        continue;
      }
      const FingerRoll& fr = roll_placed(s, g.finger, *g.target.u, remaining, r.weight);
      if (!fr.placement) return 0.0;
      g.target = *fr.placement;
      down[fi] = true;
      rolls[fi] = &fr;
    }
    double reach = kInf;
    for (std::size_t i = 0; i < down.size(); ++i) {
      if (!down[i]) continue;
      if (!rolls[i]) rolls[i] = &roll_in_place(s, static_cast<int>(i), remaining, r.weight);
      reach = std::min(reach, rolls[i]->reach);
    }
    if (!std::isfinite(reach)) return 0.0;
    // Force closure along the way, every step (the fingers' rolls share their steps).
    std::size_t steps = std::numeric_limits<std::size_t>::max();
    const std::vector<double>* alpha = nullptr;
    for (std::size_t i = 0; i < down.size(); ++i)
      if (down[i] && rolls[i]->u.size() < steps) {
        steps = rolls[i]->u.size();
        alpha = &rolls[i]->alpha;
      }
    double ok = 0.0;
    for (std::size_t k = 0; k < steps; ++k) {
      std::vector<double> u;
      for (std::size_t i = 0; i < down.size(); ++i)
        if (down[i]) u.push_back(rolls[i]->u[k]);
      const double e = epsilon_of(u);
      if (e < target_ || e <= 0.0) break;
      ok = (*alpha)[k];
    }
    return ok;
  }

  // The re-grasps of node n (planner.h, step 2): sequences of up to kMaxGaits single-finger
  // gaits — put a free finger down at u, move a touching finger to u, park a touching
  // finger — each lift leaving a force-closure grasp with ε ≥ target, and the grasp at the
  // end force-closure with ε ≥ target; no finger moved twice, except a helper put down and
  // parked again. Built level by level, keeping
  // the kKeptPerLevel best by margin at each level; ranked by margin, best first.
  std::vector<Regrasp> regrasps(const Node& n) const {
    const State& s = n.state;
    const std::size_t nf = s.contacts.size();
    std::vector<std::vector<double>> cand(nf);
    for (std::size_t i = 0; i < nf; ++i) cand[i] = contact_candidates(s, static_cast<int>(i));
    // A grasp under construction: each finger's contact (nullopt: in the air).
    struct Partial {
      std::vector<std::optional<double>> u;
      std::vector<GaitPhase> gaits;
      std::string words;
      std::vector<bool> moved;
      std::vector<bool> helper;  // put down in this re-grasp from the air
      double margin = kInf;
    };
    const auto eps = [&](const std::vector<std::optional<double>>& u, int without) {
      std::vector<double> us;
      for (std::size_t i = 0; i < u.size(); ++i)
        if (u[i] && static_cast<int>(i) != without) us.push_back(*u[i]);
      return epsilon_of(us);
    };
    const auto apart = [&](const std::vector<std::optional<double>>& u, int f, double uf) {
      const double r = model_.fingers[static_cast<std::size_t>(f)].tip_radius;
      for (std::size_t i = 0; i < u.size(); ++i) {
        if (static_cast<int>(i) == f || !u[i]) continue;
        if ((model_.curve->point(uf) - model_.curve->point(*u[i])).norm() <
            r + model_.fingers[i].tip_radius + model_.clearance_threshold)
          return false;
      }
      return true;
    };
    Partial root;
    for (const Contact& c : s.contacts)
      root.u.push_back(c.touching ? std::optional<double>(c.u) : std::nullopt);
    root.moved.assign(nf, false);
    root.helper.assign(nf, false);

    std::vector<Regrasp> out;
    std::vector<Partial> level{root};
    for (int depth = 0; depth < kMaxGaits && !level.empty(); ++depth) {
      std::vector<Partial> next;
      for (const Partial& p : level) {
        for (std::size_t fi = 0; fi < nf; ++fi) {
          // A finger acts once, except that a helper put down in this re-grasp may be
          // lifted and parked again (the paper's gait stages).
          const bool helper = p.moved[fi] && p.helper[fi];
          if (p.moved[fi] && !helper) continue;
          // Parking a helper straight after putting it down would undo it.
          if (helper && p.gaits.back().finger == static_cast<int>(fi)) continue;
          const int f = static_cast<int>(fi);
          const bool down = p.u[fi].has_value();
          // Lifting f leaves the others to hold alone.
          const double hold = down ? eps(p.u, f) : kInf;
          if (down && (hold < target_ || hold <= 0.0)) continue;
          const auto extend = [&](std::optional<double> to, const std::string& word) {
            Partial q = p;
            q.u[fi] = to;
            q.helper[fi] = !down && to.has_value() && !p.moved[fi];
            q.moved[fi] = true;
            q.gaits.push_back(gait_to(f, to));
            q.words += (q.words.empty() ? "" : ", ") + word + " " + std::to_string(f + 1);
            q.margin = std::min(p.margin, hold);
            next.push_back(std::move(q));
          };
          if (down) extend(std::nullopt, "park");
          if (helper) continue;
          for (const double u : cand[fi])
            if (apart(p.u, f, u)) extend(u, down ? "move" : "place");
        }
      }
      // The complete ones: force-closure at the end with ε ≥ target.
      for (const Partial& q : next) {
        const double end = eps(q.u, -1);
        if (end < target_ || end <= 0.0) continue;
        Regrasp r;
        r.gaits = q.gaits;
        r.words = q.words;
        r.margin = std::min(q.margin, end);
        out.push_back(std::move(r));
      }
      std::stable_sort(next.begin(), next.end(),
                       [](const Partial& a, const Partial& b) { return a.margin > b.margin; });
      if (next.size() > kKeptPerLevel) next.resize(kKeptPerLevel);
      level = std::move(next);
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const Regrasp& a, const Regrasp& b) { return a.margin > b.margin; });
    return out;
  }

  // Expands n: its re-grasps (at the root also the roll straight away), ranked by the
  // look-ahead; the best kCandidates of them (at most two of a kind, "place 3, move 1,
  // park 3", …) go to the open list, each estimated from its look-ahead's reach.
  template <class Push>
  void expand(const std::shared_ptr<const Node>& n, std::string& blocked, Push push) {
    const double remaining = task_.goal.rotation - n->rotation;
    in_place_.clear();
    placed_.clear();
    std::vector<Regrasp> options = regrasps(*n);
    if (options.empty())
      blocked = "no re-grasp keeps ε ≥ " + format_double(target_) + " at " +
                format_double(n->rotation / kDeg) + "°";
    if (n->phases.empty()) options.insert(options.begin(), Regrasp{});
    std::vector<Regrasp> scored;
    for (Regrasp& r : options) {
      if (check_stop()) return;
      r.score = look_ahead(n->state, r, remaining);
      if (r.score > 0.0) scored.push_back(r);
    }
    // By the look-ahead's reach; ties to the larger margin (the options come by margin).
    std::stable_sort(scored.begin(), scored.end(),
                     [](const Regrasp& a, const Regrasp& b) { return a.score > b.score; });
    int kept = 0;
    std::map<std::string, int> per_kind;
    for (Regrasp& r : scored) {
      if (kept >= kCandidates) break;
      if (++per_kind[r.words] > 2) continue;
      Entry e;
      e.kind = Entry::Kind::regrasp;
      e.f = static_cast<double>(n->stages.size()) + (r.gaits.empty() ? 1.0 : 2.0) +
            stages_left(std::abs(remaining) - r.score);
      e.margin = r.gaits.empty() ? n->min_epsilon : std::min(n->min_epsilon, r.margin);
      e.node = n;
      e.regrasp = std::move(r);
      push(std::move(e));
      ++kept;
    }
  }

  // The gaits of re-grasp r from node n, simulated: the node they lead to (no roll yet), or
  // nullopt when a gait fails (`blocked` says why).
  std::optional<Node> regrasp(const Node& n, const Regrasp& r, std::string& blocked) {
    if (r.gaits.empty()) return n;
    const int index = static_cast<int>(n.phases.size());
    std::vector<Phase> gaits(r.gaits.begin(), r.gaits.end());
    Simulated g = simulate(n.state, gaits, index);
    if (g.failure) {
      blocked = std::string(g.failure->what());
      return std::nullopt;
    }
    Node c = n;
    const auto [eps, clear] = margins(g.trajectory);
    if (eps < target_) return std::nullopt;
    c.phases.insert(c.phases.end(), gaits.begin(), gaits.end());
    c.state = g.state;
    c.min_epsilon = std::min(c.min_epsilon, eps);
    c.min_clearance = std::min(c.min_clearance, clear);
    c.gaits += static_cast<int>(gaits.size());
    StageRecord stage;
    stage.kind = "regrasp";
    stage.first_phase = index;
    stage.last_phase = index + static_cast<int>(gaits.size()) - 1;
    stage.ended_by = r.words;
    stage.modes = modes_of(model_, g.state);
    stage.min_epsilon = eps;
    stage.min_clearance = clear;
    c.stages.push_back(stage);
    mark(c);
    return c;
  }

  void add_roll(Node& c, const RollOutcome& roll, int index) {
    const auto [eps, clear] = margins(roll.sim.trajectory);
    const sim::PhaseRecord& rec = roll.sim.trajectory.phases.back();
    c.phases.push_back(roll.roll);
    c.state = roll.sim.state;
    c.rotation += rec.rotation;
    c.min_epsilon = std::min(c.min_epsilon, eps);
    c.min_clearance = std::min(c.min_clearance, clear);
    ++c.rolls;
    StageRecord stage;
    stage.kind = "roll";
    stage.first_phase = index;
    stage.last_phase = index;
    stage.ended_by = rec.stopped_by;
    stage.modes = modes_of(model_, c.state);
    stage.rotation = rec.rotation;
    stage.min_epsilon = eps;
    stage.min_clearance = clear;
    c.stages.push_back(stage);
    mark(c);
    best_rotation_ = std::max(best_rotation_, std::abs(c.rotation));
  }

  // The initial grasps when the task leaves them to the planner: two fingers on contacts of
  // the grid, each in the posture whose look-ahead roll reaches furthest (roll_placed), the
  // others at their clearest parking posture, every body clear by the clearance threshold.
  // A pair is judged by its roll toward the goal: the lesser of the two fingers' reaches,
  // kept while the pair's ε stays at least kInitialPairEpsilon (or above 0 for a pair that
  // starts below it). The pairs that start at or above kInitialPairEpsilon come first, then
  // the furthest roll, then the larger ε, then grid order; the first kCandidates of them are
  // returned, each at least two grid steps from the earlier ones of the same two fingers.
  std::vector<Root> initial_grasps() {
    State s;
    s.X_WO = task_.scenario.initial_pose;
    const std::size_t nf = model_.fingers.size();
    s.q.assign(nf, Joints{});
    s.contacts.assign(nf, Contact{});
    // Every finger parked at its clearest posture, each with the fingers before it parked.
    for (std::size_t i = 0; i < nf; ++i) s.q[i] = clearest_posture(s, i);
    homes_ = s.q;
    const double remaining = task_.goal.rotation;
    std::vector<std::vector<double>> cand(nf);
    for (std::size_t i = 0; i < nf; ++i) cand[i] = contact_candidates(s, static_cast<int>(i));
    placed_.clear();
    struct Pair {
      bool preferred;
      double reach, eps;
      std::size_t a, b;
      double ua, ub;
      double weight;  // the redundancy resolution its reach is for
    };
    std::vector<Pair> pairs;
    const double floor = task_.planner.min_epsilon;
    for (std::size_t a = 0; a < nf; ++a)
      for (std::size_t b = a + 1; b < nf; ++b)
        for (const double ua : cand[a])
          for (const double ub : cand[b]) {
            if ((model_.curve->point(ua) - model_.curve->point(ub)).norm() <
                model_.fingers[a].tip_radius + model_.fingers[b].tip_radius +
                    model_.clearance_threshold)
              continue;
            const double eps = epsilon_of({ua, ub});
            if (eps <= 0.0 || eps < floor) continue;
            const bool preferred = eps >= std::max(kInitialPairEpsilon, floor);
            const double keep = preferred ? std::max(kInitialPairEpsilon, floor) : 0.0;
            // The redundancy resolution under which the pair rolls furthest (the first of
            // equals).
            std::optional<Pair> best;
            for (const double w : kRollingWeights) {
              const FingerRoll& ra = roll_placed(s, static_cast<int>(a), ua, remaining, w);
              const FingerRoll& rb = roll_placed(s, static_cast<int>(b), ub, remaining, w);
              if (!ra.placement || !rb.placement) continue;
              const std::size_t steps = std::min(ra.u.size(), rb.u.size());
              std::size_t ok = 0;
              while (ok < steps) {
                const double e = epsilon_of({ra.u[ok], rb.u[ok]});
                if (e <= 0.0 || e < keep) break;
                ++ok;
              }
              const double reach =
                  ok == 0 ? 0.0 : (ra.u.size() <= rb.u.size() ? ra : rb).alpha[ok - 1];
              if (!best || reach > best->reach) best = Pair{preferred, reach, eps, a, b, ua, ub, w};
            }
            if (best) pairs.push_back(*best);
          }
    std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
      if (x.preferred != y.preferred) return x.preferred;
      if (x.reach != y.reach) return x.reach > y.reach;
      return x.eps > y.eps;
    });
    const double apart = 2.0 * kTwoPi / kContactGrid + 1e-9;
    std::vector<Root> roots;
    std::vector<const Pair*> taken;
    for (const Pair& p : pairs) {
      if (roots.size() >= static_cast<std::size_t>(kCandidates)) break;
      const bool near = std::any_of(taken.begin(), taken.end(), [&](const Pair* t) {
        return t->a == p.a && t->b == p.b &&
               std::abs(std::remainder(t->ua - p.ua, kTwoPi)) < apart &&
               std::abs(std::remainder(t->ub - p.ub, kTwoPi)) < apart;
      });
      if (near) continue;
      // Both placed: clear of each other and of the parked fingers.
      Root root;
      root.placements.resize(nf);
      for (std::size_t i = 0; i < nf; ++i) root.placements[i].joints = homes_[i];
      root.placements[p.a] =
          *roll_placed(s, static_cast<int>(p.a), p.ua, remaining, p.weight).placement;
      root.placements[p.b] =
          *roll_placed(s, static_cast<int>(p.b), p.ub, remaining, p.weight).placement;
      sim::Scenario trial = task_.scenario;
      trial.initial = root.placements;
      root.state = sim::initial_state(trial);
      if (!(runner_.checker()
                .check(root.state.X_WO, root.state.q, sim::touching_mask(root.state))
                .clearance > model_.clearance_threshold))
        continue;
      taken.push_back(&p);
      roots.push_back(std::move(root));
    }
    return roots;
  }

  sim::Scenario scenario_of(const Node& n) const {
    sim::Scenario sc = task_.scenario;
    sc.phases = n.phases;
    const Root& root = roots_[static_cast<std::size_t>(n.root)];
    if (!task_.initial_given) sc.initial = root.placements;
    if (sc.phases.empty()) sc.phases.push_back(roll_toward(root.state, 0.0, 0.0));
    return sc;
  }

  PlanStats stats_of(const Node& n) const {
    PlanStats st;
    st.stages = static_cast<int>(n.stages.size());
    st.rolls = n.rolls;
    st.gaits = n.gaits;
    st.min_epsilon = std::isfinite(n.min_epsilon) ? n.min_epsilon : 0.0;
    st.min_clearance = std::isfinite(n.min_clearance) ? n.min_clearance : 0.0;
    st.rotation = n.rotation;
    st.expansions = expansions_;
    st.simulated_rows = rows_;
    st.look_ahead_steps = horizon_steps_;
    st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    st.stage_records = n.stages;
    return st;
  }

  const sim::Task& task_;
  const sim::Model& model_;
  sim::PhaseRunner runner_;
  // The look-ahead's rolls of the node being expanded.
  std::map<std::pair<int, double>, std::optional<FingerRoll>> in_place_;         // (f, weight)
  std::map<std::tuple<int, double, double>, std::optional<FingerRoll>> placed_;  // (f, u, weight)
  PlanControl control_;
  std::chrono::steady_clock::time_point start_;
  // The goal's displacement per rad of its rotation: every roll moves the object by its
  // rotation times this, so that the object arrives at the goal's pose when it has turned
  // by the goal's rotation (a roll's translation and rotation follow the same profile, and
  // one stopped at an event has done the same fraction of both).
  Vec2 translation_per_rad_;
  std::vector<Joints> homes_;
  // The initial grasps the search starts from: the task's, or those chosen (initial_grasps).
  std::vector<Root> roots_;
  double target_ = 0.0;
  // The object's symmetry period signed as the goal (symmetry_period); 0 when it has none
  // or the goal is not a rotation beyond it alone (period closures are then not tried).
  double period_ = 0.0;
  long rows_ = 0;
  long limit_ = 0;  // the rows the search at the current target may reach
  long horizon_steps_ = 0;
  long expansions_ = 0;
  double best_rotation_ = 0.0;
  bool stopped_ = false;
  std::string stop_cause_;
};

}  // namespace

PlanResult plan(const sim::Task& task, const PlanControl& control) {
  PlanResult result = Search(task, control).run();
  if (!result.found) return result;
  // The plan is replayed from the start as `fingergait run` will: from its YAML.
  const sim::RunResult replay = sim::run_scenario(
      sim::parse_scenario(sim::scenario_to_yaml(result.scenario), result.scenario.source));
  const Pose2& end = replay.final_state.X_WO;
  const Pose2& start = task.scenario.initial_pose;
  // The displacement within the distance the rotation's tolerance moves the farthest point.
  const double reach = std::max(1.0, task.scenario.model.curve->max_radius());
  const bool at_goal =
      std::abs(end.theta - start.theta - task.goal.rotation) <= task.goal.tolerance &&
      (end.p - start.p - task.goal.translation).norm() <= task.goal.tolerance * reach;
  // The margins of the plan are the replay's (a repeated period replays a rounding error
  // away from the period simulated in the search).
  if (!replay.trajectory.rows.empty()) {
    double eps = kInf, clear = kInf;
    for (const sim::TrajectoryRow& row : replay.trajectory.rows) {
      eps = std::min(eps, row.epsilon);
      clear = std::min(clear, row.clearance);
    }
    result.stats.min_epsilon = eps;
    result.stats.min_clearance = clear;
  }
  if (replay.failure || !at_goal) {
    result.found = false;
    result.stats.blocked_by =
        "the plan found did not replay (" +
        (replay.failure ? std::string(replay.failure->what()) : std::string("goal missed")) + ")";
  }
  return result;
}

}  // namespace fingergait::plan
