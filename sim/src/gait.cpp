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

using Joints = std::array<double, 3>;

// plan_gait's steps (gait.h), run in order by run(): the remaining contacts hold, lift,
// target, via postures, transfer, approach. A step returns false when the gait cannot be
// done, having said why (fail); the outcome then has no motion.
class GaitPlan {
 public:
  // `gait.finger` a finger of the model (plan_gait checks it).
  GaitPlan(const Model& model, const InterferenceChecker& checker, const State& state,
           const GaitPhase& gait)
      : model_(model),
        checker_(checker),
        state_(state),
        gait_(gait),
        f_(gait.finger),
        fi_(static_cast<std::size_t>(gait.finger)),
        finger_(model.fingers[fi_]),
        X_WO_(state.X_WO),
        who_("gait of finger " + std::to_string(gait.finger + 1)),
        qs_(state.q),
        touching_(touching_mask(state)) {
    FINGERGAIT_DEMAND(qs_.size() == model.fingers.size() && touching_.size() == qs_.size());
    touching_[fi_] = false;
  }

  GaitOutcome run() {
    if (!remaining_contacts_hold() || !lift() || !choose_target() || !via_postures() ||
        !transfer() || !approach()) {
      return std::move(out_);
    }
    FINGERGAIT_DEMAND(motion_.q.size() == motion_.clearance.size());
    out_.motion = std::move(motion_);
    return std::move(out_);
  }

 private:
  bool fail(FailureKind kind, std::string cause) {
    out_.kind = kind;
    out_.cause = std::move(cause);
    return false;
  }

  // Every body but the moving finger stays where it is; the moving finger's tip is checked
  // against the object only in free space (not `near_object`). A sample's clearance is the
  // smallest over every pair (the trajectory's clearance column), not only the moving
  // finger's.
  ClearanceReport clearance_at(const Joints& q, bool near_object) {
    qs_[fi_] = q;
    touching_[fi_] = near_object;
    const ClearanceReport c = checker_.check(X_WO_, qs_, touching_);
    out_.clearance_queries += c.queries;
    touching_[fi_] = false;
    return c;
  }

  // The moving finger's own clearance in posture q, the tip checked against the object.
  double own_clearance(const Joints& q) {
    qs_[fi_] = q;
    const ClearanceReport c = checker_.check_finger(f_, X_WO_, qs_, touching_);
    out_.clearance_queries += c.queries;
    return c.clearance;
  }

  // q within the finger's joint ranges (hand.h: its limits and fold limit), else the gait fails
  // (joint_limit) naming `what` and the joint.
  bool within_limits(const Joints& q, const char* what) {
    const int j = joint_outside_limits(finger_, q);
    if (j < 0) return true;
    return fail(FailureKind::joint_limit,
                who_ + ": " + what + " puts " +
                    joint_outside_words(finger_, q, static_cast<std::size_t>(j)));
  }
  bool remaining_contacts_hold();
  bool lift();
  bool choose_target();
  std::optional<Joints> nearest_clear_posture(const Vec2& c_W, const Joints& previous);
  bool via_postures();
  bool transfer_ends_clear();
  GaitPathRequest transfer_request() const;
  double transfer_margin();
  GaitPathResult find_transfer_path(GaitPathRequest& request, double margin);
  bool transfer();
  bool approach();

  const Model& model_;
  const InterferenceChecker& checker_;
  const State& state_;
  const GaitPhase& gait_;
  const int f_;
  const std::size_t fi_;
  const FingerModel& finger_;
  const Pose2& X_WO_;
  const std::string who_;
  GaitOutcome out_;
  GaitMotion motion_;
  // Every finger's joints and touching flags for the checks, the moving finger's set per
  // check (clearance_at, own_clearance).
  std::vector<Joints> qs_;
  std::vector<bool> touching_;
  Joints q_lifted_{};             // after the lift (the start when f does not touch)
  Joints q_goal_{};               // above the new contact, or the parking joints
  std::vector<Joints> approach_;  // down to the new contact (none when parking)
  std::vector<Joints> via_;       // the via postures, in order
};

// The remaining contacts must hold the object alone: force closure (grasp.h), and the
// loads carried within the hand's limits (load.h).
bool GaitPlan::remaining_contacts_hold() {
  if (!state_.contacts[fi_].touching) return true;
  State without = state_;
  without.contacts[fi_].touching = false;
  if (!grasp_report(model_, without).fc) {
    const GraspReport before = grasp_report(model_, state_);
    return fail(FailureKind::force_closure,
                "cannot lift finger " + std::to_string(f_ + 1) + ": the remaining contacts " +
                    contact_list(without, touching_fingers(without)) +
                    " are not force-closure (ε was " + format_significant(before.epsilon, 4) + ")");
  }
  if (!model_.loads.empty()) {
    const LoadReport load = load_report(model_, without, touching_fingers(without));
    if (load.past_limit)
      return fail(FailureKind::load_limit, "cannot lift finger " + std::to_string(f_ + 1) +
                                               ": the remaining contacts " +
                                               contact_list(without, touching_fingers(without)) +
                                               " cannot carry the load: " + *load.past_limit);
  }
  return true;
}

// Lift: the tip centre backs off along the contact's inward normal, from c_W to
// c_W - lift n_W with n_W = R(θ_WO) n_O(u), link 3 and the elbow fixed; every sample clear.
bool GaitPlan::lift() {
  const Joints q_start = state_.q[fi_];
  if (!within_limits(q_start, "the posture it starts from")) return false;
  q_lifted_ = q_start;
  if (state_.contacts[fi_].touching) {
    const FingerKinematics k = forward_kinematics(finger_, q_start);
    const Vec2 n_W = rotate(X_WO_.theta, model_.curve->inward_normal(state_.contacts[fi_].u));
    std::vector<Joints> lift;
    if (!straight_segment(finger_, k.tip_centre(), k.tip_centre() - gait_.lift * n_W, k.phi[2],
                          elbow_of(q_start), gait_.samples, lift))
      return fail(FailureKind::unreachable, who_ + ": the lift leaves the finger's workspace");
    FINGERGAIT_DEMAND(!lift.empty());
    for (auto& q : lift) {
      if (!into_limits(finger_, q)) return within_limits(q, "the lift");
      const ClearanceReport c = clearance_at(q, true);
      if (!(c.clearance > 0.0))
        return fail(FailureKind::interference,
                    who_ + ": the lift interferes (" + to_string(c.closest) + ")");
      motion_.q.push_back(q);
      motion_.clearance.push_back(c.clearance);
    }
    q_lifted_ = lift.back();
  }
  motion_.lift_samples = static_cast<int>(motion_.q.size());
  return true;
}

// The target: the posture above the new contact the engine chooses (placement.h), or the
// parking joints, clear.
bool GaitPlan::choose_target() {
  if (!gait_.target.u) {
    q_goal_ = *gait_.target.joints;
    if (!within_limits(q_goal_, "the parking posture")) return false;
    const ClearanceReport c = clearance_at(q_goal_, false);
    if (!(c.clearance > 0.0))
      return fail(FailureKind::interference,
                  who_ + ": the parking posture interferes (" + to_string(c.closest) + ")");
    return true;
  }
  const double u = *gait_.target.u;
  std::vector<bool> others = touching_mask(state_);
  others[fi_] = false;
  const auto choice = choose_posture(model_, checker_, X_WO_, state_.q, others, f_, u, gait_.target,
                                     Approach{gait_.lift, gait_.samples});
  if (!choice)
    return fail(FailureKind::unreachable,
                who_ + ": " + unreachable_target_message(f_, u, gait_.target, gait_.lift, X_WO_));
  if (!(choice->clearance > 0.0))
    return fail(FailureKind::interference,
                who_ + ": every posture at the target u = " + format_double(u) +
                    " interferes (the least bad: " + to_string(choice->closest) + ", clearance " +
                    format_double(choice->clearance) + "); another target may help");
  q_goal_ = choice->posture.q_above;
  approach_ = choice->posture.approach;
  motion_.landing = choice->posture.contact;
  return true;
}

// The clear posture that puts the tip centre at c_W, among link 3 angles φ_3 = 2πk/72 and
// both elbows, nearest `previous` in joint space (joint_distance); none when every one is
// out of reach or interferes.
std::optional<Joints> GaitPlan::nearest_clear_posture(const Vec2& c_W, const Joints& previous) {
  std::optional<Joints> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int step = 0; step < 72; ++step) {
    for (auto q : inverse_kinematics(finger_, c_W, step * (kTwoPi / 72.0))) {
      if (!into_limits(finger_, q)) continue;
      const double d = joint_distance(previous, q);
      if (d < best_distance && clearance_at(q, false).clearance > 0.0) {
        best = q;
        best_distance = d;
      }
    }
  }
  return best;
}

// Via points: the given via joints, then each tip position p_O (object frame) as the clear
// posture nearest the one before (from the lifted posture); every via posture clear.
bool GaitPlan::via_postures() {
  via_ = gait_.via_joints;
  for (std::size_t k = 0; k < via_.size(); ++k)
    if (!within_limits(via_[k], ("via posture " + std::to_string(k)).c_str())) return false;
  Joints previous = q_lifted_;
  for (std::size_t k = 0; k < gait_.via.size(); ++k) {
    const std::optional<Joints> best =
        nearest_clear_posture(transform(X_WO_, gait_.via[k]), previous);
    if (!best)
      return fail(FailureKind::unreachable,
                  who_ + ": via[" + std::to_string(k) + "] (" + format_double(gait_.via[k].x()) +
                      ", " + format_double(gait_.via[k].y()) +
                      ") in the object frame is out of reach or interferes in every posture");
    via_.push_back(*best);
    previous = *best;
  }
  for (std::size_t k = 0; k < via_.size(); ++k) {
    const ClearanceReport c = clearance_at(via_[k], false);
    if (!(c.clearance > 0.0))
      return fail(FailureKind::interference, who_ + ": via posture " + std::to_string(k) +
                                                 " interferes (" + to_string(c.closest) + ")");
  }
  return true;
}

// The transfer's ends, the lifted posture and the one above the target, clear in free space.
bool GaitPlan::transfer_ends_clear() {
  const ClearanceReport c = clearance_at(q_lifted_, false);
  if (!(c.clearance > 0.0))
    return fail(FailureKind::interference, who_ + ": the lifted posture interferes (" +
                                               to_string(c.closest) + ")" + kTransferHelp);
  const ClearanceReport g = clearance_at(q_goal_, false);
  if (!(g.clearance > 0.0))
    return fail(FailureKind::interference, who_ + ": the posture above the target interferes (" +
                                               to_string(g.closest) + ")" + kTransferHelp);
  return true;
}

// The transfer path's request: from the lifted posture through the via postures to the goal.
GaitPathRequest GaitPlan::transfer_request() const {
  GaitPathRequest request;
  request.finger = f_;
  request.X_WO = X_WO_;
  request.q = state_.q;
  request.touching = touching_mask(state_);
  request.q_from = q_lifted_;
  request.q_to = q_goal_;
  request.via = via_;
  request.samples = gait_.samples;
  request.seed = gait_.seed;
  return request;
}

// The margin the transfer keeps: the rolls' clearance threshold, or half the ends' clearance
// where that is less (a direct line and RRT-Connect's shortened paths otherwise graze the
// obstacles), margin = min(threshold, ½ min over the ends and via postures). The ends'
// clearance is the moving finger's own: another pair may sit at the threshold where a roll
// stopped.
double GaitPlan::transfer_margin() {
  double ends = std::min(own_clearance(q_lifted_), own_clearance(q_goal_));
  for (const auto& q : via_) ends = std::min(ends, own_clearance(q));
  return std::min(model_.clearance_threshold, 0.5 * ends);
}

// The tries, in order: the direct line and then a planned path with the margin, then both
// with any positive clearance; the first found. A hand that follows its path to within a few
// millimetres (a servo's lag, MuJoCo's replay: tests/mujoco/) must not graze another finger.
GaitPathResult GaitPlan::find_transfer_path(GaitPathRequest& request, double margin) {
  const long iterations = request.max_iterations;
  GaitPathResult path;
  for (const double min_clearance : {std::max(margin, 0.0), 0.0})
    for (const long tries : {0L, iterations}) {
      if (path.found) break;
      request.min_clearance = min_clearance;
      request.max_iterations = tries;
      path = plan_gait_path(model_, checker_, request);
      out_.clearance_queries += path.checks;
      motion_.planner_iterations += path.iterations;
    }
  return path;
}

// Transfer through free space: the direct line or else a planned path (gait_path.h), each
// sample's clearance recorded.
bool GaitPlan::transfer() {
  if (!transfer_ends_clear()) return false;
  GaitPathRequest request = transfer_request();
  const double margin = transfer_margin();
  const GaitPathResult path = find_transfer_path(request, margin);
  if (!path.found)
    return fail(FailureKind::interference,
                who_ + ": no interference-free path found (segment " +
                    std::to_string(path.failed_segment + 1) + " of " +
                    std::to_string(via_.size() + 1) + ", RRT-Connect gave up after " +
                    std::to_string(path.iterations) + " iterations): blocked most by " +
                    path.blocker + ", closest approach " + format_double(path.closest_approach) +
                    kTransferHelp);
  motion_.direct_transfer = path.direct;
  for (const auto& q : path.path) {
    motion_.q.push_back(q);
    motion_.clearance.push_back(clearance_at(q, false).clearance);
  }
  motion_.transfer_samples = static_cast<int>(path.path.size());
  return true;
}

// Approach: down along the new contact's normal; every sample clear.
bool GaitPlan::approach() {
  for (const auto& q : approach_) {
    const ClearanceReport c = clearance_at(q, true);
    if (!(c.clearance > 0.0))
      return fail(FailureKind::interference,
                  who_ + ": the approach interferes (" + to_string(c.closest) + ")");
    motion_.q.push_back(q);
    motion_.clearance.push_back(c.clearance);
  }
  return true;
}

}  // namespace

GaitOutcome plan_gait(const Model& model, const InterferenceChecker& checker, const State& state,
                      const GaitPhase& gait) {
  if (gait.finger < 0 || static_cast<std::size_t>(gait.finger) >= model.fingers.size())
    throw std::invalid_argument("plan_gait: finger " + std::to_string(gait.finger) +
                                " is not a finger of the model");
  return GaitPlan(model, checker, state, gait).run();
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
  FINGERGAIT_DEMAND(std::is_sorted(tau.begin(), tau.end()) && (tau.empty() || tau.front() >= 0.0));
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
