// Placing a fingertip on the object: the postures that reach a contact, and the one the
// engine takes. The scenario loader's reach check (before simulating), the simulator (initial
// grasp and gait targets) and the planner all go through these two functions, so what the
// loader accepts is what the run can do.
//
// A posture of finger i at the contact p_O(u), with the object at X_WO:
//   n_W = R(θ) n_O(u)            the inward normal in W (curve.h),
//   c_W = X_WO p_O(u) − r n_W     the tip centre (the tip touches the object from outside),
//   q   = inverse_kinematics(c_W, φ_3) with elbow sign(q_2) = e          (hand.h),
// for link 3's angle φ_3 and the elbow e the placement allows (FingerPlacement:
// placement_phi3_candidates, both elbows when the engine chooses). The contact angle on the
// tip is ψ = ∠n_W − φ_3 (model.h: Contact). A gait also needs the approach: the straight
// segment from the point `lift` above the contact, c_W − lift · n_W, down to c_W, followed
// with the elbow and link 3's angle fixed (at φ_3 of the contact posture's own forward
// kinematics); it is reachable when inverse kinematics has a solution at the point above
// and at each of the segment's `samples` evenly spaced points after it.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fingergait/sim/interference.h"
#include "fingergait/sim/model.h"
#include "fingergait/sim/scenario.h"

namespace fingergait::sim {

struct Posture {
  std::array<double, 3> q{};        // at the contact
  std::array<double, 3> q_above{};  // at the approach point `lift` above it (= q for lift 0)
  // The approach's samples after q_above, the last at the contact (q up to rounding);
  // empty for lift 0.
  std::vector<std::array<double, 3>> approach;
  Contact contact;    // touching, u, ψ
  double phi3 = 0.0;  // link 3's angle in W
  int elbow = 1;      // sign of q_2
};

// The approach to a contact: how far above it the finger comes down from, and in how
// many checked samples. lift = 0: the contact posture alone (an initial grasp).
struct Approach {
  double lift = 0.0;
  int samples = 1;
};

// Every posture `p` allows for finger `finger` (0-based) at p_O(u) that reaches the contact
// and its whole approach, in the order the candidates are tried: the elbow p.elbow, then
// −p.elbow when p.choose_elbow, and for each φ_3 over placement_phi3_candidates(p, ∠n_W).
// Empty when none is reachable. With `at_most`, only the first that many (1: whether any is).
std::vector<Posture> reachable_postures(const Model& model, int finger, const Pose2& X_WO, double u,
                                        const FingerPlacement& p, const Approach& approach,
                                        std::size_t at_most = static_cast<std::size_t>(-1));

// The posture the engine takes: the posture p gives, or, where it leaves φ_3 (and the
// elbow) to the engine, the reachable posture with the largest clearance of the finger
// (checker.check_finger, at the contact and at the approach point, the smaller of the two)
// against the object and the other fingers, which stand at q with `touching` (the placed
// finger's own entries are ignored); ties go to the earlier candidate. `clearance` is that
// smaller clearance and `closest` its pair. nullopt when no posture is reachable.
struct PostureChoice {
  Posture posture;
  double clearance = 0.0;
  std::optional<BodyPair> closest;
};
std::optional<PostureChoice> choose_posture(const Model& model, const InterferenceChecker& checker,
                                            const Pose2& X_WO,
                                            std::span<const std::array<double, 3>> q,
                                            const std::vector<bool>& touching, int finger, double u,
                                            const FingerPlacement& p, const Approach& approach);

// The posture a placement asks for, in words, for messages: "with link 3 at -69.98° and
// elbow 1", "in any posture the engine tries".
std::string posture_words(const FingerPlacement& p);

// The one message for an unreachable gait target, used by the loader (before simulating)
// and by the simulator (at run time, where the object's pose was not known before):
// "finger 2 cannot reach its target u = 1.57 in any posture the engine tries, or the
// approach point 0.3 above it, with the object at (x = 0, y = 0, theta = 24°)".
std::string unreachable_target_message(int finger, double u, const FingerPlacement& p, double lift,
                                       const Pose2& X_WO);

}  // namespace fingergait::sim
