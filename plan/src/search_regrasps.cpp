// Contacts, re-grasps and initial grasps of search.h.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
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

std::size_t Search::ContactsHash::operator()(std::span<const double> u) const {
  std::size_t h = u.size();
  for (const double x : u) h = h * 1000003u ^ std::hash<double>{}(x);
  return h;
}

double Search::epsilon_of(std::span<const double> u) const {
  if (u.size() < 2) return 0.0;
  // The same contacts recur (grid contacts, the same grasp met from many nodes): ε depends
  // on them alone, so each set is computed once.
  if (const auto it = epsilon_memo_.find(u); it != epsilon_memo_.end()) return it->second;
  const double eps = epsilon_afresh(u);
  epsilon_memo_.emplace(std::vector<double>(u.begin(), u.end()), eps);
  return eps;
}

double Search::epsilon_afresh(std::span<const double> u, double cap) const {
  if (u.size() < 2) return 0.0;
  // The grasp map (core/wrench.h: grasp_map) from the memoised edge wrenches.
  std::vector<Wrench> w;
  w.reserve(2 * u.size());
  for (const double x : u) {
    const EdgeWrenches& e = wrenches_at(x);
    w.push_back(e.plus);
    w.push_back(e.minus);
  }
  if (!force_closure(w)) return 0.0;
  return std::isfinite(cap) ? epsilon_l1_capped(w, model_.curve->max_radius(), cap)
                            : epsilon_l1_of_force_closure(w, model_.curve->max_radius());
}

const Vec2& Search::point_at(double u) const {
  auto it = point_memo_.find(u);
  if (it == point_memo_.end()) it = point_memo_.emplace(u, model_.curve->point(u)).first;
  return it->second;
}

const EdgeWrenches& Search::wrenches_at(double u) const {
  auto it = wrench_memo_.find(u);
  if (it == wrench_memo_.end())
    it = wrench_memo_.emplace(u, edge_wrenches(*model_.curve, u, model_.mu)).first;
  return it->second;
}

bool Search::reaches(const Pose2& X_WO, int f, double u) const {
  sim::FingerPlacement p;
  p.choose_phi3 = true;
  p.choose_elbow = true;
  p.u = u;
  return !sim::reachable_postures(model_, f, X_WO, u, p,
                                  sim::Approach{tuning_.lift, tuning_.gait_samples}, 1)
              .empty();
}

std::vector<double> Search::reachable_contacts(const State& s, int f) const {
  std::vector<double> out;
  for (int k = 0; k < tuning_.contact_grid; ++k) {
    const double u = kTwoPi * k / tuning_.contact_grid;
    if (reaches(s.X_WO, f, u)) out.push_back(u);
  }
  return out;
}

bool Search::tip_clear(const std::vector<std::optional<double>>& u, int f, double u_f) const {
  const double r = model_.fingers[static_cast<std::size_t>(f)].tip_radius;
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (static_cast<int>(i) == f || !u[i]) continue;
    if ((point_at(u_f) - point_at(*u[i])).norm() <
        r + model_.fingers[i].tip_radius + model_.clearance_threshold)
      return false;
  }
  return true;
}

std::vector<double> Search::contact_candidates(const State& s, int f) const {
  std::vector<std::optional<double>> at;
  for (const Contact& c : s.contacts)
    at.push_back(c.touching ? std::optional<double>(c.u) : std::nullopt);
  std::vector<double> out;
  for (int k = 0; k < tuning_.contact_grid; ++k) {
    const double u = kTwoPi * k / tuning_.contact_grid;
    if (tip_clear(at, f, u) && reaches(s.X_WO, f, u)) out.push_back(u);
  }
  return out;
}

GaitPhase Search::gait_to(int finger, std::optional<double> u) const {
  GaitPhase g;
  g.finger = finger;
  if (u) {
    g.target.u = *u;
    g.target.choose_phi3 = true;
    g.target.choose_elbow = true;
    g.settle = task_.planner.settle;
  } else {
    g.target.joints = homes_[static_cast<std::size_t>(finger)];
  }
  g.duration = tuning_.gait_duration;
  g.lift = tuning_.lift;
  g.samples = tuning_.gait_samples;
  g.seed = task_.planner.seed;
  return g;
}

SlidePhase Search::slide_to(int finger, double u) const {
  SlidePhase sl;
  sl.finger = finger;
  sl.u = u;
  sl.motion.duration = tuning_.slide_duration;
  sl.mu_kinetic = model_.mu;
  return sl;
}

bool Search::slide_clear(const std::vector<std::optional<double>>& u, int f, double u0,
                         double u1) const {
  const double d = std::remainder(u1 - u0, kTwoPi);
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(d) / tuning_.slide_arc_step)));
  for (int k = 0; k <= steps; ++k)
    if (!tip_clear(u, f, u0 + d * k / steps)) return false;
  return true;
}

Regrasp Search::regrasp_of(std::span<const RegraspStep> steps, double margin) const {
  Regrasp r;
  for (const RegraspStep& st : steps) {
    const char* word = "park";
    switch (st.kind) {
      case RegraspStep::Kind::park:
        r.moves.push_back(gait_to(st.finger, std::nullopt));
        break;
      case RegraspStep::Kind::slide:
        r.moves.push_back(slide_to(st.finger, st.u));
        word = "slide";
        break;
      case RegraspStep::Kind::move:
      case RegraspStep::Kind::place:
        r.moves.push_back(gait_to(st.finger, st.u));
        word = st.kind == RegraspStep::Kind::move ? "move" : "place";
        break;
    }
    r.words +=
        (r.words.empty() ? "" : ", ") + std::string(word) + " " + std::to_string(st.finger + 1);
  }
  r.margin = margin;
  return r;
}

std::vector<Regrasp> Search::regrasps(const Node& n) const {
  const State& s = n.state;
  const std::size_t nf = s.contacts.size();
  std::vector<std::vector<double>> cand(nf);
  for (std::size_t i = 0; i < nf; ++i) cand[i] = contact_candidates(s, static_cast<int>(i));
  // A grasp under construction: each finger's contact (nullopt: in the air).
  struct Partial {
    std::vector<std::optional<double>> u;
    std::vector<RegraspStep> steps;
    int last = -1;  // the finger of the last move
    std::vector<bool> moved;
    std::vector<bool> helper;  // put down in this re-grasp from the air
    double margin = kInf;
  };
  std::vector<double> us;
  us.reserve(nf);
  const auto eps = [&](const std::vector<std::optional<double>>& u, int without) {
    us.clear();
    for (std::size_t i = 0; i < u.size(); ++i)
      if (u[i] && static_cast<int>(i) != without) us.push_back(*u[i]);
    return epsilon_of(us);
  };
  Partial root;
  for (const Contact& c : s.contacts)
    root.u.push_back(c.touching ? std::optional<double>(c.u) : std::nullopt);
  root.moved.assign(nf, false);
  root.helper.assign(nf, false);

  std::vector<Regrasp> out;
  std::vector<Partial> level{root};
  // Every finger may move once (and a helper go down and up again): a hand of n fingers may
  // need n gaits to pass from one grasp to another.
  const int max_gaits = std::max(tuning_.max_gaits, static_cast<int>(nf));
  for (int depth = 0; depth < max_gaits && !level.empty(); ++depth) {
    std::vector<Partial> next;
    for (const Partial& p : level) {
      for (std::size_t fi = 0; fi < nf; ++fi) {
        // A finger acts once, except that a helper put down in this re-grasp may be
        // lifted and parked again (the paper's gait stages).
        const bool helper = p.moved[fi] && p.helper[fi];
        if (p.moved[fi] && !helper) continue;
        // Parking a helper straight after putting it down would undo it.
        if (helper && p.last == static_cast<int>(fi)) continue;
        const int f = static_cast<int>(fi);
        const bool down = p.u[fi].has_value();
        // Lifting f leaves the others to hold alone.
        const double hold = down ? eps(p.u, f) : kInf;
        if (down && (hold < target_ || hold <= 0.0)) continue;
        const auto extend = [&](std::optional<double> to, RegraspStep::Kind kind) {
          Partial q = p;
          q.u[fi] = to;
          q.helper[fi] = !down && to.has_value() && !p.moved[fi];
          q.moved[fi] = true;
          q.steps.push_back(RegraspStep{kind, f, to.value_or(0.0)});
          q.last = f;
          q.margin = std::min(p.margin, hold);
          next.push_back(std::move(q));
        };
        if (down) extend(std::nullopt, RegraspStep::Kind::park);
        if (helper) continue;
        for (const double u : cand[fi]) {
          if (!tip_clear(p.u, f, u)) continue;
          if (down && task_.planner.allow_slide && slide_clear(p.u, f, *p.u[fi], u))
            extend(u, RegraspStep::Kind::slide);
          extend(u, down ? RegraspStep::Kind::move : RegraspStep::Kind::place);
        }
      }
    }
    // The complete ones: force-closure at the end with ε ≥ target.
    for (const Partial& q : next) {
      const double end = eps(q.u, -1);
      if (end < target_ || end <= 0.0) continue;
      out.push_back(regrasp_of(q.steps, std::min(q.margin, end)));
    }
    std::stable_sort(next.begin(), next.end(),
                     [](const Partial& a, const Partial& b) { return a.margin > b.margin; });
    if (next.size() > tuning_.kept_per_level) next.resize(tuning_.kept_per_level);
    level = std::move(next);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Regrasp& a, const Regrasp& b) { return a.margin > b.margin; });
  return out;
}

void Search::expand(const std::shared_ptr<const Node>& n, std::string& blocked, const Push& push) {
  const double remaining = path_.goal - n->progress;
  forget_look_ahead();
  std::vector<Regrasp> options = regrasps(*n);
  if (options.empty())
    blocked = "no re-grasp keeps ε ≥ " + format_double(target_) + " at " +
              format_double(n->rotation / kDeg) + "°" + translation_words(*n);
  if (n->phases.empty()) options.insert(options.begin(), Regrasp{});
  // The look-ahead of every option in two parts: the rolls it combines, which bound its
  // reach, for all; then the reach itself (force closure along the rolls, the dear part) in
  // order of the bound, until no option left unmeasured could be among those kept.
  std::vector<std::optional<LookAhead>> rolls(options.size());
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < options.size(); ++k) {
    if (check_stop()) return;
    rolls[k] = look_ahead_rolls(n->state, options[k], remaining);
    if (rolls[k] && rolls[k]->bound > 0.0) order.push_back(k);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return rolls[a]->bound > rolls[b]->bound; });
  std::vector<std::size_t> scored;  // the options measured with a reach > 0
  // By the look-ahead's reach; ties to the larger margin (the options come by margin).
  const auto by_reach = [&](std::size_t a, std::size_t b) {
    return options[a].score != options[b].score ? options[a].score > options[b].score : a < b;
  };
  // The kept ones (at most two of a kind) among the options in `ranked`, in its order.
  const auto kept_of = [&](const std::vector<std::size_t>& ranked) {
    std::vector<std::size_t> kept;
    std::map<std::string, int> per_kind;
    for (const std::size_t k : ranked) {
      if (static_cast<int>(kept.size()) >= tuning_.candidates) break;
      if (++per_kind[options[k].words] <= 2) kept.push_back(k);
    }
    return kept;
  };
  std::size_t next_check = static_cast<std::size_t>(tuning_.candidates);
  for (std::size_t j = 0; j < order.size(); ++j) {
    if (check_stop()) return;
    Regrasp& r = options[order[j]];
    r.score = look_ahead_reach(*rolls[order[j]]);
    if (r.score > 0.0) scored.push_back(order[j]);
    if (j + 1 == order.size() || j + 1 < next_check) continue;
    next_check += next_check / 2;
    // Every option not measured reaches at most `rest`, and one that reaches it comes after
    // order[j + 1] (the order is by bound, then by index): the options measured ahead of
    // them all are the first of the whole ranking, and if the kept ones among them are all
    // that is kept, the rest is moot.
    const double rest = rolls[order[j + 1]]->bound;
    std::vector<std::size_t> above;
    for (const std::size_t k : scored)
      if (options[k].score > rest || (options[k].score == rest && k < order[j + 1]))
        above.push_back(k);
    std::sort(above.begin(), above.end(), by_reach);
    if (static_cast<int>(kept_of(above).size()) >= tuning_.candidates) break;
  }
  std::sort(scored.begin(), scored.end(), by_reach);
  for (const std::size_t k : kept_of(scored)) {
    Regrasp& r = options[k];
    const double f = static_cast<double>(n->stages.size()) + (r.moves.empty() ? 1.0 : 2.0) +
                     stages_left(std::abs(remaining) - r.score);
    const double margin = r.moves.empty() ? n->min_epsilon : std::min(n->min_epsilon, r.margin);
    push(Entry{f, margin, 0, 0, n, RegraspThenRoll{std::move(r)}});
  }
}

std::optional<Node> Search::regrasp(const Node& n, const Regrasp& r, std::string& blocked) {
  if (r.moves.empty()) return n;
  const int index = static_cast<int>(n.phases.size());
  Simulated g = simulate(n.state, r.moves, index);
  if (g.failure) {
    blocked = std::string(g.failure->what());
    return std::nullopt;
  }
  // A slide must reach its end, and its rows must be usable as a roll's: the holders
  // force-closure with ε ≥ target, no elbow near straight.
  for (const sim::PhaseRecord& ph : g.trajectory.phases)
    if (ph.kind == sim::PhaseKind::slide &&
        (!ph.stopped_by || ph.stopped_by->kind != sim::EventKind::end)) {
      blocked = "slide of finger " + std::to_string(ph.finger + 1) + " stopped by " +
                sim::stopped_by_text(ph);
      return std::nullopt;
    }
  for (const sim::TrajectoryRow& row : g.trajectory.rows)
    if (row.kind == sim::PhaseKind::slide && !usable(row)) return std::nullopt;
  Node c = n;
  const auto [eps, clear] = margins(g.trajectory);
  if (eps < target_ || !holds(g.trajectory)) return std::nullopt;
  c.phases.insert(c.phases.end(), r.moves.begin(), r.moves.end());
  c.state = g.state;
  c.min_epsilon = std::min(c.min_epsilon, eps);
  c.min_clearance = std::min(c.min_clearance, clear);
  StageRecord stage;
  stage.kind = "regrasp";
  stage.first_phase = index;
  stage.last_phase = index + static_cast<int>(r.moves.size()) - 1;
  stage.ended_by = r.words;
  stage.modes = modes_of(model_, g.state);
  stage.min_epsilon = eps;
  stage.min_clearance = clear;
  count(c, stage);
  c.stages.push_back(stage);
  mark(c);
  return c;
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
  forget_look_ahead();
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
