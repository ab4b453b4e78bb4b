// Rolls and the single-finger look-ahead of search.h.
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

RollPhase Search::roll_toward(const State& s, double done, double weight) const {
  RollPhase r;
  const double sigma = path_.goal - done;
  std::tie(r.rotation, r.translation) = path_.roll(sigma, file_angle);
  r.center = s.X_WO.p;
  r.duration =
      std::max(0.5, std::abs(path_.progress_of(r.rotation, r.translation)) / tuning_.roll_rate);
  r.rolling_weight = weight;
  r.until = RollPhase::Until::event;
  return r;
}

bool Search::usable(const sim::TrajectoryRow& r) const {
  if (!r.fc || r.epsilon < target_ || !holds(r)) return false;
  for (std::size_t i = 0; i < r.q.size(); ++i)
    if (r.contacts[i].touching && std::abs(std::sin(r.q[i][1])) < tuning_.singular_margin)
      return false;
  return true;
}

std::optional<Search::RollOutcome> Search::roll_from(const State& s, double done, int index,
                                                     double weight) {
  const RollPhase toward = roll_toward(s, done, weight);
  RollOutcome out{toward, simulate(s, {toward}, index), {}};
  const std::vector<sim::TrajectoryRow>& rows = out.sim.trajectory.rows;
  if (rows.size() < 2) return std::nullopt;
  std::size_t good = rows.size();
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (!usable(rows[k])) {
      good = k;
      break;
    }
  if (good == rows.size() && !out.sim.failure) {
    const sim::PhaseRecord& rec = out.sim.trajectory.phases.back();
    if (rec.stopped_by && rec.stopped_by->kind == sim::EventKind::end) {
      out.roll.until = RollPhase::Until::end;  // the same motion: nothing stopped it
      return out;
    }
    // Stopped by an event in motion: cut just short of it, so that it comes to rest.
    const sim::Trajectory& tr = out.sim.trajectory;
    std::optional<RollOutcome> cut = cut_roll(
        s, progress_to(tr, rows.size() - 1) * (1.0 - tuning_.event_backoff), index, weight);
    if (!cut) cut = cut_roll(s, progress_to(tr, rows.size() - 2), index, weight);
    if (cut) cut->cut_before = sim::stopped_by_text(rec);
    return cut;
  }
  // Cut: the progress reached at the last good row.
  if (good < 2) return std::nullopt;
  return cut_roll(s, progress_to(out.sim.trajectory, good - 1), index, weight);
}

double Search::progress_to(const sim::Trajectory& tr, std::size_t k) const {
  FINGERGAIT_DEMAND(k < tr.rows.size());
  const sim::TrajectoryRow& first = tr.rows.front();
  return path_.progress_of(tr.rows[k].X_WO.theta - first.X_WO.theta,
                           tr.rows[k].X_WO.p - first.X_WO.p);
}

std::optional<Search::RollOutcome> Search::cut_roll(const State& s, double progress, int index,
                                                    double weight) {
  if (std::abs(progress) < 0.5 * kDeg) return std::nullopt;
  RollPhase cut;
  std::tie(cut.rotation, cut.translation) = path_.roll(progress, file_angle);
  cut.center = s.X_WO.p;
  cut.duration = std::max(0.5, std::abs(progress) / tuning_.roll_rate);
  cut.rolling_weight = weight;
  cut.until = RollPhase::Until::end;
  Simulated again = simulate(s, {cut}, index);
  if (again.failure) return std::nullopt;
  for (const sim::TrajectoryRow& r : again.trajectory.rows)
    if (!usable(r)) return std::nullopt;
  return RollOutcome{cut, std::move(again), {}};
}

bool Search::holds(const sim::Trajectory& tr) const {
  return std::all_of(tr.rows.begin(), tr.rows.end(),
                     [this](const sim::TrajectoryRow& r) { return holds(r); });
}

std::pair<double, double> Search::margins(const sim::Trajectory& tr) {
  double eps = kInf, clear = kInf;
  for (const sim::TrajectoryRow& r : tr.rows) {
    eps = std::min(eps, r.epsilon);
    clear = std::min(clear, r.clearance);
  }
  return {eps, clear};
}

Search::FingerRoll Search::horizon(const State& s, int f, const Joints& q0, const Contact& c0,
                                   double remaining, double weight) {
  const double sign = remaining >= 0 ? 1.0 : -1.0;
  const FingerRollPath path =
      roll_alone(model_, runner_.checker(), s, f, q0, c0.u,
                 RollAlone{std::abs(remaining), Twist2{sign * path_.omega, sign * path_.v},
                           tuning_.horizon_step, tuning_.horizon_max, model_.clearance_threshold,
                           weight, path_.rotation_leads ? 0 : tuning_.first_step_halvings});
  horizon_steps_ += static_cast<long>(path.u.size());
  return FingerRoll{path.reach, path.alpha, path.u, std::nullopt};
}

void Search::look_from(const State& s, double remaining) {
  std::string key = SimulationMemo::key_of(s, {}, 0);
  key.append(reinterpret_cast<const char*>(&remaining), sizeof remaining);
  auto [it, fresh] = look_memos_.try_emplace(key);
  if (fresh) {
    it->second = std::make_unique<LookAheadMemo>();
    look_order_.push_back(std::move(key));
    while (look_order_.size() > std::max<std::size_t>(1, tuning_.look_ahead_states)) {
      look_memos_.erase(look_order_.front());
      look_order_.pop_front();
    }
  }
  look_ = it->second.get();
}

const Search::FingerRoll& Search::roll_in_place(const State& s, int f, double remaining,
                                                double weight) {
  FINGERGAIT_DEMAND(look_ != nullptr);  // look_from first
  auto& memo = look_->in_place[{f, weight}];
  if (!memo)
    memo = horizon(s, f, s.q[static_cast<std::size_t>(f)], s.contacts[static_cast<std::size_t>(f)],
                   remaining, weight);
  return *memo;
}

const Search::FingerRoll& Search::roll_placed(const State& s, int f, double u, double remaining,
                                              double weight) {
  FINGERGAIT_DEMAND(look_ != nullptr);  // look_from first
  auto& memo = look_->placed[{f, u, weight}];
  if (memo) return *memo;
  FingerRoll best;
  const Vec2 n_W = rotate(s.X_WO.theta, model_.curve->inward_normal(u));
  const double normal = std::atan2(n_W.y(), n_W.x());
  // A posture whose roll reaches the whole horizon cannot be bettered: the first wins.
  const double whole = std::min(std::abs(remaining), tuning_.horizon_max);
  for (const int elbow : {1, -1}) {
    for (int k = -3; k <= 3 && !(best.placement && best.reach >= whole * (1 - 1e-12)); ++k) {
      sim::FingerPlacement p;
      p.u = u;
      p.phi3 = file_angle(std::remainder(normal + k * 20.0 * kDeg, kTwoPi));
      p.elbow = elbow;
      const std::vector<sim::Posture> at = sim::reachable_postures(
          model_, f, s.X_WO, u, p, sim::Approach{tuning_.lift, tuning_.gait_samples});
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

double Search::look_ahead(const State& s, std::span<const RegraspStep> steps, double weight,
                          double remaining) {
  const std::optional<LookAhead> rolls = look_ahead_rolls(s, steps, weight, remaining);
  return rolls ? look_ahead_reach(*rolls) : 0.0;
}

std::optional<Search::LookAhead> Search::look_ahead_rolls(const State& s,
                                                          std::span<const RegraspStep> steps,
                                                          double weight, double remaining) {
  LookAhead out;
  out.rolls.assign(s.contacts.size(), nullptr);
  std::vector<const FingerRoll*>& rolls = out.rolls;
  std::vector<bool> down = sim::touching_mask(s);
  // Each step's finger and the roll it would roll with; a finger put down or slid where no
  // posture rolls: none. The posture a slide leaves is the slide's own; the best one at its
  // end stands in for it (the roll after it is simulated from where the slide really ends).
  for (const RegraspStep& st : steps) {
    const auto fi = static_cast<std::size_t>(st.finger);
    FINGERGAIT_DEMAND(fi < rolls.size() && down.size() == rolls.size());
    if (st.kind == RegraspStep::Kind::park) {
      down[fi] = false;
      rolls[fi] = nullptr;
      continue;
    }
    const FingerRoll& fr = roll_placed(s, st.finger, st.u, remaining, weight);
    if (!fr.placement) return std::nullopt;
    if (st.kind != RegraspStep::Kind::slide) down[fi] = true;
    rolls[fi] = &fr;
  }
  bool any = false;
  for (std::size_t i = 0; i < down.size(); ++i) {
    if (!down[i]) continue;
    any = true;
    if (!rolls[i]) rolls[i] = &roll_in_place(s, static_cast<int>(i), remaining, weight);
  }
  if (!any) return std::nullopt;
  // The fingers' rolls share their steps: the grasp's roll is checked at those of the one with
  // the fewest (the first such).
  std::size_t fewest = std::numeric_limits<std::size_t>::max();
  for (const FingerRoll* fr : rolls)
    if (fr && fr->u.size() < fewest) {
      fewest = fr->u.size();
      out.shortest = fr;
    }
  out.bound = fewest == 0 ? 0.0 : out.shortest->alpha[fewest - 1];
  return out;
}

double Search::look_ahead_reach(const LookAhead& a) {
  // Re-grasps that leave the same fingers down on the same rolls (moves in another order, a
  // helper put down and parked again) share their look-ahead.
  FINGERGAIT_DEMAND(look_ != nullptr);  // look_from first
  LookAheadKey key{target_, a.rolls};
  if (const auto it = look_->reach.find(key); it != look_->reach.end()) return it->second;
  // Force closure along the way, every step.
  double ok = 0.0;
  for (std::size_t k = 0; k < a.shortest->u.size(); ++k) {
    std::vector<double> u;
    for (const FingerRoll* fr : a.rolls)
      if (fr) u.push_back(fr->u[k]);
    const double e = epsilon_afresh(u, target_ > 0.0 ? target_ : kInf);
    if (e < target_ || e <= 0.0) break;
    ok = a.shortest->alpha[k];
  }
  look_->reach.emplace(std::move(key), ok);
  return ok;
}

void Search::add_roll(Node& c, const RollOutcome& roll, int index) {
  const auto [eps, clear] = margins(roll.sim.trajectory);
  FINGERGAIT_DEMAND(!roll.sim.trajectory.phases.empty() &&
                    roll.sim.trajectory.phases.back().kind == sim::PhaseKind::roll);
  // The roll was simulated as the node's next phase.
  FINGERGAIT_DEMAND(index == static_cast<int>(c.phases.size()));
  const sim::PhaseRecord& rec = roll.sim.trajectory.phases.back();
  c.phases.push_back(roll.roll);
  c.state = roll.sim.state;
  c.rotation += rec.rotation;
  c.progress += path_.progress_of(rec.rotation, rec.translation);
  c.min_epsilon = std::min(c.min_epsilon, eps);
  c.min_clearance = std::min(c.min_clearance, clear);
  ++c.rolls;
  StageRecord stage;
  stage.kind = "roll";
  stage.first_phase = index;
  stage.last_phase = index;
  stage.ended_by =
      roll.cut_before.empty() ? sim::stopped_by_text(rec) : "end, cut before " + roll.cut_before;
  stage.modes = modes_of(model_, c.state);
  stage.rotation = rec.rotation;
  stage.min_epsilon = eps;
  stage.min_clearance = clear;
  c.stages.push_back(stage);
  mark(c);
  best_progress_ = std::max(best_progress_, std::abs(c.progress));
}

}  // namespace fingergait::plan::internal
