// The transfer of a gait: a path through free space in one finger's joint space, from the
// posture where the finger has lifted off to the posture above its new contact, with every
// other body where it stands.
//
// Method. The cheap candidate first: the straight line in joint space (each joint the short
// way round), taken when every one of its samples is clear. Otherwise OMPL's RRT-Connect
// (Kuffner & LaValle 2000) in the finger's joint space — SO(2) for a free joint, the
// interval [lower, upper] for a limited one — whose state validity checker is the Box2D
// clearance of the moving finger against the object and the other fingers
// (InterferenceChecker::check_finger) being above `min_clearance`, with the motion between
// states checked at a joint-space resolution of `resolution` rad; the path found is then
// shortened deterministically (a greedy shortcut: from each kept state, jump to the
// farthest later state the straight line reaches cleanly) and resampled at the same
// resolution. Waypoints (`via`) split the transfer into segments planned one after another.
//
// A state is valid when check_finger(finger, X_WO, q, touching).clearance > min_clearance,
// with the moving finger's joints replaced and its touching flag cleared (its tip is
// checked against the object).
//
// Per segment a → b (q_from → via[0] → … → q_to):
//   * the direct line moves joint j by Δ_j = remainder(b_j − a_j, 2π) (the short way), or
//     by b_j − a_j for a joint with a range (hand.h: joint_range, its limits and the fold
//     limit; the line stays within it). It is validated at s = k/samples (k = 1 … samples − 1) and
//     at s = i/n, n = ⌈max_j |Δ_j| / resolution⌉, in increasing s, stopping at the first invalid
//     state; its output is the `samples` points a + (k/samples)·Δ, the last one b itself;
//   * otherwise RRT-Connect, in the space above, with OMPL's motion checks at
//     max_j ⌈|Δ_j| / resolution⌉ steps; its states (a and b at the ends) are shortened
//     greedily — from each kept state the farthest later state whose straight line (as
//     above) is valid at every one of its ⌈max_j |Δ_j| / resolution⌉ equal steps — and each
//     kept line is output at those steps (so consecutive samples differ by at most
//     `resolution` per joint), the segment's last sample b itself.
// Joint values run on continuously from each segment's start (a + Δ, never wrapped), and
// every segment ends exactly at its target. The two agree unless a free joint's net motion
// along the segment differs from b_j − a_j by a whole turn (the target given on the other
// side of ±π from where the motion arrives): then that last sample jumps by 2πm to the
// target as given, the same posture.
//
// Determinism. Every random number comes from one generator per segment (std::mt19937_64
// seeded by std::seed_seq{seed, segment}; the sampler is the project's, never OMPL's global
// ompl::RNG), nearest neighbours are found by linear search, the path is shortened without
// OMPL's randomised simplifier, and RRT-Connect stops after `max_iterations` iterations,
// never on wall time: the same request gives the same path, bit for bit, in any process and
// after any other call. Thread-safe on different requests (OMPL's console is silenced once,
// process-wide: it never prints).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "fingergait/sim/interference.h"
#include "fingergait/sim/model.h"

namespace fingergait::sim {

struct GaitPathRequest {
  int finger = 0;                        // 0-based, the moving finger
  Pose2 X_WO;                            // the object, fixed during the transfer
  std::vector<std::array<double, 3>> q;  // every finger's joints (the moving finger's ignored)
  std::vector<bool> touching;      // every finger's contact flag (the moving finger's ignored:
                                   // its tip is checked against the object)
  std::array<double, 3> q_from{};  // the lifted posture (valid)
  std::array<double, 3> q_to{};    // the posture above the new contact (valid)
  // Joint postures the path passes through, in order, between q_from and q_to.
  std::vector<std::array<double, 3>> via;
  int samples = 30;            // samples of the direct line per segment
  double resolution = 0.02;    // rad: the largest joint step between checked states
  double min_clearance = 0.0;  // a state is valid when its clearance exceeds this
  std::uint32_t seed = 1;
  long max_iterations = 20000;  // RRT-Connect iterations per segment
};

struct GaitPathResult {
  bool found = false;
  // The samples after q_from up to and including q_to (exactly q_to), each with its
  // clearance; joint values continuous along the path (no 2π jumps).
  std::vector<std::array<double, 3>> path;
  std::vector<double> clearance;
  bool direct = false;  // every segment was the straight line
  long iterations = 0;  // RRT-Connect iterations over all segments
  long checks = 0;      // check_finger calls (state validity checks), all told
  // When not found (path and clearance empty): the segment that failed (0-based), the
  // closest pair (ClearanceReport::closest) of the most states rejected during that segment,
  // the direct line's and the planner's (ties: the pair met first), and the smallest
  // clearance among those states (0 when overlapping), for the message.
  int failed_segment = -1;
  std::string blocker;
  double closest_approach = 0.0;
};

// Plans the transfer; never throws for a blocked path (found = false). Throws
// std::invalid_argument when q_from, q_to or a via posture is itself invalid (not finite,
// outside a joint's limits, or not clear; the caller checks those first, with messages of
// its own), when finger, q or touching do not match the model, or when samples < 1,
// resolution is not positive and finite, or min_clearance is not finite.
GaitPathResult plan_gait_path(const Model& model, const InterferenceChecker& checker,
                              const GaitPathRequest& request);

}  // namespace fingergait::sim
