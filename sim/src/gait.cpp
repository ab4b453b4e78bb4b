// A finger gait as a checked motion (gait.h).
#include "gait.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/sim/grasp.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/load.h"
#include "fingergait/sim/placement.h"
#include "fingergait/sim/rolling.h"
#include "gait_path.h"

namespace fingergait::sim {
namespace {

int elbow_of(const std::array<double, 3>& q) { return q[1] >= 0 ? 1 : -1; }

// Samples of the tip centre along a straight line with link 3 at a fixed angle, k/samples
// of the way for k = 1 … samples; false when a sample is out of reach.
bool straight_segment(const FingerModel& finger, const Vec2& from, const Vec2& to, double phi3,
                      int elbow, int samples, std::vector<std::array<double, 3>>& path) {
  for (int k = 1; k <= samples; ++k) {
    const Vec2 c = from + (to - from) * (static_cast<double>(k) / samples);
    const auto q = inverse_kinematics(finger, c, phi3, elbow);
    if (!q) return false;
    path.push_back(*q);
  }
  return true;
}

// The joint-space distance between two postures, each joint the short way round.
double joint_distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  double d = 0.0;
  for (std::size_t j = 0; j < 3; ++j) d += std::pow(std::remainder(b[j] - a[j], kTwoPi), 2);
  return std::sqrt(d);
}

// What would help a blocked transfer, for the message.
constexpr const char* kTransferHelp = "; a larger lift, a via point or another target may help";

}  // namespace

GaitOutcome plan_gait(const Model& model, const InterferenceChecker& checker, const State& state,
                      const GaitPhase& gait) {
  if (gait.finger < 0 || static_cast<std::size_t>(gait.finger) >= model.fingers.size())
    throw std::invalid_argument("plan_gait: finger " + std::to_string(gait.finger) +
                                " is not a finger of the model");
  const int f = gait.finger;
  const auto fi = static_cast<std::size_t>(f);
  const FingerModel& finger = model.fingers[fi];
  const Pose2& X_WO = state.X_WO;
  const std::string who = "gait of finger " + std::to_string(f + 1);
  GaitOutcome out;
  const auto fail = [&](FailureKind kind, std::string cause) {
    out.kind = kind;
    out.cause = std::move(cause);
    return out;
  };

  // The remaining contacts must hold the object alone.
  if (state.contacts[fi].touching) {
    State without = state;
    without.contacts[fi].touching = false;
    if (!grasp_report(model, without).fc) {
      const GraspReport before = grasp_report(model, state);
      return fail(FailureKind::force_closure, "cannot lift finger " + std::to_string(f + 1) +
                                                  ": the remaining contacts " +
                                                  contact_list(without, touching_fingers(without)) +
                                                  " are not force-closure (ε was " +
                                                  format_significant(before.epsilon, 4) + ")");
    }
    // And carry the loads within the hand's limits (load.h).
    if (!model.loads.empty()) {
      const LoadReport load = load_report(model, without, touching_fingers(without));
      if (load.past_limit)
        return fail(FailureKind::load_limit, "cannot lift finger " + std::to_string(f + 1) +
                                                 ": the remaining contacts " +
                                                 contact_list(without, touching_fingers(without)) +
                                                 " cannot carry the load: " + *load.past_limit);
    }
  }

  // Every body but the moving finger stays where it is; the moving finger's tip is checked
  // against the object only in free space. A sample's clearance is the smallest over every
  // pair (the trajectory's clearance column), not only the moving finger's.
  std::vector<std::array<double, 3>> qs = state.q;
  std::vector<bool> touching = touching_mask(state);
  touching[fi] = false;
  const auto clearance_at = [&](const std::array<double, 3>& q, bool near_object) {
    qs[fi] = q;
    touching[fi] = near_object;
    const ClearanceReport c = checker.check(X_WO, qs, touching);
    out.clearance_queries += c.queries;
    touching[fi] = false;
    return c;
  };

  GaitMotion motion;
  // Lift: back off along the contact normal with link 3 fixed.
  const std::array<double, 3> q_start = state.q[fi];
  std::array<double, 3> q_lifted = q_start;
  if (state.contacts[fi].touching) {
    const FingerKinematics k = forward_kinematics(finger, q_start);
    const Vec2 n_W = rotate(X_WO.theta, model.curve->inward_normal(state.contacts[fi].u));
    std::vector<std::array<double, 3>> lift;
    if (!straight_segment(finger, k.tip_centre(), k.tip_centre() - gait.lift * n_W, k.phi[2],
                          elbow_of(q_start), gait.samples, lift))
      return fail(FailureKind::unreachable, who + ": the lift leaves the finger's workspace");
    for (const auto& q : lift) {
      const ClearanceReport c = clearance_at(q, true);
      if (!(c.clearance > 0.0))
        return fail(FailureKind::interference,
                    who + ": the lift interferes (" + to_string(c.closest) + ")");
      motion.q.push_back(q);
      motion.clearance.push_back(c.clearance);
    }
    q_lifted = lift.back();
  }
  motion.lift_samples = static_cast<int>(motion.q.size());

  // The target: the posture above the new contact the engine chooses, or the parking joints.
  std::array<double, 3> q_goal{};
  std::vector<std::array<double, 3>> approach;
  if (gait.target.u) {
    const double u = *gait.target.u;
    std::vector<bool> others = touching_mask(state);
    others[fi] = false;
    const auto choice = choose_posture(model, checker, X_WO, state.q, others, f, u, gait.target,
                                       Approach{gait.lift, gait.samples});
    if (!choice)
      return fail(FailureKind::unreachable,
                  who + ": " + unreachable_target_message(f, u, gait.target, gait.lift, X_WO));
    if (!(choice->clearance > 0.0))
      return fail(FailureKind::interference,
                  who + ": every posture at the target u = " + format_double(u) +
                      " interferes (the least bad: " + to_string(choice->closest) + ", clearance " +
                      format_double(choice->clearance) + "); another target may help");
    q_goal = choice->posture.q_above;
    approach = choice->posture.approach;
    motion.landing = choice->posture.contact;
  } else {
    q_goal = *gait.target.joints;
    const ClearanceReport c = clearance_at(q_goal, false);
    if (!(c.clearance > 0.0))
      return fail(FailureKind::interference,
                  who + ": the parking posture interferes (" + to_string(c.closest) + ")");
  }

  // Via points: tip positions become the clear posture nearest the one before.
  std::vector<std::array<double, 3>> via = gait.via_joints;
  std::array<double, 3> previous = q_lifted;
  for (std::size_t k = 0; k < gait.via.size(); ++k) {
    const Vec2 c_W = transform(X_WO, gait.via[k]);
    std::optional<std::array<double, 3>> best;
    double best_distance = std::numeric_limits<double>::infinity();
    for (int step = 0; step < 72; ++step) {
      for (const auto& q : inverse_kinematics(finger, c_W, step * (kTwoPi / 72.0))) {
        const double d = joint_distance(previous, q);
        if (d < best_distance && clearance_at(q, false).clearance > 0.0) {
          best = q;
          best_distance = d;
        }
      }
    }
    if (!best)
      return fail(FailureKind::unreachable,
                  who + ": via[" + std::to_string(k) + "] (" + format_double(gait.via[k].x()) +
                      ", " + format_double(gait.via[k].y()) +
                      ") in the object frame is out of reach or interferes in every posture");
    via.push_back(*best);
    previous = *best;
  }
  for (std::size_t k = 0; k < via.size(); ++k) {
    const ClearanceReport c = clearance_at(via[k], false);
    if (!(c.clearance > 0.0))
      return fail(FailureKind::interference, who + ": via posture " + std::to_string(k) +
                                                 " interferes (" + to_string(c.closest) + ")");
  }

  // Transfer through free space.
  {
    const ClearanceReport c = clearance_at(q_lifted, false);
    if (!(c.clearance > 0.0))
      return fail(FailureKind::interference, who + ": the lifted posture interferes (" +
                                                 to_string(c.closest) + ")" + kTransferHelp);
    const ClearanceReport g = clearance_at(q_goal, false);
    if (!(g.clearance > 0.0))
      return fail(FailureKind::interference, who + ": the posture above the target interferes (" +
                                                 to_string(g.closest) + ")" + kTransferHelp);
  }
  GaitPathRequest request;
  request.finger = f;
  request.X_WO = X_WO;
  request.q = state.q;
  request.touching = touching_mask(state);
  request.q_from = q_lifted;
  request.q_to = q_goal;
  request.via = via;
  request.samples = gait.samples;
  request.seed = gait.seed;
  // The direct line or else a planned path, keeping the rolls' clearance threshold as a
  // margin, or half the ends' clearance where that is less (a direct line and RRT-Connect's
  // shortened paths otherwise graze the obstacles), and, if neither is found so, any
  // positive clearance.
  // (The ends' clearance is the moving finger's own: another pair may sit at the threshold
  // where a roll stopped.)
  const auto own_clearance = [&](const std::array<double, 3>& q) {
    qs[fi] = q;
    const ClearanceReport c = checker.check_finger(f, X_WO, qs, touching);
    out.clearance_queries += c.queries;
    return c.clearance;
  };
  double ends = std::min(own_clearance(q_lifted), own_clearance(q_goal));
  for (const auto& q : via) ends = std::min(ends, own_clearance(q));
  // The tries, in order: the direct line and then a planned path with the margin, then
  // both with any positive clearance. A hand that follows its path to within a few
  // millimetres (a servo's lag, MuJoCo's replay: tests/mujoco/) must not graze another finger.
  const long iterations = request.max_iterations;
  const double margin = std::min(model.clearance_threshold, 0.5 * ends);
  GaitPathResult path;
  for (const double min_clearance : {std::max(margin, 0.0), 0.0})
    for (const long tries : {0L, iterations}) {
      if (path.found) break;
      request.min_clearance = min_clearance;
      request.max_iterations = tries;
      path = plan_gait_path(model, checker, request);
      out.clearance_queries += path.checks;
      motion.planner_iterations += path.iterations;
    }
  if (!path.found)
    return fail(FailureKind::interference,
                who + ": no interference-free path found (segment " +
                    std::to_string(path.failed_segment + 1) + " of " +
                    std::to_string(via.size() + 1) + ", RRT-Connect gave up after " +
                    std::to_string(path.iterations) + " iterations): blocked most by " +
                    path.blocker + ", closest approach " + format_double(path.closest_approach) +
                    kTransferHelp);
  motion.direct_transfer = path.direct;
  for (const auto& q : path.path) {
    motion.q.push_back(q);
    motion.clearance.push_back(clearance_at(q, false).clearance);
  }
  motion.transfer_samples = static_cast<int>(path.path.size());

  // Approach: down along the new contact's normal.
  for (const auto& q : approach) {
    const ClearanceReport c = clearance_at(q, true);
    if (!(c.clearance > 0.0))
      return fail(FailureKind::interference,
                  who + ": the approach interferes (" + to_string(c.closest) + ")");
    motion.q.push_back(q);
    motion.clearance.push_back(c.clearance);
  }
  out.motion = std::move(motion);
  return out;
}

namespace {

// The arc length of the polyline q_start, q_1, …, q_n at each of its samples (L_0 = 0).
std::vector<double> arc_lengths(const std::array<double, 3>& q_start,
                                const std::vector<std::array<double, 3>>& q) {
  std::vector<double> L{0.0};
  for (std::size_t k = 0; k < q.size(); ++k)
    L.push_back(L.back() + joint_distance(k == 0 ? q_start : q[k - 1], q[k]));
  return L;
}

}  // namespace

std::vector<double> gait_sample_times(const std::array<double, 3>& q_start,
                                      const std::vector<std::array<double, 3>>& q) {
  const std::vector<double> L = arc_lengths(q_start, q);
  const double n = static_cast<double>(q.size());
  std::vector<double> tau;
  tau.reserve(q.size());
  for (std::size_t k = 1; k < L.size(); ++k)
    tau.push_back(L.back() > 0.0 ? quintic_profile_inverse(std::min(1.0, L[k] / L.back()))
                                 : static_cast<double>(k) / n);
  if (!tau.empty()) tau.back() = 1.0;
  return tau;
}

double gait_joint_speed(const std::array<double, 3>& q_start,
                        const std::vector<std::array<double, 3>>& q, const std::vector<double>& tau,
                        std::size_t k, double duration) {
  FINGERGAIT_DEMAND(tau.size() == q.size() && k <= q.size() && duration > 0.0);
  const std::vector<double> L = arc_lengths(q_start, q);
  if (q.empty() || !(L.back() > 0.0)) return 0.0;
  // The segment into sample k, or out of the start; segments of length 0 have no direction.
  std::size_t seg = std::max<std::size_t>(k, 1);
  while (seg < q.size() && !(L[seg] - L[seg - 1] > 0.0)) ++seg;
  while (seg > 1 && !(L[seg] - L[seg - 1] > 0.0)) --seg;
  const std::array<double, 3>& a = seg == 1 ? q_start : q[seg - 2];
  const std::array<double, 3>& b = q[seg - 1];
  const double ds = L[seg] - L[seg - 1];
  const double rate = L.back() * quintic_profile_rate(k == 0 ? 0.0 : tau[k - 1]) / duration;
  double fastest = 0.0;
  for (int j = 0; j < 3; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    fastest = std::max(fastest, std::abs(std::remainder(b[jj] - a[jj], kTwoPi)) / ds * rate);
  }
  return fastest;
}

}  // namespace fingergait::sim
