// Tests the gait transfer path planner: the direct line, RRT-Connect around a finger, vias,
// failure, determinism.
#include "gait_path.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "fingergait/sim/hand.h"
#include "support/three_finger_disk.h"

namespace fingergait::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

using Joints = std::array<double, 3>;

Model three_fingers() { return test_support::three_finger_disk(); }

// Finger 1 (index 0, base (0, 7), pointing down) swings straight, by its first joint, from
// q_1 = −0.9 to 0.9: its tip sweeps the arc of radius 5.5 about the base, through (0, 1.5).
// The object sits at (0, −6), clear of the sweep. Finger 2 is parked pointing away (q_1 = π).
// Finger 3 (base (6.06, −3.5)) either parked too or stretched straight at q_1 = −0.5: then its
// tip, near (3.2, 1.2), is 1.1 from the arc where finger 1's tip passes at q_1 ≈ 0.5 (two
// tip radii are 1.4), and its links lie across the sweep: the straight joint-space line is
// blocked.
const Pose2 kObject{Vec2(0.0, -6.0), 0.0};
const Joints kParked{kPi, 0.0, 0.0};
const Joints kBlocking{-0.5, 0.0, 0.0};
const Joints kFrom{-0.9, 0.0, 0.0};
const Joints kTo{0.9, 0.0, 0.0};

GaitPathRequest request(const Joints& finger3, const Joints& from, const Joints& to) {
  GaitPathRequest r;
  r.finger = 0;
  r.X_WO = kObject;
  r.q = {from, kParked, finger3};
  r.touching = {false, false, false};
  r.q_from = from;
  r.q_to = to;
  return r;
}

ClearanceReport clearance_of(const InterferenceChecker& checker, const GaitPathRequest& r,
                             const Joints& q) {
  auto all = r.q;
  all[static_cast<std::size_t>(r.finger)] = q;
  auto touching = r.touching;
  touching[static_cast<std::size_t>(r.finger)] = false;
  return checker.check_finger(r.finger, r.X_WO, all, touching);
}

// Every sample valid with the clearance reported, every step below max_step (free joints
// compared the short way round), the last sample exactly q_to.
void expect_valid_path(const InterferenceChecker& checker, const GaitPathRequest& r,
                       const GaitPathResult& res, double max_step) {
  ASSERT_TRUE(res.found);
  ASSERT_FALSE(res.path.empty());
  ASSERT_EQ(res.path.size(), res.clearance.size());
  Joints prev = r.q_from;
  for (std::size_t k = 0; k < res.path.size(); ++k) {
    SCOPED_TRACE("sample " + std::to_string(k));
    const ClearanceReport c = clearance_of(checker, r, res.path[k]);
    EXPECT_GT(c.clearance, r.min_clearance) << to_string(c.closest);
    EXPECT_EQ(c.clearance, res.clearance[k]);
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_LT(std::fabs(std::remainder(res.path[k][j] - prev[j], kTwoPi)), max_step);
      // Unwrapped: no 2π jumps before the exact q_to.
      if (k + 1 < res.path.size()) {
        EXPECT_LT(std::fabs(res.path[k][j] - prev[j]), kPi);
      }
    }
    prev = res.path[k];
  }
  EXPECT_EQ(std::memcmp(res.path.back().data(), r.q_to.data(), sizeof(Joints)), 0);
}

// FNV-1a over the path's and the clearances' bytes (printed, to compare processes).
std::uint64_t hash_of(const GaitPathResult& r) {
  std::uint64_t h = 1469598103934665603ULL;
  auto add = [&](const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 1099511628211ULL;
  };
  add(r.path.data(), r.path.size() * sizeof(Joints));
  add(r.clearance.data(), r.clearance.size() * sizeof(double));
  return h;
}

bool identical(const GaitPathResult& a, const GaitPathResult& b) {
  if (a.path.size() != b.path.size() || a.clearance.size() != b.clearance.size()) return false;
  return a.found == b.found && a.direct == b.direct && a.iterations == b.iterations &&
         a.checks == b.checks && a.failed_segment == b.failed_segment && a.blocker == b.blocker &&
         std::memcmp(&a.closest_approach, &b.closest_approach, sizeof(double)) == 0 &&
         std::memcmp(a.path.data(), b.path.data(), a.path.size() * sizeof(Joints)) == 0 &&
         std::memcmp(a.clearance.data(), b.clearance.data(), a.clearance.size() * sizeof(double)) ==
             0;
}

TEST(GaitPath, ClearDirectLineIsTheLineAtSamples) {
  Model model = three_fingers();
  // Joint 3 also crosses ±π the short way (3.0 → −3.0 moves by 2π − 6): link 3 folded back
  // over link 2, which only a hand without self-interference allows.
  set_self_interference(model, false);
  const InterferenceChecker checker(model);
  for (const Joints& to : {kTo, Joints{0.9, 0.2, -3.0}}) {
    GaitPathRequest r = request(kParked, Joints{kFrom[0], kFrom[1], to[2] == -3.0 ? 3.0 : 0.0}, to);
    const GaitPathResult res = plan_gait_path(model, checker, r);
    ASSERT_TRUE(res.found);
    EXPECT_TRUE(res.direct);
    EXPECT_EQ(res.iterations, 0);
    ASSERT_EQ(res.path.size(), static_cast<std::size_t>(r.samples));
    for (int k = 1; k < r.samples; ++k) {
      const double s = static_cast<double>(k) / r.samples;
      for (std::size_t j = 0; j < 3; ++j) {
        EXPECT_EQ(res.path[k - 1][j],
                  r.q_from[j] + s * std::remainder(r.q_to[j] - r.q_from[j], kTwoPi));
      }
    }
    EXPECT_EQ(std::memcmp(res.path.back().data(), r.q_to.data(), sizeof(Joints)), 0);
    // Checked densely: at least every `resolution` of the largest joint motion (1.8 rad).
    EXPECT_GE(res.checks, static_cast<long>(std::ceil(1.8 / r.resolution)));
    for (std::size_t k = 0; k < res.path.size(); ++k) {
      EXPECT_EQ(res.clearance[k], clearance_of(checker, r, res.path[k]).clearance);
    }
  }
}

TEST(GaitPath, BlockedLineIsPlannedAroundTheFinger) {
  const Model model = three_fingers();
  const InterferenceChecker checker(model);
  const GaitPathRequest r = request(kBlocking, kFrom, kTo);
  // The straight line is blocked by finger 3 (and by nothing else).
  int blocked = 0;
  for (int k = 1; k < 200; ++k) {
    Joints q{};
    for (std::size_t j = 0; j < 3; ++j) q[j] = kFrom[j] + k / 200.0 * (kTo[j] - kFrom[j]);
    const ClearanceReport c = clearance_of(checker, r, q);
    if (c.clearance <= 0.0) {
      ++blocked;
      EXPECT_NE(to_string(c.closest).find("finger 3"), std::string::npos) << to_string(c.closest);
    }
  }
  EXPECT_GT(blocked, 10);

  const GaitPathResult res = plan_gait_path(model, checker, r);
  EXPECT_FALSE(res.direct);
  EXPECT_GT(res.iterations, 0);
  expect_valid_path(checker, r, res, 2 * r.resolution);
  std::printf("RRT-Connect: %ld iterations, %ld checks, %zu samples\n", res.iterations, res.checks,
              res.path.size());
}

TEST(GaitPath, ViaPosturesArePassedInOrder) {
  const Model model = three_fingers();
  const InterferenceChecker checker(model);
  // Curl over finger 3's tip: up and bent, across, down again.
  GaitPathRequest r = request(kBlocking, kFrom, kTo);
  r.via = {{-0.4, 1.2, 1.0}, {0.6, 1.2, 1.0}};
  for (const Joints& v : r.via) ASSERT_GT(clearance_of(checker, r, v).clearance, 0.0);
  const GaitPathResult res = plan_gait_path(model, checker, r);
  // A direct segment moves by at most 1.2 rad per joint in `samples` steps.
  expect_valid_path(checker, r, res, std::max(2 * r.resolution, 1.2 / r.samples + 1e-12));
  std::size_t next = 0;
  for (const Joints& q : res.path) {
    if (next < r.via.size() && std::memcmp(q.data(), r.via[next].data(), sizeof(Joints)) == 0) {
      ++next;
    }
  }
  EXPECT_EQ(next, r.via.size());
  // Each segment ends at its via posture: one of them is direct (3 segments, at least
  // `samples` samples each when direct).
  EXPECT_GE(res.path.size(), 2u * static_cast<std::size_t>(r.samples));
}

TEST(GaitPath, ImpossibleTransferIsReportedNotThrown) {
  // No iterations at all on the blocked line.
  {
    const Model model = three_fingers();
    const InterferenceChecker checker(model);
    GaitPathRequest r = request(kBlocking, kFrom, kTo);
    r.max_iterations = 0;
    GaitPathResult res;
    ASSERT_NO_THROW(res = plan_gait_path(model, checker, r));
    EXPECT_FALSE(res.found);
    EXPECT_TRUE(res.path.empty());
    EXPECT_EQ(res.failed_segment, 0);
    EXPECT_EQ(res.iterations, 0);
    EXPECT_EQ(res.blocker.rfind("finger 1 ", 0), 0u) << res.blocker;
    EXPECT_NE(res.blocker.find(" / finger 3 "), std::string::npos) << res.blocker;
    EXPECT_EQ(res.closest_approach, 0.0);
  }
  // Finger 1 kept straight by its limits (joints 2 and 3 within ±0.1) and joint 1 within
  // ±1.5: it cannot curl over finger 3's tip nor swing the long way round, so no path
  // exists; RRT-Connect spends every iteration and the failure names the pair.
  Model model = three_fingers();
  model.fingers[0].limits = {JointLimits{-1.5, 1.5}, JointLimits{-0.1, 0.1},
                             JointLimits{-0.1, 0.1}};
  const InterferenceChecker checker(model);
  GaitPathRequest r = request(kBlocking, kFrom, kTo);
  r.max_iterations = 1500;
  GaitPathResult res;
  ASSERT_NO_THROW(res = plan_gait_path(model, checker, r));
  EXPECT_FALSE(res.found);
  EXPECT_FALSE(res.direct);
  EXPECT_EQ(res.failed_segment, 0);
  EXPECT_EQ(res.iterations, r.max_iterations);
  EXPECT_EQ(res.blocker.rfind("finger 1 ", 0), 0u) << res.blocker;
  EXPECT_NE(res.blocker.find(" / finger 3 "), std::string::npos) << res.blocker;
  EXPECT_EQ(res.closest_approach, 0.0);
  std::printf("enclosed: %ld iterations, %ld checks, blocked most by %s\n", res.iterations,
              res.checks, res.blocker.c_str());
  // With a via posture first, the second segment is the one that fails.
  r.via = {{-0.5, 0.05, -0.05}};
  r.max_iterations = 200;
  const GaitPathResult second = plan_gait_path(model, checker, r);
  EXPECT_FALSE(second.found);
  EXPECT_EQ(second.failed_segment, 1);
  // Out of its limits, q_from is itself invalid.
  r.q_from = {-0.9, 0.2, 0.0};
  EXPECT_THROW(plan_gait_path(model, checker, r), std::invalid_argument);
}

TEST(GaitPath, SameRequestSameBitsAfterOtherCalls) {
  const Model model = three_fingers();
  const InterferenceChecker checker(model);
  GaitPathRequest r = request(kBlocking, kFrom, kTo);
  const GaitPathResult first = plan_gait_path(model, checker, r);
  ASSERT_TRUE(first.found);
  // Other requests in between: other seeds, another line, a failure.
  GaitPathRequest other = r;
  other.seed = 2;
  const GaitPathResult second_seed = plan_gait_path(model, checker, other);
  expect_valid_path(checker, other, second_seed, 2 * other.resolution);
  other.seed = 99;
  other.max_iterations = 2;
  (void)plan_gait_path(model, checker, other);
  (void)plan_gait_path(model, checker, request(kParked, kFrom, kTo));
  const GaitPathResult again = plan_gait_path(model, checker, r);
  EXPECT_TRUE(identical(first, again));
  // A fresh checker gives the same too.
  const InterferenceChecker fresh(model);
  EXPECT_TRUE(identical(first, plan_gait_path(model, fresh, r)));
  std::printf(
      "seed 1: %zu samples, %ld iterations, hash %016llx; seed 2: %zu samples, %ld "
      "iterations, hash %016llx\n",
      first.path.size(), first.iterations, static_cast<unsigned long long>(hash_of(first)),
      second_seed.path.size(), second_seed.iterations,
      static_cast<unsigned long long>(hash_of(second_seed)));
  EXPECT_NE(hash_of(first), hash_of(second_seed));
  // The same bits in every process and build (-O0 or -O2): the committed value, re-blessed on
  // purpose when the planner or the checker changes (the new value is printed above).
  EXPECT_EQ(hash_of(first), 0xceda0237a007761cULL);

  // Two threads at once, each on its own request.
  GaitPathResult a;
  GaitPathResult b;
  GaitPathRequest r2 = r;
  r2.seed = 2;
  std::thread ta([&] { a = plan_gait_path(model, checker, r); });
  std::thread tb([&] { b = plan_gait_path(model, checker, r2); });
  ta.join();
  tb.join();
  EXPECT_TRUE(identical(first, a));
  EXPECT_TRUE(identical(second_seed, b));
}

TEST(GaitPath, InvalidPosturesAndSizesThrow) {
  const Model model = three_fingers();
  const InterferenceChecker checker(model);
  // q_1 = 0.5 puts finger 1's tip on finger 3's.
  EXPECT_THROW(plan_gait_path(model, checker, request(kBlocking, Joints{0.5, 0.0, 0.0}, kTo)),
               std::invalid_argument);
  EXPECT_THROW(plan_gait_path(model, checker, request(kBlocking, kFrom, Joints{0.5, 0.0, 0.0})),
               std::invalid_argument);
  GaitPathRequest via = request(kBlocking, kFrom, kTo);
  via.via = {{0.5, 0.0, 0.0}};
  EXPECT_THROW(plan_gait_path(model, checker, via), std::invalid_argument);
  GaitPathRequest sizes = request(kBlocking, kFrom, kTo);
  sizes.touching.pop_back();
  EXPECT_THROW(plan_gait_path(model, checker, sizes), std::invalid_argument);
  sizes = request(kBlocking, kFrom, kTo);
  sizes.q.pop_back();
  EXPECT_THROW(plan_gait_path(model, checker, sizes), std::invalid_argument);
  sizes = request(kBlocking, kFrom, kTo);
  sizes.finger = 3;
  EXPECT_THROW(plan_gait_path(model, checker, sizes), std::invalid_argument);
}

}  // namespace
}  // namespace fingergait::sim
