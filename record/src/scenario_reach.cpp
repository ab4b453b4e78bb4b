// The scenario loader's pre-flight checks (scenario_loader.h): every contact within its
// finger's reach where the rolls before it take the object, and no interference in the
// initial state.
#include <algorithm>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/placement.h"
#include "fingergait/sim/rolling.h"
#include "fingergait/sim/simulator.h"
#include "scenario_loader.h"

namespace fingergait::record::internal {

// Pre-flight: every initial contact and every gait's target contact within its finger's
// reach (placement.h: a posture the placement allows reaches the contact, and for a gait
// its whole approach), and no gait's target on a contact known to be held by another
// finger. The object's motion is prescribed (RollPhase), so its pose where each gait
// starts is known before simulating: the initial pose carried through the rolls before
// it (a roll with until: end completes its motion or fails the run). After a roll that
// ends at its first event (until: event) the pose is not known before simulating, and the
// gaits after it are left to the simulator.
void Loader::check_reach(const Scenario& s, const std::vector<std::optional<Field>>& initial_u,
                         const std::vector<Field>& phases) const {
  for (std::size_t i = 0; i < s.initial.size(); ++i) {
    const FingerPlacement& p = s.initial[i];
    if (!p.u || !reachable_postures(s.model, static_cast<int>(i), s.initial_pose, *p.u, p,
                                    Approach{0.0, 1}, 1)
                     .empty())
      continue;
    fail(*initial_u[i], "finger " + std::to_string(i + 1) +
                            " cannot reach the contact at u = " + format_double(*p.u) + " " +
                            posture_words(p) + " (inverse kinematics has no solution)");
  }
  Pose2 X_WO = s.initial_pose;
  // The contacts known before simulating: the initial ones and those gaits put down,
  // until a roll moves them.
  std::vector<std::optional<double>> known(s.initial.size());
  for (std::size_t i = 0; i < s.initial.size(); ++i) known[i] = s.initial[i].u;
  // Which fingers touch: rolls and slides keep it, gaits set it.
  std::vector<bool> touching(s.initial.size());
  for (std::size_t i = 0; i < s.initial.size(); ++i) touching[i] = s.initial[i].u.has_value();
  for (std::size_t k = 0; k < s.phases.size(); ++k) {
    if (const auto* slide = std::get_if<SlidePhase>(&s.phases[k])) {
      // The slider touches, two holders at least touch besides it, and its end contact is
      // within reach where the slide leaves the object.
      const Field where = entry(phases[k], "slide");
      const auto f = static_cast<std::size_t>(slide->finger);
      if (!touching[f]) {
        fail(entry(where, "finger"),
             "finger " + std::to_string(f + 1) + " is not in contact where the slide starts");
      }
      const auto holders = std::count(touching.begin(), touching.end(), true) - 1;
      if (holders < 2) {
        fail(entry(where, "finger"),
             "needs at least two other fingers in contact to hold the object while finger " +
                 std::to_string(f + 1) + " slides, has " + std::to_string(holders));
      }
      if (slide->motion.until == RollPhase::Until::event) return;
      const ObjectMotion motion{X_WO,
                                0.0,
                                slide->motion.duration,
                                slide->motion.rotation,
                                slide->motion.center,
                                slide->motion.translation};
      X_WO = motion.pose(slide->motion.duration);
      FingerPlacement any;
      any.u = slide->u;
      any.choose_phi3 = true;
      any.choose_elbow = true;
      if (reachable_postures(s.model, slide->finger, X_WO, slide->u, any, Approach{0.0, 1}, 1)
              .empty()) {
        fail(entry(where, "u"), "finger " + std::to_string(f + 1) +
                                    " cannot reach the contact at u = " + format_double(slide->u) +
                                    " where the slide ends (inverse kinematics has no solution)");
      }
      std::fill(known.begin(), known.end(), std::nullopt);
      continue;
    }
    if (const auto* roll = std::get_if<RollPhase>(&s.phases[k])) {
      // From a roll that may stop early on, the object's pose is the simulator's to know.
      if (roll->until == RollPhase::Until::event) return;
      const ObjectMotion motion{X_WO,           0.0,          roll->duration,
                                roll->rotation, roll->center, roll->translation};
      X_WO = motion.pose(roll->duration);
      std::fill(known.begin(), known.end(), std::nullopt);
      continue;
    }
    const GaitPhase& gait = std::get<GaitPhase>(s.phases[k]);
    const auto f = static_cast<std::size_t>(gait.finger);
    known[f] = gait.target.u;
    touching[f] = gait.target.u.has_value();
    if (!gait.target.u) continue;
    for (std::size_t i = 0; i < known.size(); ++i) {
      if (i == f || !known[i]) continue;
      const double d = std::abs(wrap_parameter(*gait.target.u) - wrap_parameter(*known[i]));
      if (std::min(d, kTwoPi - d) < kCoincidentU) {
        fail(entry(entry(phases[k], "gait"), "u"), "coincides with the contact of finger " +
                                                       std::to_string(i + 1) +
                                                       " (u = " + format_double(*known[i]) + ")");
      }
    }
    if (!reachable_postures(s.model, gait.finger, X_WO, *gait.target.u, gait.target,
                            Approach{gait.lift, gait.samples}, 1)
             .empty())
      continue;
    const Field where{phases[k].node, phases[k].line, phases[k].path + ".gait"};
    fail(where,
         unreachable_target_message(gait.finger, *gait.target.u, gait.target, gait.lift, X_WO));
  }
}

// No bodies that must not touch overlap in the initial state, and none is within
// clearance_threshold when the first phase is a roll (the roll could not start: the
// simulator checks the same clearance there). The state is the simulator's own
// (initial_state, with the postures the engine chooses), checked by the same
// InterferenceChecker the run uses.
void Loader::check_initial_interference(const Scenario& s, const Field& initial) const {
  State state;
  try {
    state = initial_state(s);
  } catch (const InputError& e) {
    std::string what = e.what();
    if (what.starts_with(s.source + ": ")) what.erase(0, s.source.size() + 2);
    fail(initial, what);
  }
  std::vector<bool> touching(state.contacts.size());
  for (std::size_t i = 0; i < touching.size(); ++i) touching[i] = state.contacts[i].touching;
  const ClearanceReport c = InterferenceChecker(s.model).check(state.X_WO, state.q, touching);
  if (c.clearance <= 0.0) {
    fail(initial, to_string(c.closest) + " overlap (distance 0) in the initial state");
  }
  const bool roll_first = !s.phases.empty() && !std::holds_alternative<GaitPhase>(s.phases.front());
  if (roll_first && c.clearance <= s.model.clearance_threshold) {
    fail(initial, to_string(c.closest) + " are " + format_significant(c.clearance, 6) +
                      " apart, at or below " + "clearance_threshold " +
                      format_double(s.model.clearance_threshold) + " where the first " +
                      (std::holds_alternative<SlidePhase>(s.phases.front()) ? "slide" : "roll") +
                      " starts");
  }
}

}  // namespace fingergait::record::internal
