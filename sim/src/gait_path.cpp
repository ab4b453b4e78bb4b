#include "gait_path.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "fingergait/core/io.h"
#include "fingergait/sim/hand.h"

namespace fingergait::sim {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using Joints = std::array<double, 3>;
using Limits = std::array<std::optional<JointLimits>, 3>;

constexpr double kInf = std::numeric_limits<double>::infinity();

// OMPL prints through a process-wide handler; it is silenced once, before the first plan.
void silence_ompl() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::msg::noOutputHandler();
  });
}

// A double in [0, 1) from the top 53 bits of one draw (the same on every platform, unlike
// std::uniform_real_distribution).
double unit(std::mt19937_64& gen) { return static_cast<double>(gen() >> 11) * 0x1.0p-53; }

// The straight joint-space motion from a to b: a free joint the short way round, a limited
// one by b − a (it stays within the limits when a and b do).
Joints step(const Limits& limits, const Joints& a, const Joints& b) {
  Joints d{};
  for (std::size_t j = 0; j < 3; ++j) {
    d[j] = limits[j] ? b[j] - a[j] : std::remainder(b[j] - a[j], kTwoPi);
  }
  return d;
}

Joints along(const Joints& a, const Joints& d, double s) {
  return Joints{a[0] + s * d[0], a[1] + s * d[1], a[2] + s * d[2]};
}

double largest(const Joints& d) {
  return std::max({std::fabs(d[0]), std::fabs(d[1]), std::fabs(d[2])});
}

// The number of equal steps of at most `resolution` rad per joint (at least 1).
long steps_for(const Joints& d, double resolution) {
  const double n = std::ceil(largest(d) / resolution);
  return std::max(1L, static_cast<long>(std::min(n, 1e9)));
}

// The moving finger's state validity: its clearance against the object (its tip included)
// and the other fingers, above min_clearance. Counts the checks and, per segment, the
// closest pair of every rejected state and the smallest clearance among them.
class Validity {
 public:
  Validity(const InterferenceChecker& checker, const GaitPathRequest& request)
      : checker_(checker),
        finger_(request.finger),
        X_WO_(request.X_WO),
        min_clearance_(request.min_clearance),
        q_(request.q),
        touching_(request.touching) {
    touching_[static_cast<std::size_t>(finger_)] = false;
  }

  ClearanceReport report(const Joints& q) {
    q_[static_cast<std::size_t>(finger_)] = q;
    ++checks_;
    return checker_.check_finger(finger_, X_WO_, q_, touching_);
  }

  // Whether q is valid; its clearance in *clearance when given.
  bool valid(const Joints& q, double* clearance = nullptr) {
    const ClearanceReport r = report(q);
    if (clearance) *clearance = r.clearance;
    if (r.clearance > min_clearance_) return true;
    closest_approach_ = std::min(closest_approach_, r.clearance);
    const auto it = std::find_if(tally_.begin(), tally_.end(),
                                 [&](const auto& entry) { return entry.first == r.closest; });
    if (it == tally_.end()) {
      tally_.emplace_back(r.closest, 1);
    } else {
      ++it->second;
    }
    return false;
  }

  void begin_segment() {
    tally_.clear();
    closest_approach_ = kInf;
  }
  long checks() const { return checks_; }
  double min_clearance() const { return min_clearance_; }
  // The pair that rejected the most states of the segment (ties: the one met first).
  std::string blocker() const {
    const std::pair<std::optional<BodyPair>, long>* best = nullptr;
    for (const auto& entry : tally_) {
      if (!best || entry.second > best->second) best = &entry;
    }
    return best ? to_string(best->first) : std::string();
  }
  double closest_approach() const {
    return std::isfinite(closest_approach_) ? std::max(0.0, closest_approach_) : 0.0;
  }

 private:
  const InterferenceChecker& checker_;
  int finger_;
  Pose2 X_WO_;
  double min_clearance_;
  std::vector<Joints> q_;
  std::vector<bool> touching_;
  long checks_ = 0;
  std::vector<std::pair<std::optional<BodyPair>, long>> tally_;
  double closest_approach_ = kInf;
};

// Samples of one segment, appended to the result when the segment succeeds.
struct Samples {
  std::vector<Joints> q;
  std::vector<double> clearance;
};

// The direct line a → b: validated at the output points k/samples (k = 1 … samples − 1; b
// itself is known valid with clearance clearance_b) and, when they are farther apart than
// `resolution`, at i/dense, dense = the steps of `resolution`, in increasing order along the
// line, stopping at the first invalid state.
bool direct_line(const Limits& limits, const Joints& a, const Joints& b, double clearance_b,
                 int samples, double resolution, Validity& validity, Samples& out) {
  const Joints d = step(limits, a, b);
  const long n = samples;
  const long dense = std::max(steps_for(d, resolution), n);  // n: the output points suffice
  long k = 1;                                                // next output point k/n
  long i = 1;                                                // next dense point i/dense
  while (k < n || i < dense) {
    // The nearer of k/n and i/dense (equal fractions are one state).
    const bool output = k < n && (i >= dense || k * dense <= i * n);
    if (output && i < dense && k * dense == i * n) ++i;
    if (output) {
      const Joints q = along(a, d, static_cast<double>(k) / static_cast<double>(n));
      double c = 0.0;
      if (!validity.valid(q, &c)) return false;
      out.q.push_back(q);
      out.clearance.push_back(c);
      ++k;
    } else {
      if (!validity.valid(along(a, d, static_cast<double>(i) / static_cast<double>(dense)))) {
        return false;
      }
      ++i;
    }
  }
  out.q.push_back(b);
  out.clearance.push_back(clearance_b);
  return true;
}

// The straight piece from `from` (the path's value so far) towards `to`, sampled at
// `resolution`; the last sample is `to` itself (clearance_to known) when exact_end, else
// from + the whole motion. False at the first invalid sample.
bool straight_piece(const Limits& limits, const Joints& from, const Joints& to, bool exact_end,
                    double clearance_to, double resolution, Validity& validity, Samples& out) {
  const Joints d = step(limits, from, to);
  const long n = steps_for(d, resolution);
  const std::size_t mark = out.q.size();
  for (long k = 1; k <= n; ++k) {
    if (k == n && exact_end) {
      out.q.push_back(to);
      out.clearance.push_back(clearance_to);
      break;
    }
    const Joints q = along(from, d, static_cast<double>(k) / static_cast<double>(n));
    double c = 0.0;
    if (!validity.valid(q, &c)) {
      out.q.resize(mark);
      out.clearance.resize(mark);
      return false;
    }
    out.q.push_back(q);
    out.clearance.push_back(c);
  }
  return true;
}

// OMPL's state sampler, drawing from the segment's generator: a free joint uniform in
// [−π, π), a limited one uniform in [lower, upper]; near and Gaussian samples (which
// RRT-Connect does not use) per joint, then brought into bounds.
class JointSampler final : public ob::StateSampler {
 public:
  JointSampler(const ob::StateSpace* space, std::mt19937_64& gen, const Limits& limits)
      : ob::StateSampler(space), gen_(gen), limits_(limits) {}

  void sampleUniform(ob::State* state) override {
    for (std::size_t j = 0; j < 3; ++j) set(state, j, uniform_joint(j));
    space_->enforceBounds(state);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    for (std::size_t j = 0; j < 3; ++j) {
      set(state, j, get(near, j) + distance * (2.0 * unit(gen_) - 1.0));
    }
    space_->enforceBounds(state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    for (std::size_t j = 0; j < 3; ++j) {
      // Box–Muller on two draws.
      const double u1 = 1.0 - unit(gen_);
      const double u2 = unit(gen_);
      const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(kTwoPi * u2);
      set(state, j, get(mean, j) + std_dev * z);
    }
    space_->enforceBounds(state);
  }

 private:
  double get(const ob::State* state, std::size_t j) const {
    const auto* c = state->as<ob::CompoundState>();
    const unsigned idx = static_cast<unsigned>(j);
    return limits_[j] ? c->as<ob::RealVectorStateSpace::StateType>(idx)->values[0]
                      : c->as<ob::SO2StateSpace::StateType>(idx)->value;
  }
  double uniform_joint(std::size_t j) {
    const double u = unit(gen_);
    if (limits_[j]) return limits_[j]->lower + (limits_[j]->upper - limits_[j]->lower) * u;
    return -kPi + kTwoPi * u;
  }
  void set(ob::State* state, std::size_t j, double v) const {
    auto* c = state->as<ob::CompoundState>();
    if (limits_[j]) {
      c->as<ob::RealVectorStateSpace::StateType>(static_cast<unsigned>(j))->values[0] = v;
    } else {
      c->as<ob::SO2StateSpace::StateType>(static_cast<unsigned>(j))->value = v;
    }
  }

  std::mt19937_64& gen_;
  Limits limits_;
};

// The finger's joint space: SO(2) per free joint, [lower, upper] per limited one.
std::shared_ptr<ob::CompoundStateSpace> joint_space(const Limits& limits) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  for (std::size_t j = 0; j < 3; ++j) {
    if (limits[j]) {
      auto r = std::make_shared<ob::RealVectorStateSpace>(1);
      r->setBounds(limits[j]->lower, limits[j]->upper);
      space->addSubspace(r, 1.0);
    } else {
      space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
    }
  }
  return space;
}

Joints joints_of(const Limits& limits, const ob::State* state) {
  const auto* c = state->as<ob::CompoundState>();
  Joints q{};
  for (std::size_t j = 0; j < 3; ++j) {
    const unsigned idx = static_cast<unsigned>(j);
    q[j] = limits[j] ? c->as<ob::RealVectorStateSpace::StateType>(idx)->values[0]
                     : c->as<ob::SO2StateSpace::StateType>(idx)->value;
  }
  return q;
}

void set_joints(const Limits& limits, const ob::StateSpace& space, const Joints& q,
                ob::State* state) {
  auto* c = state->as<ob::CompoundState>();
  for (std::size_t j = 0; j < 3; ++j) {
    const unsigned idx = static_cast<unsigned>(j);
    if (limits[j]) {
      c->as<ob::RealVectorStateSpace::StateType>(idx)->values[0] = q[j];
    } else {
      c->as<ob::SO2StateSpace::StateType>(idx)->value = std::remainder(q[j], kTwoPi);
    }
  }
  space.enforceBounds(state);
}

// RRT-Connect from a to b; the path's states (a and b themselves at its ends), or none after
// max_iterations iterations. `iterations` counts them.
std::optional<std::vector<Joints>> rrt_connect(const Limits& limits, const Joints& a,
                                               const Joints& b, const GaitPathRequest& request,
                                               int segment, Validity& validity, long& iterations) {
  auto space = joint_space(limits);
  std::seed_seq seq{request.seed, static_cast<std::uint32_t>(segment)};
  std::mt19937_64 gen(seq);
  space->setStateSamplerAllocator([&gen, limits](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<JointSampler>(s, gen, limits);
  });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [&validity, &limits](const ob::State* s) { return validity.valid(joints_of(limits, s)); });
  // Motions are checked in max_j ⌈|Δq_j| / (fraction · extent_j)⌉ steps (OMPL's compound
  // space takes the largest count over its components): fraction = resolution / the largest
  // joint extent keeps every joint's step at most `resolution`.
  double extent = 0.0;
  for (std::size_t j = 0; j < 3; ++j) {
    extent = std::max(extent, limits[j] ? limits[j]->upper - limits[j]->lower : kPi);
  }
  si->setStateValidityCheckingResolution(std::min(request.resolution / extent, 0.5));
  si->setup();

  ob::ScopedState<> start(space);
  ob::ScopedState<> goal(space);
  set_joints(limits, *space, a, start.get());
  set_joints(limits, *space, b, goal.get());
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);

  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setProblemDefinition(pdef);
  // GNAT: exact nearest neighbours, as a linear scan finds them (the same tree, the same
  // path), in O(log n) rather than O(n) a query — a transfer's 20,000 iterations took seconds
  // of linear scans. Also sets the planner up.
  planner->setNearestNeighbors<ompl::NearestNeighborsGNATNoThreadSafety>();

  // Stop after max_iterations evaluations of the condition (one per RRT-Connect iteration).
  const long max_iterations = request.max_iterations;
  long used = 0;
  const ob::PlannerTerminationCondition ptc([&used, max_iterations] {
    if (used >= max_iterations) return true;
    ++used;
    return false;
  });
  const ob::PlannerStatus status = planner->solve(ptc);
  iterations += used;
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;

  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  std::vector<Joints> states;
  for (std::size_t k = 0; k < path->getStateCount(); ++k) {
    states.push_back(joints_of(limits, path->getState(static_cast<unsigned>(k))));
  }
  if (states.size() < 2) return std::nullopt;
  states.front() = a;
  states.back() = b;
  return states;
}

// The planner's path shortened greedily (from each kept state to the farthest later one
// whose straight line is valid at `resolution`) and resampled: samples after a, ending at b.
bool shortcut(const Limits& limits, const std::vector<Joints>& states, double clearance_b,
              double resolution, Validity& validity, Samples& out) {
  const std::size_t m = states.size() - 1;
  std::size_t i = 0;
  Joints at = states.front();
  while (i < m) {
    bool moved = false;
    for (std::size_t j = m; j > i; --j) {
      if (straight_piece(limits, at, states[j], j == m, clearance_b, resolution, validity, out)) {
        at = out.q.back();
        i = j;
        moved = true;
        break;
      }
    }
    if (!moved) return false;
  }
  return true;
}

void check_posture(const Limits& limits, const Joints& q, const std::string& what) {
  for (std::size_t j = 0; j < 3; ++j) {
    if (!std::isfinite(q[j])) {
      throw std::invalid_argument("plan_gait_path: " + what + " has a non-finite joint");
    }
    if (limits[j] && !(q[j] >= limits[j]->lower && q[j] <= limits[j]->upper)) {
      throw std::invalid_argument("plan_gait_path: " + what + " joint " + std::to_string(j + 1) +
                                  " = " + format_double(q[j]) + " is outside its limits");
    }
  }
}

}  // namespace

GaitPathResult plan_gait_path(const Model& model, const InterferenceChecker& checker,
                              const GaitPathRequest& request) {
  silence_ompl();
  const std::size_t nf = model.fingers.size();
  if (request.finger < 0 || static_cast<std::size_t>(request.finger) >= nf) {
    throw std::invalid_argument("plan_gait_path: no finger " + std::to_string(request.finger));
  }
  if (request.q.size() != nf || request.touching.size() != nf) {
    throw std::invalid_argument(
        "plan_gait_path: need one joint triple and one touching flag per finger (" +
        std::to_string(nf) + ")");
  }
  if (request.samples < 1) throw std::invalid_argument("plan_gait_path: samples must be >= 1");
  if (!(request.resolution > 0.0) || !std::isfinite(request.resolution)) {
    throw std::invalid_argument("plan_gait_path: resolution must be positive and finite");
  }
  if (!std::isfinite(request.min_clearance)) {
    throw std::invalid_argument("plan_gait_path: min_clearance must be finite");
  }
  const FingerModel& finger = model.fingers[static_cast<std::size_t>(request.finger)];
  const Limits limits{joint_range(finger, 0), joint_range(finger, 1), joint_range(finger, 2)};

  // The postures the path runs through, each valid.
  std::vector<Joints> targets;
  targets.push_back(request.q_from);
  targets.insert(targets.end(), request.via.begin(), request.via.end());
  targets.push_back(request.q_to);
  Validity validity(checker, request);
  std::vector<double> target_clearance;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const std::string what = t == 0                    ? std::string("q_from")
                             : t + 1 == targets.size() ? std::string("q_to")
                                                       : "via[" + std::to_string(t - 1) + "]";
    check_posture(limits, targets[t], what);
    const ClearanceReport r = validity.report(targets[t]);
    if (!(r.clearance > request.min_clearance)) {
      throw std::invalid_argument("plan_gait_path: " + what + " interferes (" +
                                  to_string(r.closest) + ", clearance " +
                                  format_double(r.clearance) + ")");
    }
    target_clearance.push_back(r.clearance);
  }

  // Segment by segment: the direct line, else RRT-Connect, shortened and resampled.
  GaitPathResult result;
  result.direct = true;
  for (std::size_t s = 0; s + 1 < targets.size(); ++s) {
    const Joints& a = targets[s];
    const Joints& b = targets[s + 1];
    const double clearance_b = target_clearance[s + 1];
    validity.begin_segment();
    Samples seg;
    bool ok =
        direct_line(limits, a, b, clearance_b, request.samples, request.resolution, validity, seg);
    if (!ok) {
      result.direct = false;
      seg = Samples{};
      const auto states =
          rrt_connect(limits, a, b, request, static_cast<int>(s), validity, result.iterations);
      ok = states && shortcut(limits, *states, clearance_b, request.resolution, validity, seg);
    }
    if (!ok) {
      result.found = false;
      result.direct = false;
      result.path.clear();
      result.clearance.clear();
      result.failed_segment = static_cast<int>(s);
      result.blocker = validity.blocker();
      result.closest_approach = validity.closest_approach();
      result.checks = validity.checks();
      return result;
    }
    result.path.insert(result.path.end(), seg.q.begin(), seg.q.end());
    result.clearance.insert(result.clearance.end(), seg.clearance.begin(), seg.clearance.end());
  }
  result.found = true;
  result.checks = validity.checks();
  return result;
}

}  // namespace fingergait::sim
