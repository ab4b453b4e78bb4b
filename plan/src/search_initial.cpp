// The initial grasps of search.h: the parking postures, and the grasps of two, three and
// every finger the planner chooses for a task without initial.fingers.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "finger_roll.h"
#include "fingergait/core/error.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/placement.h"
#include "search.h"

namespace fingergait::plan::internal {

Joints Search::clearest_posture(const State& s, std::size_t i) const {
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
        if (!sim::into_limits(model_.fingers[i], q[i])) continue;
        const double cl =
            runner_.checker().check_finger(static_cast<int>(i), s.X_WO, q, touching).clearance;
        if (cl > best) {
          best = cl;
          home = q[i];
        }
      }
  return home;
}

std::vector<Joints> Search::home_postures(const State& s) const {
  std::vector<Joints> homes(s.q.size());
  for (std::size_t i = 0; i < s.q.size(); ++i)
    homes[i] = s.contacts[i].touching ? clearest_posture(s, i) : s.q[i];
  return homes;
}

std::vector<sim::FingerPlacement> Search::parked_placements() const {
  std::vector<sim::FingerPlacement> placements(homes_.size());
  for (std::size_t i = 0; i < homes_.size(); ++i) placements[i].joints = homes_[i];
  return placements;
}

std::optional<Root> Search::clear_root(std::vector<sim::FingerPlacement> placements) const {
  sim::Scenario trial = task_.scenario;
  trial.initial = placements;
  Root root{std::move(placements), sim::initial_state(trial, runner_.checker()), 0.0};
  const sim::ClearanceReport c =
      runner_.checker().check(root.state.X_WO, root.state.q, sim::touching_mask(root.state));
  if (!(c.clearance > model_.clearance_threshold)) return std::nullopt;
  return root;
}

std::vector<Root> Search::initial_grasps() {
  State s;
  s.X_WO = task_.scenario.initial_pose;
  const std::size_t nf = model_.fingers.size();
  s.q.assign(nf, Joints{});
  s.contacts.assign(nf, Contact{});
  // Every finger parked at its clearest posture, each with the fingers before it parked.
  for (std::size_t i = 0; i < nf; ++i) s.q[i] = clearest_posture(s, i);
  homes_ = s.q;
  const double remaining = path_.goal;
  std::vector<std::vector<double>> cand(nf);
  for (std::size_t i = 0; i < nf; ++i) cand[i] = contact_candidates(s, static_cast<int>(i));
  look_from(s, remaining);
  std::vector<Root> roots = pair_roots(s, ranked_pairs(s, cand, remaining), remaining);
  // Grasps of more fingers: each pair's root with the other fingers put down too, one
  // after the other (in finger order), each at the candidate contact that leaves the
  // largest ε, clear of the contacts and bodies already there; after the pairs, so that
  // the search takes them when the pairs' search crowds (Search::advance: their extra cost).
  const std::size_t pairs = roots.size();
  for (std::size_t k = 0; k < pairs && nf > 2; ++k) {
    if (auto more = with_every_finger_down(roots[k], s, cand, remaining)) {
      more->extra_stages = tuning_.extra_root_cost;
      roots.push_back(*more);
    }
  }
  // Grasps of three fingers, the others parked: FC-3 sets where no pair holds (a low μ),
  // and, with four fingers or more, the triples between the pairs and every finger.
  if (nf > 2)
    for (Root& r : triple_grasps(s, cand, remaining)) roots.push_back(std::move(r));
  return roots;
}

std::vector<Search::PairGrasp> Search::ranked_pairs(const State& s,
                                                    const std::vector<std::vector<double>>& cand,
                                                    double remaining) {
  const std::size_t nf = model_.fingers.size();
  std::vector<PairGrasp> pairs;
  const double floor = task_.planner.min_epsilon;
  for (std::size_t a = 0; a < nf; ++a)
    for (std::size_t b = a + 1; b < nf; ++b)
      for (const double ua : cand[a])
        for (const double ub : cand[b]) {
          if ((point_at(ua) - point_at(ub)).norm() < model_.fingers[a].tip_radius +
                                                         model_.fingers[b].tip_radius +
                                                         model_.clearance_threshold)
            continue;
          const double eps = epsilon_of(std::array{ua, ub});
          if (eps <= 0.0 || eps < floor) continue;
          const bool preferred = eps >= std::max(tuning_.initial_pair_epsilon, floor);
          const double keep = preferred ? std::max(tuning_.initial_pair_epsilon, floor) : 0.0;
          // The redundancy resolution under which the pair rolls furthest (the first of
          // equals).
          std::optional<PairGrasp> best;
          for (const double w : tuning_.rolling_weights) {
            const FingerRoll& ra = roll_placed(s, static_cast<int>(a), ua, remaining, w);
            const FingerRoll& rb = roll_placed(s, static_cast<int>(b), ub, remaining, w);
            if (!ra.placement || !rb.placement) continue;
            const std::size_t steps = std::min(ra.u.size(), rb.u.size());
            std::size_t ok = 0;
            while (ok < steps) {
              const double e = epsilon_of(std::array{ra.u[ok], rb.u[ok]});
              if (e <= 0.0 || e < keep) break;
              ++ok;
            }
            const double reach =
                ok == 0 ? 0.0 : (ra.u.size() <= rb.u.size() ? ra : rb).alpha[ok - 1];
            if (!best || reach > best->reach)
              best = PairGrasp{preferred, reach, eps, a, b, ua, ub, w};
          }
          if (best) pairs.push_back(*best);
        }
  std::stable_sort(pairs.begin(), pairs.end(), [](const PairGrasp& x, const PairGrasp& y) {
    if (x.preferred != y.preferred) return x.preferred;
    if (x.reach != y.reach) return x.reach > y.reach;
    return x.eps > y.eps;
  });
  return pairs;
}

std::vector<Root> Search::pair_roots(const State& s, const std::vector<PairGrasp>& pairs,
                                     double remaining) {
  const double apart = 2.0 * kTwoPi / tuning_.contact_grid + 1e-9;
  std::vector<Root> roots;
  std::vector<const PairGrasp*> taken;
  for (const PairGrasp& p : pairs) {
    if (roots.size() >= static_cast<std::size_t>(tuning_.candidates)) break;
    const bool near = std::any_of(taken.begin(), taken.end(), [&](const PairGrasp* t) {
      return t->a == p.a && t->b == p.b && std::abs(std::remainder(t->ua - p.ua, kTwoPi)) < apart &&
             std::abs(std::remainder(t->ub - p.ub, kTwoPi)) < apart;
    });
    if (near) continue;
    // Both placed: clear of each other and of the parked fingers.
    std::vector<sim::FingerPlacement> placements = parked_placements();
    placements[p.a] = *roll_placed(s, static_cast<int>(p.a), p.ua, remaining, p.weight).placement;
    placements[p.b] = *roll_placed(s, static_cast<int>(p.b), p.ub, remaining, p.weight).placement;
    std::optional<Root> root = clear_root(std::move(placements));
    if (!root) continue;
    taken.push_back(&p);
    roots.push_back(std::move(*root));
  }
  return roots;
}

std::vector<Root> Search::triple_grasps(const State& s,
                                        const std::vector<std::vector<double>>& cand,
                                        double remaining) {
  const std::size_t nf = model_.fingers.size();
  const double floor = task_.planner.min_epsilon;
  const double preferred_eps = std::max(tuning_.initial_pair_epsilon, floor);
  const auto apart = [&](std::size_t i, double ui, std::size_t j, double uj) {
    return (point_at(ui) - point_at(uj)).norm() >=
           model_.fingers[i].tip_radius + model_.fingers[j].tip_radius + model_.clearance_threshold;
  };
  struct Triple {
    bool preferred;
    double reach, eps;
    std::array<std::size_t, 3> f;
    std::array<double, 3> u;
    double weight;
  };
  // Every triple of fingers on every tuning_.triple_stride-th candidate contact, by ε.
  std::vector<Triple> triples;
  const auto every = [&](std::size_t i) {
    std::vector<double> out;
    for (std::size_t k = 0; k < cand[i].size(); k += tuning_.triple_stride)
      out.push_back(cand[i][k]);
    return out;
  };
  for (std::size_t a = 0; a < nf; ++a)
    for (std::size_t b = a + 1; b < nf; ++b)
      for (std::size_t c = b + 1; c < nf; ++c)
        for (const double ua : every(a))
          for (const double ub : every(b)) {
            if (!apart(a, ua, b, ub)) continue;
            for (const double uc : every(c)) {
              if (!apart(a, ua, c, uc) || !apart(b, ub, c, uc)) continue;
              const double eps = epsilon_of(std::array{ua, ub, uc});
              if (eps <= 0.0 || eps < floor) continue;
              triples.push_back(
                  Triple{eps >= preferred_eps, 0.0, eps, {a, b, c}, {ua, ub, uc}, 0.0});
            }
          }
  std::stable_sort(triples.begin(), triples.end(),
                   [](const Triple& x, const Triple& y) { return x.eps > y.eps; });
  if (triples.size() > tuning_.triples_judged) triples.resize(tuning_.triples_judged);
  // Each judged as a pair is: its roll toward the goal, the least of its fingers' reaches
  // while its ε stays at least the preferred ε (above 0 for one that starts below it).
  for (Triple& t : triples) {
    const double keep = t.preferred ? preferred_eps : 0.0;
    for (const double w : tuning_.rolling_weights) {
      std::array<const FingerRoll*, 3> r{};
      bool placed = true;
      for (std::size_t k = 0; k < 3; ++k) {
        r[k] = &roll_placed(s, static_cast<int>(t.f[k]), t.u[k], remaining, w);
        placed = placed && r[k]->placement.has_value();
      }
      if (!placed) continue;
      const FingerRoll* shortest = *std::min_element(
          r.begin(), r.end(),
          [](const FingerRoll* x, const FingerRoll* y) { return x->u.size() < y->u.size(); });
      std::size_t ok = 0;
      while (ok < shortest->u.size() && [&] {
        const double e = epsilon_of(std::array{r[0]->u[ok], r[1]->u[ok], r[2]->u[ok]});
        return e > 0.0 && e >= keep;
      }())
        ++ok;
      const double reach = ok == 0 ? 0.0 : shortest->alpha[ok - 1];
      if (reach > t.reach) {
        t.reach = reach;
        t.weight = w;
      }
    }
  }
  std::stable_sort(triples.begin(), triples.end(), [](const Triple& x, const Triple& y) {
    if (x.preferred != y.preferred) return x.preferred;
    if (x.reach != y.reach) return x.reach > y.reach;
    return x.eps > y.eps;
  });
  std::vector<Root> roots;
  for (const Triple& t : triples) {
    if (roots.size() >= static_cast<std::size_t>(tuning_.candidates) || t.reach <= 0.0) break;
    std::vector<sim::FingerPlacement> placements = parked_placements();
    for (std::size_t k = 0; k < 3; ++k)
      placements[t.f[k]] =
          *roll_placed(s, static_cast<int>(t.f[k]), t.u[k], remaining, t.weight).placement;
    std::optional<Root> root = clear_root(std::move(placements));
    if (!root) continue;
    roots.push_back(std::move(*root));
  }
  return roots;
}

std::optional<Root> Search::with_every_finger_down(const Root& pair, const State& parked,
                                                   const std::vector<std::vector<double>>& cand,
                                                   double remaining) {
  const std::size_t nf = model_.fingers.size();
  Root root = pair;
  for (std::size_t i = 0; i < nf; ++i) {
    if (root.state.contacts[i].touching) continue;
    std::vector<double> u;
    for (std::size_t j = 0; j < nf; ++j)
      if (root.state.contacts[j].touching) u.push_back(root.state.contacts[j].u);
    std::optional<Root> best;
    double best_eps = 0.0;
    for (const double ui : cand[i]) {
      bool apart = true;
      for (std::size_t j = 0; j < nf && apart; ++j)
        if (root.state.contacts[j].touching)
          apart = (point_at(ui) - point_at(root.state.contacts[j].u)).norm() >=
                  model_.fingers[i].tip_radius + model_.fingers[j].tip_radius +
                      model_.clearance_threshold;
      if (!apart) continue;
      std::vector<double> with = u;
      with.push_back(ui);
      const double eps = epsilon_of(with);
      if (eps <= best_eps) continue;
      const FingerRoll& r = roll_placed(parked, static_cast<int>(i), ui, remaining, 0.0);
      if (!r.placement) continue;
      Root trial_root = root;
      trial_root.placements[i] = *r.placement;
      sim::Scenario trial = task_.scenario;
      trial.initial = trial_root.placements;
      trial_root.state = sim::initial_state(trial, runner_.checker());
      if (!(runner_.checker()
                .check(trial_root.state.X_WO, trial_root.state.q,
                       sim::touching_mask(trial_root.state))
                .clearance > model_.clearance_threshold))
        continue;
      best = std::move(trial_root);
      best_eps = eps;
    }
    if (!best) return std::nullopt;
    root = std::move(*best);
  }
  return root;
}

}  // namespace fingergait::plan::internal
