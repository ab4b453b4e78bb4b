// A finger gait (section 7.2) as a motion: lift, transfer, approach, every sample checked.
//
// From `state`, finger f = gait.finger:
//   lift      if f touches: back off along the contact's inward normal by gait.lift, link 3
//             and the elbow fixed, in gait.samples straight-line samples (hand.h IK); the
//             tip is not checked against the object (it leaves it along the normal);
//   transfer  through free space from the lifted posture to the posture above the new
//             contact (or to the parking joints), through the via points in order: the
//             direct joint-space line when it is clear, else RRT-Connect (gait_path.h);
//             every sample's clearance must be > 0, the tip checked against the object;
//   approach  down along the new contact's normal to the contact (placement.h), the tip
//             again not checked against the object.
// The new contact's posture is the engine's choice (choose_posture, placement.h) among those
// that reach the contact and its approach. Before any of it: the other touching fingers
// must be force-closure by themselves (grasp.h), since f lets go, and carry the model's
// loads within the hand's limits (load.h).
//
// A tip position in `gait.via` (object frame O) becomes the posture that puts the tip centre
// there, among link 3 angles in 5° steps all round and both elbows, that is clear (> 0)
// and nearest in joint space (each joint the short way round) to the posture before it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fingergait/sim/failure.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/model.h"
#include "fingergait/sim/scenario.h"

namespace fingergait::sim {

struct GaitMotion {
  // The finger's joints at each sample after its starting posture, in order (lift,
  // transfer, approach), and each sample's clearance (the smallest over the pairs checked).
  std::vector<std::array<double, 3>> q;
  std::vector<double> clearance;
  std::optional<Contact> landing;  // the contact made at the last sample; none: parked
  int lift_samples = 0;
  int transfer_samples = 0;
  bool direct_transfer = true;  // the transfer is the joint-space line (no RRT-Connect)
  long planner_iterations = 0;
};

struct GaitOutcome {
  std::optional<GaitMotion> motion;
  // When motion is empty: why (force_closure, unreachable or interference) and the message.
  FailureKind kind = FailureKind::interference;
  std::string cause;
  long clearance_queries = 0;  // Box2D distance calls made
};

// The gait's time profile (scenario.h: GaitPhase): the finger follows the polyline of its
// samples in joint space from q_start, sample k at arc length L_k of the whole length L
// (Euclidean in (q_1, q_2, q_3)), with the quintic profile of that length: sample k is
// reached at τ_k = s⁻¹(L_k / L) of the gait's duration (rolling.h: quintic_profile_inverse),
// so the finger starts and ends at rest and its joint speed peaks at 1.875 L / duration.
// Returns τ_1 … τ_n, non-decreasing, τ_n = 1; a path of length 0 gets evenly spaced τ.
std::vector<double> gait_sample_times(const std::array<double, 3>& q_start,
                                      const std::vector<std::array<double, 3>>& q);

// The finger's largest joint speed |q̇_j| at sample k (0: the start, q_start) of a gait of
// `duration` with the times `tau` above: the direction of the polyline's segment into the
// sample (out of it at the start) times the profile's speed there, L s'(τ_k) / duration.
double gait_joint_speed(const std::array<double, 3>& q_start,
                        const std::vector<std::array<double, 3>>& q, const std::vector<double>& tau,
                        std::size_t k, double duration);

// Plans gait `gait` from `state` (the object stays at state.X_WO); never throws for a gait
// that cannot be done (the outcome says why), only for a gait that names no finger of the
// model (std::invalid_argument).
GaitOutcome plan_gait(const Model& model, const InterferenceChecker& checker, const State& state,
                      const GaitPhase& gait);

}  // namespace fingergait::sim
