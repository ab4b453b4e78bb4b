// Scenario files (sim/scenario.h: Scenario): YAML read, validated and written back; the part of
// a planning task's file that is a scenario's (plan/task.h) is read the same way.
//
// The format (every key; a key marked "optional" takes the default of the member
// initialiser of the struct it fills, in sim/scenario.h and sim/model.h: those are the one place
// the defaults live):
//
//   object: ellipse:4,2.5            # required; a core SPEC (curve.h); a relative
//                                    # points:FILE is relative to the scenario's directory
//   mu: 0.3                          # required, > 0 and ≤ 10 (above 10 it is taken for a
//                                    # percent: 30 for 0.3, and refused)
//   hand:                            # required
//     tip_radius: 0.7                # optional default for every finger, > 0
//     link_width: 0.2                # optional default for every finger, > 0
//     self_interference: true        # optional, true or false (plain): keep each finger
//                                    # clear of itself too (model.h, interference.h), its
//                                    # joints 2 and 3 within the fold limit of ±150°
//     max_normal_force: 70           # optional default for every finger, > 0: the largest
//                                    # normal force a finger may push with (sim/load.h)
//     max_joint_torque: 50           # optional default for every finger, > 0: the largest
//                                    # |torque| at any of its joints
//     fingers:                       # required, at least one
//       - base: [x, y, angle_deg]    # required; base pose in the world; angle in degrees
//         links: [l1, l2, l3]        # required, each > 0
//         tip_radius: 0.7            # optional, overrides hand.tip_radius
//         link_width: 0.2            # optional, overrides hand.link_width
//         joint_limits_deg: [[lo, hi], null, [lo, hi]]   # optional, per joint, lo < hi;
//                                    # every posture the engine chooses lies within them
//                                    # (inverse kinematics' angles moved by whole turns
//                                    # into them), an initial or parking posture outside
//                                    # them is refused, a roll stops at them
//         max_normal_force: 70       # optional, overrides hand.max_normal_force
//         max_joint_torque: 50       # optional, overrides hand.max_joint_torque
//   initial:                         # required
//     pose: [x, y, theta_deg]        # required; the object's pose X_WO
//     fingers:                       # required; one entry per finger, in order, each
//                                    # with exactly one of contact and joints_deg
//       - contact: {u: 1.5708, phi3_deg: -90, elbow: 1}  # in contact at u (radians, the
//                                    # object parameter, within [-2π, 2π]: a larger u is
//                                    # taken for degrees and refused); IK with link 3
//                                    # along phi3_deg and elbow ±1 (optional: without
//                                    # phi3_deg the engine chooses the posture, see
//                                    # FingerPlacement)
//       - joints_deg: [q1, q2, q3]   # or: not in contact, at these joint angles
//   integrator: {method: adams, rtol: 1e-10, atol: 1e-12, max_steps: 200000}
//                                    # optional, each key optional; method adams or bdf,
//                                    # rtol in (0, 0.1], atol ≥ 1e-30, 1 ≤ max_steps ≤ 1e9
//                                    # (steps per roll; more ends the run, exit 3); also
//                                    # CVODE's min_step, max_step (≥ 0, 0: none,
//                                    # min_step ≤ max_step), max_error_test_failures (7),
//                                    # max_convergence_failures (10) and
//                                    # max_nonlinear_iterations (3), each 1 … 1000
//   load:                            # optional: the external wrenches the grasp must
//                                    # resist at every row (sim/load.h), in W at the
//                                    # object's origin; each entry exactly one of
//     - {force: [fx, fy], torque: t} # a wrench (either key may be left out: 0)
//     - {gravity: [gx, gy], mass: m} # or gravity on the object, m > 0 (both keys)
//                                    # Each row then has the least-largest contact forces,
//                                    # grip_force and torques (trajectory.csv), and a row
//                                    # where no forces keep every finger's limits is past a
//                                    # limit: an event, like the loss of force closure.
//   clearance_threshold: 0.05        # optional, ≥ 0
//   curve_tolerance: 0.001           # optional, > 0
//   frames: 40                       # optional, 1..10000; frames rendered at fixed times
//   phases:                          # required, at least one; each entry exactly one of
//                                    # roll, gait and slide, every key of which is
//                                    # optional except gait.finger and gait's target,
//                                    # slide.finger and slide.u
//     - roll: {rotation_deg: 24, center: [0, 0], duration: 1.0,
//              translation: [0, 0], rolling_weight: 0,   # duration > 0, weight ≥ 0
//              until: end}               # end: the motion must be completed (an event
//                                        # first fails the run); event: the roll stops,
//                                        # successfully, at its first event (RollPhase)
//     - gait: {finger: 3, u: 2.0, phi3_deg: -80, elbow: 1, duration: 0.5,
//              lift: 0.3, samples: 30,   # finger counts from 1; u in radians within
//                                        # [-2π, 2π], as for initial contacts
//                                        # (phi3_deg, elbow optional); lift ≥ 0; samples
//                                        # 1..10000
//              settle: 0.2,              # optional, ≥ 0 (default 0): seconds at rest
//                                        # after the finger arrives, a row every 0.05 s
//              seed: 1,                  # the path planner's seed, 0 … 4294967295
//              via: [[x, y], ...]}       # optional waypoints of the transfer: tip-centre
//                                        # positions in the object frame O; or instead
//                                        # via_joints_deg: [[q1, q2, q3], ...], joint
//                                        # postures; not both (GaitPhase)
//     - gait: {finger: 3, u: null, joints_deg: [q1, q2, q3]}   # lifts the finger and
//                                        # parks it at these joint angles (via or
//                                        # via_joints_deg allowed here too)
//     - slide: {finger: 3, u: 2.4, duration: 1.0, normal_force: 1.0, mu_kinetic: 0.25,
//               rotation_deg: 0, center: [0, 0], translation: [0, 0], rolling_weight: 0,
//               until: end, max_holding_force: 5}
//                                        # finger (required) counts from 1 and must be in
//                                        # contact where the slide starts, with at least two
//                                        # other fingers in contact (the holders); u
//                                        # (required) as a gait's; normal_force ≥ 0;
//                                        # mu_kinetic ≥ 0 (default: mu); max_holding_force
//                                        # > 0 or null (default: none); the others as a
//                                        # roll's (SlidePhase)
//
// Angles are degrees in the file wherever the key ends in _deg (and the third element of
// hand.fingers[i].base and initial.pose); they are stored in radians, as x · (π/180)
// rounded once. Every number must be finite and at most 1e6 in magnitude, and every
// length (links, tip_radius, link_width) and duration at least 1e-6.
//
// Loading validates everything and throws InputError with one line naming the file, the
// line and the field: "scenario.yaml line 12: phases[2].roll.duration: must be > 0, got 0".
// A map's field is reported at the line of its key, a list's item at its own line, and a
// missing field at the line of the map that lacks it (the line of that map's key, or of
// the list item it is). Text made from a mapping (TextOrigin::mapping: a Python dict) has
// no lines of its author's, so its messages name the source and the field's key path
// alone: "<task>: goal.rotation_deg: rotation_deg is in degrees; …". Refused outright: unknown or
// duplicated keys, YAML anchors, aliases and tags, more than one document, empty or binary
// (non-UTF-8, control bytes) files, files over 16 MiB, nesting deeper than the format needs, and
// two initial contacts at the same u.
//
// Reach is checked too, before anything is simulated (the pre-flight): every initial
// contact, and every gait's target contact and the approach point `lift` above it, must
// have an inverse-kinematics solution (hand.h) in the posture asked for, or in one of the
// postures the engine tries when phi3_deg is left out (FingerPlacement). The object's
// motion is prescribed, so a gait's target is checked with the object where the rolls
// before it take it: the initial pose carried through each roll's rotation and
// translation (ObjectMotion, rolling.h), its approach (the `samples` points from `lift`
// above it down to it) included (placement.h: reachable_postures). A roll with until: end
// either completes that motion or fails the run. After a roll with until: event the
// object's pose is not known
// before simulating: the gaits after it are not checked here (reach, coincident contacts)
// but by the simulator when it gets there.
// Refused: "s.yaml line 18: phases[3].gait: finger 2 cannot reach its target u = 1.57 …".
// So is a gait's target at the u of another finger's contact where that is known before
// simulating (an initial contact or one a gait put down, with no roll since), and a hand of
// more than kMaxContacts (64) fingers. A slide moves the object as a roll does; its finger
// must be in contact where it starts (initial contacts and gaits say which fingers are),
// with at least two other fingers in contact, and its end contact u must have a solution in
// some posture with the object where the slide leaves it ("phases[2].slide.u: finger 3
// cannot reach the contact at u = 4 where the slide ends …"); after a slide with
// until: event the same is left to the simulator as after such a roll.
//
// And the initial state (initial_state, simulator.h: the fingers in the postures the run
// takes) is checked for interference (InterferenceChecker::check, the pairs the run
// checks): refused when two bodies overlap, "s.yaml line 9: initial: finger 1 tip /
// finger 2 tip overlap (distance 0) in the initial state", and, when the first phase is a
// roll or a slide, when the clearance is at or below clearance_threshold (the roll could not
// start): "initial: finger 1 link 3 / object are 0.012 apart, at or below clearance_threshold 0.05
// where the first roll starts". Both are reported at the line of the initial key.
//
// A planning task (`fingergait plan`; plan/task.h documents its keys) is a scenario without
// phases, with a goal and the planner's settings: a document that extends a scenario's, read by
// plan through record's field tables (yaml_fields.h), with the same one-line errors.
#pragma once

#include <string>

#include "fingergait/sim/scenario.h"

namespace fingergait::record {

// Where the text of a scenario or a task came from, which decides how its messages place a
// field. file: text its author wrote or can open (a file, a string given as one), placed by
// line and key path. mapping: text made from a mapping (a Python dict as JSON or YAML, a
// sweep's point), whose lines are nobody's: placed by key path alone.
enum class TextOrigin { file, mapping };

// Reads and validates the scenario file at `path` (source = path in messages).
sim::Scenario load_scenario(const std::string& path);
// The same for YAML text; `source` names it in messages, and a relative points:FILE is
// resolved against source's directory (made absolute, so the result does not depend on
// where it is written back).
sim::Scenario parse_scenario(const std::string& yaml_text, const std::string& source,
                             TextOrigin origin = TextOrigin::file);

// The fully resolved scenario as YAML: every default written out, numbers in the
// shortest form that reads back to the same double (an angle as the shortest degree
// value whose conversion gives back the stored radians). For every scenario s that
// parse_scenario returned, parse_scenario(scenario_to_yaml(s), s.source) reproduces s
// exactly. (A radian value set by hand that no double number of degrees converts to is
// written as the nearest one.)
std::string scenario_to_yaml(const sim::Scenario& scenario);

// An angle of `rad` radians as the file writes it, in degrees: among the doubles next to
// rad / (π/180), the one d whose conversion d · (π/180) is nearest rad, the shortest of equals
// (its shortest round-trip text reads back as this double). 0 and non-finite values as they
// are. A 24° rotation reads back as 24, not 23.999999999999996.
double degrees_written(double rad);

}  // namespace fingergait::record
