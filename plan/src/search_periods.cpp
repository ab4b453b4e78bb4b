// Periods of search.h: closing a half turn back to a waypoint, and repeating it.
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
#include "fingergait/core/io.h"
#include "fingergait/core/wrench.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/placement.h"
#include "regrasp_path.h"
#include "search.h"

namespace fingergait::plan::internal {

double symmetry_period(const Curve& curve) {
  for (int k = 0; k < 64; ++k) {
    const double u = kTwoPi * (k + 0.5) / 64.0;
    if ((curve.point(u + kPi) + curve.point(u)).norm() > 1e-12 * curve.max_radius()) return 0.0;
  }
  return kPi;
}

bool periodic_task(const Task& task) {
  const double period = symmetry_period(*task.scenario.model.curve);
  return period > 0.0 && task.goal.translation.norm() == 0.0 &&
         std::abs(task.goal.rotation) > period + task.goal.tolerance;
}

Node Search::repeat(const Node& n, const Waypoint& back) const {
  Node whole = n;
  whole.phases.resize(back.phases);
  whole.stages.resize(back.stages);
  whole.rotation = back.rotation;
  whole.gaits = whole.slides = whole.rolls = 0;
  for (const StageRecord& st : whole.stages) count(whole, st);
  const double left = task_.goal.rotation - back.rotation;
  const int periods =
      static_cast<int>(std::floor((std::abs(left) + task_.goal.tolerance) / std::abs(period_)));
  for (int k = 0; k < periods; ++k) append_turned(whole, n, back, k * period_, kInf);
  const double rest = left - periods * period_;
  if (std::abs(rest) > task_.goal.tolerance) append_turned(whole, n, back, periods * period_, rest);
  whole.progress = whole.rotation;  // a periodic task's goal is a pure rotation (goal_path.h)
  return whole;
}

void Search::count(Node& n, const StageRecord& st) {
  for (int k = st.first_phase; k <= st.last_phase; ++k)
    ++on_phase(
        n.phases[static_cast<std::size_t>(k)], [&](const RollPhase&) -> int& { return n.rolls; },
        [&](const GaitPhase&) -> int& { return n.gaits; },
        [&](const SlidePhase&) -> int& { return n.slides; });
}

void Search::append_turned(Node& to, const Node& n, const Waypoint& back, double by,
                           double upto) const {
  double turned = 0.0;
  for (std::size_t k = back.stages; k < n.stages.size(); ++k) {
    StageRecord st = n.stages[k];
    const int offset = static_cast<int>(to.phases.size()) - st.first_phase;
    bool last = false;
    for (int ph = st.first_phase; ph <= st.last_phase; ++ph) {
      Phase phase = n.phases[static_cast<std::size_t>(ph)];
      on_phase(
          phase,
          [&](GaitPhase& g) {
            if (g.target.u) g.target.u = wrap_parameter(*g.target.u + by);
          },
          [&](SlidePhase& sl) { sl.u = wrap_parameter(sl.u + by); },
          [&](RollPhase& r) {
            if (!std::isfinite(upto) || std::abs(turned + st.rotation) < std::abs(upto)) return;
            // The roll that passes the rest of the goal, cut there.
            const double part = upto - turned;
            r.rotation = file_angle(part);
            r.duration = std::max(0.5, std::abs(part) / tuning_.roll_rate);
            r.until = RollPhase::Until::end;
            st.rotation = part;
            st.ended_by = "end";
            last = true;
          });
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

namespace {

// The same joint angles, to 1e-7 rad (mod 2π).
bool same_joints(const Joints& a, const Joints& b) {
  for (int j = 0; j < 3; ++j)
    if (std::abs(std::remainder(a[j] - b[j], kTwoPi)) > 1e-7) return false;
  return true;
}

}  // namespace

std::optional<Search::Closing> Search::closing_of(const Node& n, const Waypoint& back) const {
  const State& m = back.state;
  const State& s = n.state;
  const std::size_t nf = s.contacts.size();
  Closing cl;
  RegraspPathProblem& problem = cl.problem;
  problem.spots.resize(nf);
  problem.from.assign(nf, kParked);
  problem.to.assign(nf, kParked);
  cl.exact.resize(nf);
  cl.target_spot.assign(nf, kParked);
  for (std::size_t i = 0; i < nf; ++i) {
    std::vector<double>& spots = problem.spots[i];
    spots = reachable_contacts(s, static_cast<int>(i));
    if (m.contacts[i].touching) {
      sim::FingerPlacement p;
      p.u = wrap_parameter(m.contacts[i].u + period_);
      p.phi3 = sim::forward_kinematics(model_.fingers[i], m.q[i]).phi[2];
      p.elbow = m.q[i][1] >= 0.0 ? 1 : -1;
      cl.exact[i] = p;
      cl.target_spot[i] = static_cast<int>(spots.size());
      problem.to[i] = cl.target_spot[i];
      spots.push_back(*p.u);
    } else if (!s.contacts[i].touching && !same_joints(s.q[i], m.q[i])) {
      return std::nullopt;  // parked elsewhere than where the period must end
    }
    if (s.contacts[i].touching) {
      if (m.contacts[i].touching && same_joints(s.q[i], m.q[i])) {
        problem.from[i] = cl.target_spot[i];
      } else {
        problem.from[i] = static_cast<int>(spots.size());
        spots.push_back(s.contacts[i].u);
      }
    }
  }
  problem.target = target_;
  problem.max_gaits = tuning_.max_close_gaits;
  return cl;
}

std::optional<Node> Search::follow(const Node& n, Closing& cl, const RegraspPath& path,
                                   std::string& blocked) {
  const RegraspPathProblem& problem = cl.problem;
  Node c = n;
  std::vector<int> g = problem.from;
  std::string words;
  for (const RegraspMove& move : path.moves) {
    GaitPhase gait = gait_to(move.finger, std::nullopt);
    const auto fi = static_cast<std::size_t>(move.finger);
    FINGERGAIT_DEMAND(fi < g.size() && fi < problem.spots.size());
    FINGERGAIT_DEMAND(
        move.spot == kParked ||
        (move.spot >= 0 && static_cast<std::size_t>(move.spot) < problem.spots[fi].size()));
    const bool down = g[fi] != kParked;
    if (move.spot != kParked) {
      gait = gait_to(move.finger, problem.spots[fi][static_cast<std::size_t>(move.spot)]);
      if (move.spot == cl.target_spot[fi]) gait.target = *cl.exact[fi];
    }
    const int index = static_cast<int>(c.phases.size());
    Simulated sm = simulate(c.state, {gait}, index);
    const double eps = sm.failure ? 0.0 : margins(sm.trajectory).first;
    if (sm.failure || eps < target_ || !holds(sm.trajectory)) {
      if (sm.failure) blocked = std::string(sm.failure->what());
      cl.failed.insert({g, {move.finger, move.spot}});
      return std::nullopt;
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
  if (!path.moves.empty()) {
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

std::optional<Node> Search::close_to(const Node& n, const Waypoint& back, std::string& blocked) {
  std::optional<Closing> cl = closing_of(n, back);
  if (!cl) return std::nullopt;
  RegraspPathProblem& problem = cl->problem;
  const std::size_t nf = n.state.contacts.size();
  const auto u_of = [&](const std::vector<int>& g) {
    std::vector<double> u;
    for (std::size_t i = 0; i < nf; ++i)
      if (g[i] != kParked) u.push_back(problem.spots[i][static_cast<std::size_t>(g[i])]);
    return u;
  };
  problem.epsilon = [&](const std::vector<int>& g) { return epsilon_of(u_of(g)); };
  // A finger f put at `spot` in grasp g: not a move that failed, its tip clear of the others
  // (the spots' points looked up once: the search asks for every move of every grasp).
  std::vector<std::vector<Vec2>> at(nf);
  for (std::size_t i = 0; i < nf; ++i)
    for (const double u : problem.spots[i]) at[i].push_back(point_at(u));
  problem.allowed = [&](const std::vector<int>& g, int f, int spot) {
    if (!cl->failed.empty() && cl->failed.count({g, {f, spot}}) != 0) return false;
    if (spot == kParked) return true;
    const auto fi = static_cast<std::size_t>(f);
    const Vec2& pf = at[fi][static_cast<std::size_t>(spot)];
    const double r = model_.fingers[fi].tip_radius;
    for (std::size_t i = 0; i < nf; ++i) {
      if (i == fi || g[i] == kParked) continue;
      if ((pf - at[i][static_cast<std::size_t>(g[i])]).norm() <
          r + model_.fingers[i].tip_radius + model_.clearance_threshold)
        return false;
    }
    return true;
  };
  for (int attempt = 0; attempt < tuning_.close_attempts; ++attempt) {
    const std::optional<RegraspPath> path = find_regrasp_path(problem);
    if (!path) {
      blocked = "no gaits return the grasp to its start after a period";
      return std::nullopt;
    }
    std::optional<Node> c = follow(n, *cl, *path, blocked);
    if (!c) continue;  // a gait failed: barred, and the path searched again
    // The world as at the waypoint: the same joints and the same fingers in contact.
    const State& m = back.state;
    for (std::size_t i = 0; i < nf; ++i)
      if (c->state.contacts[i].touching != m.contacts[i].touching ||
          !same_joints(c->state.q[i], m.q[i]))
        return std::nullopt;
    return c;
  }
  return std::nullopt;
}

}  // namespace fingergait::plan::internal
