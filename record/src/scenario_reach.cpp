// The scenario loader's pre-flight checks (scenario_loader.h): every contact within its
// finger's reach where the rolls before it take the object, and no interference in the
// initial state.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/placement.h"
#include "fingergait/sim/rolling.h"
#include "fingergait/sim/simulator.h"
#include "scenario_loader.h"

namespace fingergait::record::internal {

using namespace fingergait::sim;  // the pre-flight asks sim: reach, motion, interference

namespace {

// "joint J at X°, outside its limits [lo°, hi°]" for the first joint of q outside its
// finger's limits (hand.h), "" when every joint is within them.
std::string outside_limits_words(const FingerModel& finger, const std::array<double, 3>& q) {
  const int j = joint_outside_limits(finger, q);
  return j < 0 ? "" : joint_outside_words(finger, q, static_cast<std::size_t>(j));
}

// The walk of the pre-flight through the phases: what is known of the object and the fingers
// before simulating where each phase starts. Each kind of phase has its step; a step returns
// false where the rest is the simulator's to know (after a roll or slide with until: event).
struct ReachWalk {
  const Loader& loader;
  const Scenario& s;
  const std::vector<Field>& phases;
  std::size_t k = 0;  // the phase walked
  Pose2 X_WO;
  // The contacts known before simulating: the initial ones and those gaits put down, until
  // a roll or a slide moves them.
  std::vector<std::optional<double>> known;
  // Which fingers touch: rolls and slides keep it, gaits set it.
  std::vector<bool> touching;

  // The object's pose where a roll or a slide with until: end leaves it (it completes its
  // motion or fails the run).
  bool moved_by(const RollPhase& m) {
    if (m.until == RollPhase::Until::event) return false;
    const ObjectMotion motion{X_WO, 0.0, m.duration, m.rotation, m.center, m.translation};
    X_WO = motion.pose(m.duration);
    std::fill(known.begin(), known.end(), std::nullopt);
    return true;
  }

  bool step(const RollPhase& roll) { return moved_by(roll); }

  // The slider touches, two holders at least touch besides it, and its end contact is
  // within reach where the slide leaves the object.
  bool step(const SlidePhase& slide) {
    const Field where = entry(phases[k], "slide");
    const auto f = static_cast<std::size_t>(slide.finger);
    if (!touching[f]) {
      loader.fail(entry(where, "finger"),
                  "finger " + std::to_string(f + 1) + " is not in contact where the slide starts");
    }
    const auto holders = std::count(touching.begin(), touching.end(), true) - 1;
    if (holders < 2) {
      loader.fail(entry(where, "finger"),
                  "needs at least two other fingers in contact to hold the object while finger " +
                      std::to_string(f + 1) + " slides, has " + std::to_string(holders));
    }
    if (!moved_by(slide.motion)) return false;
    FingerPlacement any;
    any.u = slide.u;
    any.choose_phi3 = true;
    any.choose_elbow = true;
    if (reachable_postures(s.model, slide.finger, X_WO, slide.u, any, Approach{0.0, 1}, 1)
            .empty()) {
      loader.fail(entry(where, "u"),
                  "finger " + std::to_string(f + 1) +
                      " cannot reach the contact at u = " + format_double(slide.u) +
                      " where the slide ends (inverse kinematics has no solution)");
    }
    return true;
  }

  // The target within reach with its approach, and not on a contact known to be another
  // finger's.
  bool step(const GaitPhase& gait) {
    const auto f = static_cast<std::size_t>(gait.finger);
    const Field where = entry(phases[k], "gait");
    const FingerModel& finger = s.model.fingers[f];
    if (gait.target.joints)
      if (const std::string why = outside_limits_words(finger, *gait.target.joints); !why.empty())
        loader.fail(entry(where, "joints_deg"), "the parking posture puts " + why);
    for (const auto& q : gait.via_joints)
      if (const std::string why = outside_limits_words(finger, q); !why.empty())
        loader.fail(entry(where, "via_joints_deg"), "a via posture puts " + why);
    known[f] = gait.target.u;
    touching[f] = gait.target.u.has_value();
    if (!gait.target.u) return true;
    for (std::size_t i = 0; i < known.size(); ++i) {
      if (i == f || !known[i]) continue;
      const double d = std::abs(wrap_parameter(*gait.target.u) - wrap_parameter(*known[i]));
      if (std::min(d, kTwoPi - d) < kCoincidentU) {
        loader.fail(entry(entry(phases[k], "gait"), "u"),
                    "coincides with the contact of finger " + std::to_string(i + 1) +
                        " (u = " + format_double(*known[i]) + ")");
      }
    }
    if (!reachable_postures(s.model, gait.finger, X_WO, *gait.target.u, gait.target,
                            Approach{gait.lift, gait.samples}, 1)
             .empty())
      return true;
    loader.fail(
        Field{phases[k].node, phases[k].line, phases[k].path + ".gait"},
        unreachable_target_message(gait.finger, *gait.target.u, gait.target, gait.lift, X_WO));
  }
};

}  // namespace

// Pre-flight: every initial contact and every gait's target contact within its finger's
// reach (placement.h: a posture the placement allows reaches the contact, and for a gait
// its whole approach), and no gait's target on a contact known to be held by another
// finger. The object's motion is prescribed (RollPhase), so its pose where each gait
// starts is known before simulating: the initial pose carried through the rolls before
// it (a roll with until: end completes its motion or fails the run). After a roll that
// ends at its first event (until: event) the pose is not known before simulating, and the
// gaits after it are left to the simulator.
void check_reach(const Loader& loader, const Scenario& s,
                 const std::vector<std::optional<Field>>& initial_u,
                 const std::vector<Field>& phases) {
  for (std::size_t i = 0; i < s.initial.size(); ++i) {
    const FingerPlacement& p = s.initial[i];
    if (!p.u || !reachable_postures(s.model, static_cast<int>(i), s.initial_pose, *p.u, p,
                                    Approach{0.0, 1}, 1)
                     .empty())
      continue;
    // Which of the joint ranges (hand.h: the limits, the fold limit) excludes it: the
    // contact tried with each alone, and with neither.
    const auto reachable_with = [&](bool limits, bool fold) {
      Model trial = s.model;
      FingerModel& finger = trial.fingers[i];
      if (!limits) finger.limits = {};
      if (!fold) finger.fold_limit.reset();
      return !reachable_postures(trial, static_cast<int>(i), s.initial_pose, *p.u, p,
                                 Approach{0.0, 1}, 1)
                  .empty();
    };
    const std::string fold_words =
        "its fold limit, ±" + format_significant(kFoldLimit / kDeg, 6) + "° at joints 2 and 3";
    const std::string within =
        !reachable_with(false, false) ? ")"
        : !reachable_with(true, false)
            ? " within its joint limits)"
            : (!reachable_with(false, true) ? " within " + fold_words + ")"
                                            : " within its joint limits and " + fold_words + ")");
    loader.fail(*initial_u[i], "finger " + std::to_string(i + 1) +
                                   " cannot reach the contact at u = " + format_double(*p.u) + " " +
                                   posture_words(p) + " (inverse kinematics has no solution" +
                                   within);
  }
  ReachWalk walk{.loader = loader,
                 .s = s,
                 .phases = phases,
                 .k = 0,
                 .X_WO = s.initial_pose,
                 .known = std::vector<std::optional<double>>(s.initial.size()),
                 .touching = std::vector<bool>(s.initial.size())};
  for (std::size_t i = 0; i < s.initial.size(); ++i) {
    walk.known[i] = s.initial[i].u;
    walk.touching[i] = s.initial[i].u.has_value();
  }
  // The one dispatch on the kind of phase in record's pre-flight.
  for (; walk.k < s.phases.size(); ++walk.k)
    if (!std::visit([&](const auto& phase) { return walk.step(phase); }, s.phases[walk.k])) return;
}

// The distance from a point p_O (object frame) to the curve and whether it lies inside: the
// nearest of 4096 samples refined by golden-section search on |p(u) − p_O|, inside when
// p_O − p(u*) points along the inward normal there (the curve is convex).
namespace {
struct Nearest {
  double distance = 0.0;
  bool inside = false;
};
Nearest nearest_on_curve(const Curve& curve, const Vec2& p_O) {
  constexpr int kSamples = 4096;
  double best_u = 0.0, best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kSamples; ++k) {
    const double u = kTwoPi * k / kSamples;
    const double d = (curve.point(u) - p_O).squaredNorm();
    if (d < best) {
      best = d;
      best_u = u;
    }
  }
  double lo = best_u - kTwoPi / kSamples, hi = best_u + kTwoPi / kSamples;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 60; ++it) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if ((curve.point(a) - p_O).squaredNorm() < (curve.point(b) - p_O).squaredNorm())
      hi = b;
    else
      lo = a;
  }
  const double u = 0.5 * (lo + hi);
  return {(curve.point(u) - p_O).norm(), (p_O - curve.point(u)).dot(curve.inward_normal(u)) > 0.0};
}
}  // namespace

void check_bases(const Loader& loader, const Scenario& s, const Field& hand, bool within_reach) {
  const Field fingers_field = entry(hand, "fingers");
  const std::vector<Field> fingers = loader.list(fingers_field);
  for (std::size_t i = 0; i < s.model.fingers.size() && i < fingers.size(); ++i) {
    const FingerModel& f = s.model.fingers[i];
    const Field base = entry(fingers[i], "base");
    const Nearest n =
        nearest_on_curve(*s.model.curve, transform(inverse(s.initial_pose), f.X_WB.p));
    const std::string who = "finger " + std::to_string(i + 1);
    if (n.inside || n.distance <= 1e-9)
      loader.fail(base, who + "'s base lies " + (n.inside ? "inside" : "on") +
                            " the object at its initial pose (" +
                            format_significant(n.distance, 4) + " from its boundary)");
    const double reach = f.links[0] + f.links[1] + f.links[2] + f.tip_radius;
    if (within_reach && n.distance > reach)
      loader.fail(
          base, who + " cannot reach the object: its base is " + format_significant(n.distance, 4) +
                    " from the object's nearest point at its initial pose, beyond its reach " +
                    format_significant(reach, 4) + " (links " + format_double(f.links[0]) + " + " +
                    format_double(f.links[1]) + " + " + format_double(f.links[2]) +
                    ", tip radius " + format_double(f.tip_radius) + ")");
  }
}

// No bodies that must not touch overlap in the initial state, and none is within
// clearance_threshold when the first phase is a roll (the roll could not start: the
// simulator checks the same clearance there). The state is the simulator's own
// (initial_state, with the postures the engine chooses), checked by the same
// InterferenceChecker the run uses.
void check_initial_interference(const Loader& loader, const Scenario& s, const Field& initial) {
  State state;
  try {
    state = initial_state(s);
  } catch (const InputError& e) {
    std::string what = e.what();
    if (what.starts_with(s.source + ": ")) what.erase(0, s.source.size() + 2);
    loader.fail(initial, what);
  }
  for (std::size_t i = 0; i < state.q.size(); ++i)
    if (const std::string why = outside_limits_words(s.model.fingers[i], state.q[i]); !why.empty())
      loader.fail(initial, "finger " + std::to_string(i + 1) + "'s initial posture puts " + why);
  std::vector<bool> touching(state.contacts.size());
  for (std::size_t i = 0; i < touching.size(); ++i) touching[i] = state.contacts[i].touching;
  const ClearanceReport c = InterferenceChecker(s.model).check(state.X_WO, state.q, touching);
  if (c.clearance <= 0.0) {
    loader.fail(initial, to_string(c.closest) + " overlap (distance 0) in the initial state");
  }
  const bool roll_first = !s.phases.empty() && kind_of(s.phases.front()) != PhaseKind::gait;
  if (roll_first && c.clearance <= s.model.clearance_threshold) {
    loader.fail(initial, to_string(c.closest) + " are " + format_significant(c.clearance, 6) +
                             " apart, at or below " + "clearance_threshold " +
                             format_double(s.model.clearance_threshold) + " where the first " +
                             std::string(to_string(kind_of(s.phases.front()))) + " starts");
  }
}

}  // namespace fingergait::record::internal
