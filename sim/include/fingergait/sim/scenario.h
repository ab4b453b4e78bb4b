// Scenarios: a Model, the initial state and the list of phases. Their YAML format, every key and
// its default, and its reader and writer are record/'s (record/scenario_yaml.h); the member
// initialisers below and in model.h are the one place the defaults live. (A planning task, a
// scenario with a goal, is plan/'s: plan/task.h.)
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "fingergait/sim/model.h"

namespace fingergait::sim {

// How a finger starts or ends: in contact at u (IK with link 3 along phi3, elbow ±1), or
// free at given joint angles.
struct FingerPlacement {
  std::optional<double> u;  // in contact at p_O(u)
  double phi3 = 0.0;        // rad, link 3's angle in W at the contact
  int elbow = 1;            // +1 or −1: sign of q_2
  // phi3_deg (and elbow) absent: the engine chooses them, among link 3 angles within ±60°
  // of the inward normal in 5° steps and both elbows, as the reachable solution with the
  // largest clearance to the object and the other fingers.
  bool choose_phi3 = false;
  bool choose_elbow = false;
  std::optional<std::array<double, 3>> joints;  // rad; when not in contact
};

// The link 3 angles a placement allows at a contact whose inward normal points along
// `normal` (rad, in W): p.phi3 alone, or, when the engine chooses, normal + k·5° for
// k = −12 … 12. The simulator and the loader's reach check both try exactly these.
std::vector<double> placement_phi3_candidates(const FingerPlacement& p, double normal);

// The object turns by `rotation` about `center` (in W) and translates by `translation`,
// both with the quintic profile s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, τ = (t − t_0)/duration, which
// starts and ends at rest; the touching fingers roll on it without slipping.
struct RollPhase {
  double rotation = 0.0;  // rad
  Vec2 center = Vec2::Zero();
  Vec2 translation = Vec2::Zero();
  double duration = 1.0;  // > 0
  // Redundancy resolution: the rolling rate u̇ of each contact minimises
  // |q̇|² + rolling_weight · (ds_o/dt)², the joint speed plus a penalty on rolling.
  double rolling_weight = 0.0;
  // What ends the roll. end: the commanded motion must be completed; a root function
  // (force closure lost, a clearance at its threshold, a joint at its limit) firing first
  // fails the run. event: roll toward the commanded motion and stop, successfully, at the
  // first event (or at the end); later phases start from where the object really is.
  enum class Until { end, event };
  Until until = Until::end;
};

// One finger lifts (only if the other touching fingers are force-closure), moves through
// free space and is put down at `target` (or parked at target.joints), then the hand stays
// at rest for `settle`. The finger follows its checked path (the polyline of its samples in
// joint space) with the quintic profile of its length over `duration`, so that it starts
// and ends at rest (sim/src/gait.h: gait_sample_times); a row is logged where the gait
// starts, at every sample, and every kSettleRowInterval of the settle.
struct GaitPhase {
  int finger = 0;  // 0-based
  FingerPlacement target;
  double duration = 0.5;  // > 0
  // Seconds at rest after the finger arrives (≥ 0), so that a controller can shift the
  // load onto a finger put down before the next one lifts (plan: planner.settle).
  double settle = 0.0;
  double lift = 0.3;  // the tip backs off along the normal by this much first
  int samples = 30;   // checked samples per path segment
  // Intermediate waypoints the transfer passes through, in order: tip-centre positions in
  // the object frame O (via), or joint postures (via_joints_deg; rad here). At most one
  // of the two lists is non-empty.
  std::vector<Vec2> via;
  std::vector<std::array<double, 3>> via_joints;
  // The seed of the transfer's path planner (sim/src/gait_path.h): same seed, same path.
  std::uint32_t seed = 1;
};

// One finger slides on the object (section 7.4) while the other touching fingers, the
// holders, roll on it without slipping as in a roll and keep it in force closure. The
// slider's contact moves along the object from its u where the phase starts to `u`, the
// shorter way around (rolling.h: slide_end), with the quintic profile over `duration`; the object
// follows rotation, center and translation as in a roll (held still by default). The slider's free
// rate is its tip's rotation relative to the object, chosen to minimise |q̇|² + rolling_weight (r
// ω_rel)² (rolling.h: sliding_rates). It pushes with `normal_force` and kinetic friction on the
// cone edge opposite its slip, f = f_n (n − sign(v_t) μ_k t) (core/holding_force.h:
// sliding_wrench), and at every step the least total normal force with which the holders
// balance that wrench (holding_force) is logged. What ends it, as a roll's `until`: the
// holders losing force closure, a clearance at its threshold, a joint at its limit, or,
// when max_holding_force is given, the holding force rising above it (at the start: the
// slide ends where it starts), or the holders unable to carry the push within their own
// max_normal_force and max_joint_torque (model.h) — both decided as a load's limits are
// (sim/load.h: push_past_limit). The friction's direction is the slide's even where the
// slider is at rest, at the phase's ends (rolling.h's ObjectMotion::twist_per_rate).
struct SlidePhase {
  // The object's motion and what ends the slide, as a roll's: rotation, center,
  // translation, duration (also the slider's), rolling_weight (the slider's free rate
  // included) and until.
  RollPhase motion;
  int finger = 0;                           // 0-based
  double u = 0.0;                           // the slider's final contact parameter
  double normal_force = 1.0;                // f_n ≥ 0
  double mu_kinetic = 0.3;                  // μ_k ≥ 0; the loader's default is the scenario's mu
  std::optional<double> max_holding_force;  // > 0; none: not bounded
};

using Phase = std::variant<RollPhase, GaitPhase, SlidePhase>;

// The time between the rows logged while a gait settles (GaitPhase::settle), in seconds.
inline constexpr double kSettleRowInterval = 0.05;

// The kind of a phase, in the order of Phase's alternatives (a row's `kind` in
// trajectory.csv); its name, "roll", "gait" or "slide".
enum class PhaseKind { roll, gait, slide };
std::string_view to_string(PhaseKind k);
inline PhaseKind kind_of(const Phase& phase) { return static_cast<PhaseKind>(phase.index()); }
static_assert(std::is_same_v<std::variant_alternative_t<0, Phase>, RollPhase> &&
              std::is_same_v<std::variant_alternative_t<1, Phase>, GaitPhase> &&
              std::is_same_v<std::variant_alternative_t<2, Phase>, SlidePhase>);

struct Scenario {
  std::string source;  // the file it was read from
  Model model;
  Pose2 initial_pose;
  std::vector<FingerPlacement> initial;  // one per finger
  std::vector<Phase> phases;
  int frames = 40;
};

}  // namespace fingergait::sim
