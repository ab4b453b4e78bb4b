// Contacts, re-grasps and the expansion of a node of search.h.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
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

std::size_t Search::ContactsHash::operator()(std::span<const double> u) const {
  std::size_t h = u.size();
  for (const double x : u) h = h * 1000003u ^ std::hash<double>{}(x);
  return h;
}

double Search::epsilon_of(std::span<const double> u, double cap) const {
  if (u.size() < 2) return 0.0;
  // The same contacts recur (grid contacts, the same grasp met from many nodes): ε depends
  // on them alone, so each set is computed once (again only for a larger cap).
  // epsilon_afresh's value e is ε exactly where e < cap, else ε ≥ cap = e.
  const auto it = epsilon_memo_.find(u);
  if (it != epsilon_memo_.end()) {
    const KnownEpsilon& known = it->second;
    if (known.exact) return std::min(known.value, cap);
    if (cap <= known.value) return cap;
  }
  const double eps = epsilon_afresh(u, cap);
  const KnownEpsilon now{eps, eps < cap || !std::isfinite(cap)};
  if (it != epsilon_memo_.end())
    it->second = now;
  else
    epsilon_memo_.emplace(std::vector<double>(u.begin(), u.end()), now);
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

bool Search::tip_clear(std::span<const std::optional<double>> u, int f, double u_f) const {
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

bool Search::slide_clear(std::span<const std::optional<double>> u, int f, double u0,
                         double u1) const {
  const double d = std::remainder(u1 - u0, kTwoPi);
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(d) / tuning_.slide_arc_step)));
  for (int k = 0; k <= steps; ++k)
    if (!tip_clear(u, f, u0 + d * k / steps)) return false;
  return true;
}

std::string Search::words_of(std::span<const RegraspStep> steps) {
  std::string words;
  for (const RegraspStep& st : steps) {
    const char* word = "park";
    switch (st.kind) {
      case RegraspStep::Kind::park:
        break;
      case RegraspStep::Kind::slide:
        word = "slide";
        break;
      case RegraspStep::Kind::move:
        word = "move";
        break;
      case RegraspStep::Kind::place:
        word = "place";
        break;
    }
    words += (words.empty() ? "" : ", ") + std::string(word) + " " + std::to_string(st.finger + 1);
  }
  return words;
}

Regrasp Search::regrasp_of(std::span<const RegraspStep> steps, double margin) const {
  Regrasp r;
  for (const RegraspStep& st : steps) {
    switch (st.kind) {
      case RegraspStep::Kind::park:
        r.moves.push_back(gait_to(st.finger, std::nullopt));
        break;
      case RegraspStep::Kind::slide:
        r.moves.push_back(slide_to(st.finger, st.u));
        break;
      case RegraspStep::Kind::move:
      case RegraspStep::Kind::place:
        r.moves.push_back(gait_to(st.finger, st.u));
        break;
    }
  }
  r.words = words_of(steps);
  r.margin = margin;
  return r;
}

namespace {

// The partial re-grasps of one level of Search::regrasps, flat, since a level holds
// thousands: partial k's contacts (nullopt: in the air) and flags are its nf entries from
// k · nf of `u` and `flags`, its steps the `depth` entries from k · depth of `steps`.
struct Partials {
  static constexpr std::uint8_t kMoved = 1, kHelper = 2;  // a helper: put down from the air
  std::size_t nf = 0, depth = 0;
  std::vector<std::optional<double>> u;
  std::vector<std::uint8_t> flags;
  std::vector<RegraspStep> steps;
  std::vector<int> last;       // the finger of the last move (−1: none yet)
  std::vector<double> margin;  // the least ε of the grasps that held while a finger moved
  // Whether its own grasp is known to have ε ≥ its margin. A grasp that adds contacts to one
  // that holds has an ε no smaller (the hull of more wrenches holds the hull of fewer): after a
  // finger is moved or parked, the grasp holds the holders' contacts, whose ε is at least the
  // margin; after one is put down, the grasp before it if that was known to.
  std::vector<std::uint8_t> keeps;

  std::size_t size() const { return margin.size(); }
  std::span<const std::optional<double>> u_of(std::size_t k) const {
    return {u.data() + k * nf, nf};
  }
  std::span<const std::uint8_t> flags_of(std::size_t k) const {
    return {flags.data() + k * nf, nf};
  }
  std::span<const RegraspStep> steps_of(std::size_t k) const {
    return {steps.data() + k * depth, depth};
  }
  // Partial k of `from` (one step shorter) with finger f moved to `to` by `kind`, while the
  // others held with ε `hold` (capped at from's margin; +∞ for a finger put down).
  void extend(const Partials& from, std::size_t k, int f, std::optional<double> to,
              RegraspStep::Kind kind, double hold) {
    keeps.push_back(kind == RegraspStep::Kind::place ? from.keeps[k] : 1);
    const auto fi = static_cast<std::size_t>(f);
    const std::size_t at = u.size();
    const std::span<const std::optional<double>> pu = from.u_of(k);
    const std::span<const std::uint8_t> pf = from.flags_of(k);
    u.insert(u.end(), pu.begin(), pu.end());
    flags.insert(flags.end(), pf.begin(), pf.end());
    const bool helper = !pu[fi] && to && !(pf[fi] & kMoved);
    u[at + fi] = to;
    flags[at + fi] = helper ? kMoved | kHelper : kMoved;
    const std::span<const RegraspStep> ps = from.steps_of(k);
    steps.insert(steps.end(), ps.begin(), ps.end());
    steps.push_back(RegraspStep{kind, f, to.value_or(0.0)});
    last.push_back(f);
    margin.push_back(std::min(from.margin[k], hold));
  }
  // The first `keep` of this level by margin, the larger first (ties in order).
  Partials best(std::size_t keep) const {
    std::vector<std::size_t> order(size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return margin[a] > margin[b]; });
    if (order.size() > keep) order.resize(keep);
    Partials out;
    out.nf = nf;
    out.depth = depth;
    for (const std::size_t k : order) {
      const auto pu = u_of(k);
      const auto pf = flags_of(k);
      const auto ps = steps_of(k);
      out.u.insert(out.u.end(), pu.begin(), pu.end());
      out.flags.insert(out.flags.end(), pf.begin(), pf.end());
      out.steps.insert(out.steps.end(), ps.begin(), ps.end());
      out.last.push_back(last[k]);
      out.margin.push_back(margin[k]);
      out.keeps.push_back(keeps[k]);
    }
    return out;
  }
};

}  // namespace

RegraspOptions Search::regrasps(const Node& n) const {
  const State& s = n.state;
  const std::size_t nf = s.contacts.size();
  std::vector<std::vector<double>> cand(nf);
  for (std::size_t i = 0; i < nf; ++i) cand[i] = contact_candidates(s, static_cast<int>(i));
  std::vector<double> us;
  us.reserve(nf);
  // ε of the contacts of u but `without`'s, capped at `cap`: a partial's margin, which is at
  // least the target, so that min(margin, ε) and whether ε ≥ target come out as uncapped.
  const auto eps = [&](std::span<const std::optional<double>> u, int without, double cap) {
    us.clear();
    for (std::size_t i = 0; i < u.size(); ++i)
      if (u[i] && static_cast<int>(i) != without) us.push_back(*u[i]);
    return epsilon_of(us, cap);
  };
  // The grasp as it stands: the one partial of depth 0.
  Partials level;
  level.nf = nf;
  for (const Contact& c : s.contacts)
    level.u.push_back(c.touching ? std::optional<double>(c.u) : std::nullopt);
  level.flags.assign(nf, 0);
  level.last.push_back(-1);
  level.margin.push_back(kInf);
  level.keeps.push_back(0);

  RegraspOptions out;
  // Every finger may move once (and a helper go down and up again): a hand of n fingers may
  // need n gaits to pass from one grasp to another.
  const int max_gaits = std::max(tuning_.max_gaits, static_cast<int>(nf));
  for (int depth = 0; depth < max_gaits && level.size() > 0; ++depth) {
    Partials next;
    next.nf = nf;
    next.depth = level.depth + 1;
    for (std::size_t k = 0; k < level.size(); ++k) {
      const std::span<const std::optional<double>> pu = level.u_of(k);
      const std::span<const std::uint8_t> pf = level.flags_of(k);
      for (std::size_t fi = 0; fi < nf; ++fi) {
        // A finger acts once, except that a helper put down in this re-grasp may be
        // lifted and parked again (the paper's gait stages).
        const bool moved = (pf[fi] & Partials::kMoved) != 0;
        const bool helper = moved && (pf[fi] & Partials::kHelper) != 0;
        if (moved && !helper) continue;
        // Parking a helper straight after putting it down would undo it.
        if (helper && level.last[k] == static_cast<int>(fi)) continue;
        const int f = static_cast<int>(fi);
        const bool down = pu[fi].has_value();
        // Lifting f leaves the others to hold alone.
        const double hold = down ? eps(pu, f, level.margin[k]) : kInf;
        if (down && (hold < target_ || hold <= 0.0)) continue;
        if (down) next.extend(level, k, f, std::nullopt, RegraspStep::Kind::park, hold);
        if (helper) continue;
        for (const double u : cand[fi]) {
          if (!tip_clear(pu, f, u)) continue;
          if (down && task_.planner.allow_slide && slide_clear(pu, f, *pu[fi], u))
            next.extend(level, k, f, u, RegraspStep::Kind::slide, hold);
          next.extend(level, k, f, u, down ? RegraspStep::Kind::move : RegraspStep::Kind::place,
                      hold);
        }
      }
    }
    // The complete ones: force-closure at the end with ε ≥ target (min(ε, margin) = margin
    // where the grasp is known to keep its margin).
    for (std::size_t k = 0; k < next.size(); ++k) {
      const double end = next.keeps[k] ? next.margin[k] : eps(next.u_of(k), -1, next.margin[k]);
      if (end >= next.margin[k]) next.keeps[k] = 1;
      if (end < target_ || end <= 0.0) continue;
      out.add(next.steps_of(k), std::min(next.margin[k], end));
    }
    level = next.best(tuning_.kept_per_level);
  }
  std::stable_sort(out.list.begin(), out.list.end(),
                   [](const RegraspOptions::Option& a, const RegraspOptions::Option& b) {
                     return a.margin > b.margin;
                   });
  return out;
}

void Search::expand(const std::shared_ptr<const Node>& n, std::string& blocked, const Push& push) {
  const double remaining = path_.goal - n->progress;
  look_from(n->state, remaining);
  RegraspOptions options = regrasps(*n);
  if (options.size() == 0)
    blocked = "no re-grasp keeps ε ≥ " + format_double(target_) + " at " +
              format_double(n->rotation / kDeg) + "°" + translation_words(*n);
  // At the root also the roll straight away: no steps, first.
  if (n->phases.empty()) options.list.insert(options.list.begin(), RegraspOptions::Option{});
  const std::size_t count = options.size();
  // The look-ahead of every option in two parts: the rolls it combines, which bound its
  // reach, for all; then the reach itself (force closure along the rolls, the dear part) in
  // order of the bound, until no option left unmeasured could be among those kept.
  std::vector<std::optional<LookAhead>> rolls(count);
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < count; ++k) {
    if (check_stop()) return;
    rolls[k] = look_ahead_rolls(n->state, options.steps_of(k), 0.0, remaining);
    if (rolls[k] && rolls[k]->bound > 0.0) order.push_back(k);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return rolls[a]->bound > rolls[b]->bound; });
  std::vector<double> score(count, 0.0);  // the look-ahead's reach (rad)
  std::vector<std::size_t> scored;        // the options measured with a reach > 0
  // By the look-ahead's reach; ties to the larger margin (the options come by margin).
  const auto by_reach = [&](std::size_t a, std::size_t b) {
    return score[a] != score[b] ? score[a] > score[b] : a < b;
  };
  // The kept ones (at most two of a kind) among the options in `ranked`, in its order.
  std::map<std::size_t, std::string> words;
  const auto kept_of = [&](const std::vector<std::size_t>& ranked) {
    std::vector<std::size_t> kept;
    std::map<std::string, int> per_kind;
    for (const std::size_t k : ranked) {
      if (static_cast<int>(kept.size()) >= tuning_.candidates) break;
      auto [it, fresh] = words.try_emplace(k);
      if (fresh) it->second = words_of(options.steps_of(k));
      if (++per_kind[it->second] <= 2) kept.push_back(k);
    }
    return kept;
  };
  std::size_t next_check = static_cast<std::size_t>(tuning_.candidates);
  for (std::size_t j = 0; j < order.size(); ++j) {
    if (check_stop()) return;
    const std::size_t k = order[j];
    score[k] = look_ahead_reach(*rolls[k]);
    if (score[k] > 0.0) scored.push_back(k);
    if (j + 1 == order.size() || j + 1 < next_check) continue;
    next_check += next_check / 2;
    // Every option not measured reaches at most `rest`, and one that reaches it comes after
    // order[j + 1] (the order is by bound, then by index): the options measured ahead of
    // them all are the first of the whole ranking, and if the kept ones among them are all
    // that is kept, the rest is moot.
    const double rest = rolls[order[j + 1]]->bound;
    std::vector<std::size_t> above;
    for (const std::size_t i : scored)
      if (score[i] > rest || (score[i] == rest && i < order[j + 1])) above.push_back(i);
    std::sort(above.begin(), above.end(), by_reach);
    if (static_cast<int>(kept_of(above).size()) >= tuning_.candidates) break;
  }
  std::sort(scored.begin(), scored.end(), by_reach);
  for (const std::size_t k : kept_of(scored)) {
    // Made into its phases, each gait's target the posture its look-ahead chose.
    Regrasp r = regrasp_of(options.steps_of(k), options.list[k].margin);
    for (Phase& move : r.moves)
      if (auto* g = std::get_if<GaitPhase>(&move); g && g->target.u)
        g->target = *roll_placed(n->state, g->finger, *g->target.u, remaining, 0.0).placement;
    const double f = static_cast<double>(n->stages.size()) + (r.moves.empty() ? 1.0 : 2.0) +
                     stages_left(std::abs(remaining) - score[k]);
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

}  // namespace fingergait::plan::internal
