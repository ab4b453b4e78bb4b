// Tests sim/src/simulator.cpp: rolling against the epicycloid, convergence in rtol,
// determinism, the root-function events, finger gaits and failure handling.
#include "fingergait/sim/simulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/fc_surface.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/wrench.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/record/trajectory_csv.h"
#include "fingergait/sim/hand.h"
#include "support/test_paths.h"
#include "support/three_finger_disk.h"

namespace fingergait::sim {
namespace {

using record::load_scenario;
using record::trajectory_csv;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

Vec2 unit(double angle) { return Vec2(std::cos(angle), std::sin(angle)); }

// The shipped scenario: disk R = 2, two tips r = 0.7, a 60° turn about the centre in 1 s.
Scenario circle_roll() {
  const std::filesystem::path file =
      std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios/circle_roll.yaml";
  return load_scenario(file.lexically_normal().string());
}

RollPhase roll(double rotation_deg, double duration = 1.0) {
  RollPhase r;
  r.rotation = rotation_deg * kDeg;
  r.duration = duration;
  return r;
}

// A roll that stops, successfully, at its first event.
RollPhase roll_to_event(double rotation_deg) {
  RollPhase r = roll(rotation_deg);
  r.until = RollPhase::Until::event;
  return r;
}

std::vector<double> touching_u(const std::vector<Contact>& contacts) {
  std::vector<double> u;
  for (const Contact& c : contacts)
    if (c.touching) u.push_back(c.u);
  return u;
}

// Force closure of the contacts in touch, by the core test directly.
bool force_closed(const Model& model, const std::vector<Contact>& contacts) {
  const std::vector<double> u = touching_u(contacts);
  if (u.size() < 2) return false;
  return force_closure(grasp_map(*model.curve, u, model.mu));
}

// ---------------------------------------------------------------------------------------
// 1. Closed form: a circular tip rolling on a disk.

TEST(Simulator, CircleRollTracesAnEpicycloid) {
  const Scenario sc = circle_roll();
  const double R = 2.0, r = 0.7, k = (R + r) / r;
  ASSERT_EQ(sc.model.fingers.size(), 2u);
  ASSERT_EQ(sc.model.fingers[0].tip_radius, r);
  ASSERT_NEAR(sc.model.curve->point(0.3).norm(), R, 1e-15);

  const RunResult res = run_scenario(sc);
  ASSERT_FALSE(res.failure) << res.failure->what();
  const Trajectory& tr = res.trajectory;
  ASSERT_GT(tr.rows.size(), 20u);
  ASSERT_EQ(tr.events.size(), 1u);
  EXPECT_EQ(to_string(tr.events[0]), "end");
  EXPECT_EQ(tr.rows.back().t, 1.0);
  EXPECT_NEAR(tr.rows.back().X_WO.theta, 60.0 * kDeg, 1e-9);
  EXPECT_LT(tr.max_residual, 1e-8);  // below 1e-8 on the example

  const TrajectoryRow& first = tr.rows.front();
  for (std::size_t i = 0; i < 2; ++i) {
    const FingerModel& f = sc.model.fingers[i];
    const double u0 = first.contacts[i].u;
    const FingerKinematics k0 = forward_kinematics(f, first.q[i]);
    const double alpha0 = k0.phi[2] - first.X_WO.theta;
    // The tip's material point at the contact at t = 0, as an angle in link 3's frame.
    const Vec2 d0 = transform(first.X_WO, sc.model.curve->point(u0)) - k0.tip_centre();
    const double psi0 = std::atan2(d0.y(), d0.x()) - k0.phi[2];
    ASSERT_NEAR(d0.norm(), r, 1e-12);

    for (const TrajectoryRow& row : tr.rows) {
      SCOPED_TRACE("finger " + std::to_string(i + 1) + ", t = " + std::to_string(row.t));
      ASSERT_TRUE(row.contacts[i].touching);
      const double u = row.contacts[i].u;
      const FingerKinematics fk = forward_kinematics(f, row.q[i]);
      const Pose2 X_OW = inverse(row.X_WO);
      // The commanded motion: θ = 60° s(t), s the quintic profile; the centre stays put.
      const double s = row.t * row.t * row.t * (10.0 + row.t * (-15.0 + 6.0 * row.t));
      EXPECT_NEAR(row.X_WO.theta, 60.0 * kDeg * s, 1e-9);
      EXPECT_NEAR(row.X_WO.p.norm(), 0.0, 1e-9);
      // The tip centre on the offset circle of radius R + r, at polar angle u.
      const Vec2 c_O = transform(X_OW, fk.tip_centre());
      EXPECT_NEAR((c_O - (R + r) * unit(u)).norm(), 0.0, 1e-7);
      // The integrated rolling condition: the tip turns (R + r)/r times as fast as it goes
      // round, relative to the disk.
      const double alpha = fk.phi[2] - row.X_WO.theta;
      EXPECT_NEAR(alpha - alpha0, k * (u - u0), 1e-7);
      // The material point traces the epicycloid, turned by u0:
      //   x(φ) = (R + r) cos φ − r cos(kφ),  y(φ) = (R + r) sin φ − r sin(kφ),  φ = u − u0.
      const Vec2 p_O = transform(X_OW, fk.tip_centre() + r * unit(fk.phi[2] + psi0));
      const double phi = u - u0;
      const Vec2 epi((R + r) * std::cos(phi) - r * std::cos(k * phi),
                     (R + r) * std::sin(phi) - r * std::sin(k * phi));
      EXPECT_NEAR((p_O - rotate(u0, epi)).norm(), 0.0, 1e-7);
    }
    // The fingertip really rolled (the check above is not vacuous).
    EXPECT_GT(std::fabs(tr.rows.back().contacts[i].u - u0), 0.3);
  }
}

// ---------------------------------------------------------------------------------------
// 2. Convergence in rtol.

TEST(Simulator, TighteningRtolShrinksResidualAndEndPointError) {
  auto run_at = [](double rtol) {
    Scenario sc = circle_roll();
    sc.model.integrator.rtol = rtol;
    sc.model.integrator.atol = rtol * 1e-2;
    RunResult res = run_scenario(sc);
    EXPECT_FALSE(res.failure) << "rtol " << rtol;
    return res.trajectory;
  };
  const Trajectory ref = run_at(1e-12);
  const std::vector<double> rtols{1e-6, 1e-8, 1e-10};
  std::vector<double> residual, theta_err, u_err;
  for (const double rtol : rtols) {
    const Trajectory tr = run_at(rtol);
    ASSERT_EQ(tr.rows.back().t, 1.0);
    residual.push_back(tr.max_residual);
    theta_err.push_back(std::fabs(tr.rows.back().X_WO.theta - kPi / 3.0));
    double du = 0.0;
    for (std::size_t i = 0; i < 2; ++i)
      du = std::max(du, std::fabs(tr.rows.back().contacts[i].u - ref.rows.back().contacts[i].u));
    u_err.push_back(du);
  }
  for (const auto* errs : {&residual, &theta_err, &u_err}) {
    const std::vector<double>& e = *errs;
    SCOPED_TRACE(::testing::Message() << "errors " << e[0] << " " << e[1] << " " << e[2]);
    for (std::size_t j = 0; j + 1 < e.size(); ++j) EXPECT_LT(e[j + 1], e[j]);
    EXPECT_GT(e.front(), 10.0 * e.back());
  }
  // The error tracks the tolerance: within a couple of orders of magnitude of rtol.
  for (std::size_t j = 0; j < rtols.size(); ++j) {
    EXPECT_LT(residual[j], 100.0 * rtols[j]);
    EXPECT_LT(u_err[j], 100.0 * rtols[j]);
  }
}

// ---------------------------------------------------------------------------------------
// 3. Determinism.

TEST(Simulator, SameScenarioTwiceGivesIdenticalCsv) {
  const std::string a = trajectory_csv(run_scenario(circle_roll()).trajectory, 2);
  const std::string b = trajectory_csv(run_scenario(circle_roll()).trajectory, 2);
  EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 20);
  EXPECT_EQ(a, b);
}

// ---------------------------------------------------------------------------------------
// 4. Events: each root function ends the roll where it should.

// circle_roll with the ellipse (3.2 cos u, 2 sin u) instead of the disk, turned by 90°:
// the contacts roll off the axes until the line between them leaves a friction cone.
Scenario ellipse_roll(RollPhase::Until until = RollPhase::Until::event) {
  Scenario sc = circle_roll();
  sc.model.curve = make_ellipse(3.2, 2.0);
  sc.phases = {roll(90.0)};
  std::get<RollPhase>(sc.phases[0]).until = until;
  return sc;
}

TEST(Simulator, RollEndsWhereForceClosureIsLost) {
  const Scenario sc = ellipse_roll();
  const RunResult res = run_scenario(sc);
  ASSERT_FALSE(res.failure) << res.failure->what();
  const Trajectory& tr = res.trajectory;
  ASSERT_EQ(tr.events.size(), 1u);
  EXPECT_EQ(to_string(tr.events[0]), "fc_lost");
  ASSERT_GE(tr.rows.size(), 3u);
  const TrajectoryRow& at = tr.rows.back();
  const TrajectoryRow& before = tr.rows[tr.rows.size() - 2];
  EXPECT_EQ(tr.events[0].t, at.t);
  EXPECT_GT(at.t, 0.1);
  EXPECT_LT(at.t, 0.99);
  EXPECT_LT(at.X_WO.theta, 89.0 * kDeg);

  // Force closure just before, not at the event, by the log and by the core test.
  EXPECT_TRUE(before.fc);
  EXPECT_TRUE(force_closed(sc.model, before.contacts));
  EXPECT_FALSE(at.fc);
  EXPECT_FALSE(force_closed(sc.model, at.contacts));
  EXPECT_EQ(at.epsilon, 0.0);

  // Some FC-surface of the two contacts is crossed there: its TSP is ~0 at the event and
  // of the opposite sign one step before.
  const std::vector<double> u_at = touching_u(at.contacts), u_before = touching_u(before.contacts);
  ASSERT_EQ(u_at.size(), 2u);
  bool crossed = false;
  double smallest = std::numeric_limits<double>::infinity();
  for (const FcSurface& s : fc_surfaces(2)) {
    const double g = evaluate(s, *sc.model.curve, sc.model.mu, u_at);
    const double g_before = evaluate(s, *sc.model.curve, sc.model.mu, u_before);
    smallest = std::min(smallest, std::fabs(g));
    if (std::fabs(g) < 1e-10 && g * g_before <= 0.0) crossed = true;
  }
  EXPECT_TRUE(crossed) << "smallest |TSP| at the event: " << smallest;
}

TEST(Simulator, NextRollAfterFcLostFailsWithTheTrajectoryKept) {
  Scenario sc = ellipse_roll();
  sc.phases.push_back(roll(10.0));
  const RunResult res = run_scenario(sc);
  ASSERT_TRUE(res.failure);
  EXPECT_EQ(res.failure->phase(), 1);
  EXPECT_NE(std::string(res.failure->what()).find("without force closure"), std::string::npos)
      << res.failure->what();
  ASSERT_FALSE(res.trajectory.rows.empty());
  EXPECT_EQ(to_string(res.trajectory.events.front()), "fc_lost");
  EXPECT_EQ(res.trajectory.rows.back().t, res.failure->t());
}

TEST(Simulator, RollEndsAtTheClearanceThreshold) {
  // On circle_roll the smallest clearance falls from 0.70 to about 0.61.
  Scenario sc = circle_roll();
  const double threshold = 0.65;
  sc.model.clearance_threshold = threshold;
  std::get<RollPhase>(sc.phases[0]).until = RollPhase::Until::event;
  const RunResult res = run_scenario(sc);
  ASSERT_FALSE(res.failure) << res.failure->what();
  const Trajectory& tr = res.trajectory;
  ASSERT_EQ(tr.events.size(), 1u);
  EXPECT_EQ(to_string(tr.events[0]).rfind("clearance", 0), 0u) << to_string(tr.events[0]);
  EXPECT_EQ(tr.events[0].kind, EventKind::clearance);
  ASSERT_TRUE(tr.events[0].pair);
  EXPECT_EQ(tr.events[0].pair->b, BodyId::object());
  ASSERT_GE(tr.rows.size(), 2u);
  const TrajectoryRow& at = tr.rows.back();
  EXPECT_EQ(tr.events[0].t, at.t);
  EXPECT_LT(at.t, 0.99);
  // Box2D works in float: the root is located to about 1e-6 of the configuration's size.
  EXPECT_NEAR(at.clearance, threshold, 1e-4);
  EXPECT_GT(tr.rows[tr.rows.size() - 2].clearance, threshold);
  EXPECT_TRUE(at.fc);
}

TEST(Simulator, RollEndsAtAJointLimit) {
  // On circle_roll joint 2 of finger 1 opens from 1.59 rad down to about 0.87 rad.
  Scenario sc = circle_roll();
  const double lower = 1.2;
  sc.model.fingers[0].limits[1] = JointLimits{lower, 3.0};
  std::get<RollPhase>(sc.phases[0]).until = RollPhase::Until::event;
  const RunResult res = run_scenario(sc);
  ASSERT_FALSE(res.failure) << res.failure->what();
  const Trajectory& tr = res.trajectory;
  ASSERT_EQ(tr.events.size(), 1u);
  EXPECT_EQ(to_string(tr.events[0]), "joint_limit: finger 1 joint 2");
  EXPECT_EQ(tr.events[0].kind, EventKind::joint_limit);
  EXPECT_EQ(tr.events[0].finger, 0);
  EXPECT_EQ(tr.events[0].joint, 1);
  const TrajectoryRow& at = tr.rows.back();
  EXPECT_EQ(tr.events[0].t, at.t);
  EXPECT_LT(at.t, 0.99);
  EXPECT_NEAR(at.q[0][1], lower, 1e-8);
  for (const TrajectoryRow& row : tr.rows) EXPECT_GE(row.q[0][1], lower - 1e-8);
  ASSERT_EQ(tr.phases.size(), 1u);
  EXPECT_EQ(stopped_by_text(tr.phases[0]), "joint_limit: finger 1 joint 2");
  EXPECT_EQ(tr.phases[0].rotation, at.X_WO.theta);
  EXPECT_LT(tr.phases[0].rotation, 60.0 * kDeg);
}

// until: end (the default): the same events fail the run, saying how far the roll got;
// the trajectory up to the event is kept.
TEST(Simulator, RollThatMustEndFailsWhereForceClosureIsLost) {
  const Scenario sc = ellipse_roll(RollPhase::Until::end);
  const RunResult res = run_scenario(sc);
  ASSERT_TRUE(res.failure);
  EXPECT_EQ(res.failure->kind(), FailureKind::force_closure);
  EXPECT_EQ(res.failure->phase(), 0);
  const Trajectory& tr = res.trajectory;
  ASSERT_GE(tr.rows.size(), 3u);
  const TrajectoryRow& at = tr.rows.back();
  EXPECT_EQ(res.failure->t(), at.t);
  char prefix[64];
  std::snprintf(prefix, sizeof prefix,
                "roll stopped at %.2f° of 90.00°: contacts {1: u = ", at.X_WO.theta / kDeg);
  const std::string what = res.failure->what();
  EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
  char eps[32];
  std::snprintf(eps, sizeof eps, "(ε was %.4g)", tr.rows[tr.rows.size() - 2].epsilon);
  EXPECT_NE(what.find("are no longer force-closure " + std::string(eps)), std::string::npos)
      << what;
  EXPECT_GT(tr.rows[tr.rows.size() - 2].epsilon, 0.0);
  ASSERT_EQ(tr.phases.size(), 1u);
  EXPECT_EQ(stopped_by_text(tr.phases[0]), "fc_lost");
  EXPECT_EQ(tr.phases[0].t_end, at.t);
  EXPECT_EQ(to_string(tr.events.front()), "fc_lost");
  EXPECT_EQ(to_string(tr.events.back()), "failure: " + what);
}

TEST(Simulator, RollThatMustEndFailsAtTheClearanceThreshold) {
  Scenario sc = circle_roll();
  sc.model.clearance_threshold = 0.65;
  const RunResult res = run_scenario(sc);
  ASSERT_TRUE(res.failure);
  EXPECT_EQ(res.failure->kind(), FailureKind::interference);
  const std::string what = res.failure->what();
  EXPECT_EQ(what.rfind("roll stopped at ", 0), 0u) << what;
  EXPECT_NE(what.find("° of 60.00°: clearance finger "), std::string::npos) << what;
  EXPECT_NE(what.find(" / "), std::string::npos) << what;
  EXPECT_NE(what.find(" 0.65"), std::string::npos) << what;
  EXPECT_LT(res.trajectory.rows.back().X_WO.theta, 60.0 * kDeg);
}

TEST(Simulator, RollThatMustEndFailsAtAJointLimit) {
  Scenario sc = circle_roll();
  sc.model.fingers[0].limits[1] = JointLimits{1.2, 3.0};
  const RunResult res = run_scenario(sc);
  ASSERT_TRUE(res.failure);
  EXPECT_EQ(res.failure->kind(), FailureKind::joint_limit);
  EXPECT_EQ(to_string(res.failure->kind()), "joint_limit");
  const std::string what = res.failure->what();
  EXPECT_NE(what.find(": finger 1 joint 2 reached its limit"), std::string::npos) << what;
}

// ---------------------------------------------------------------------------------------
// 5. Finger gaits.

// Three fingers around the disk R = 2, bases 7 from the centre at 90°, 210°, 330°, each
// pointing at the centre, links [2, 2, 1.5], tips r = 0.7. μ = 0.7: two contacts on a
// disk are force-closure iff their angular separation is within 180° ± 2 atan μ, i.e.
// [110°, 250°], so any two of the three home contacts (120° apart) hold the disk.
// Fingers 1 and 2 start at home, finger 3 parked.
constexpr std::array<double, 3> kParked{-1.0, 2.0, -1.0};  // rad; the tip 3.66 from its base

FingerPlacement contact_at(double u_deg) {
  FingerPlacement p;
  p.u = u_deg * kDeg;
  p.phi3 = (u_deg + 180.0) * kDeg;  // link 3 along the inward normal
  p.elbow = 1;
  return p;
}

FingerPlacement parked() {
  FingerPlacement p;
  p.joints = kParked;
  return p;
}

Scenario three_fingers(const std::array<std::optional<double>, 3>& u_deg) {
  Scenario sc;
  sc.source = "three_fingers";
  sc.model = test_support::three_finger_disk();
  for (const auto& u : u_deg) sc.initial.push_back(u ? contact_at(*u) : parked());
  return sc;
}

GaitPhase place(int finger, double u_deg) {
  GaitPhase g;
  g.finger = finger;
  g.target = contact_at(u_deg);
  return g;
}

GaitPhase park(int finger) {
  GaitPhase g;
  g.finger = finger;
  g.target = parked();
  return g;
}

TEST(Simulator, GaitsKeepTheRemainingContactsForceClosure) {
  // Put finger 3 down, roll 15°, lift finger 1 and park it.
  Scenario sc = three_fingers({90.0, 210.0, std::nullopt});
  sc.phases = {place(2, 330.0), roll(15.0), park(0)};
  const RunResult res = run_scenario(sc);
  ASSERT_FALSE(res.failure) << res.failure->what();
  const Trajectory& tr = res.trajectory;

  ASSERT_EQ(tr.phases.size(), 3u);
  EXPECT_EQ(tr.phases[0].kind, PhaseKind::gait);
  EXPECT_EQ(tr.phases[0].finger, 2);
  EXPECT_EQ(tr.phases[2].finger, 0);
  std::vector<std::string> causes;
  for (const Event& e : tr.events) causes.push_back(to_string(e));
  EXPECT_EQ(causes, (std::vector<std::string>{"move finger 3", "place finger 3", "end",
                                              "lift finger 1", "park finger 1"}));

  // fc = 1 on every gait row, and the column agrees with the core test.
  int gait_rows = 0;
  for (const TrajectoryRow& row : tr.rows) {
    SCOPED_TRACE("t = " + std::to_string(row.t));
    EXPECT_EQ(row.fc, force_closed(sc.model, row.contacts));
    if (row.kind != PhaseKind::gait) continue;
    ++gait_rows;
    EXPECT_TRUE(row.fc);
    EXPECT_GT(row.clearance, 0.0);
    EXPECT_LT(row.residual, 1e-8);
  }
  EXPECT_GT(gait_rows, 60);

  // Where finger 3 lands: in contact at u = 330°, with the tip on the offset circle.
  const auto first_roll = std::find_if(tr.rows.begin(), tr.rows.end(),
                                       [](const auto& row) { return row.kind == PhaseKind::roll; });
  ASSERT_NE(first_roll, tr.rows.end());
  ASSERT_TRUE(first_roll->contacts[2].touching);
  EXPECT_NEAR(first_roll->contacts[2].u, 330.0 * kDeg, 1e-12);
  const Vec2 c3 = forward_kinematics(sc.model.fingers[2], first_roll->q[2]).tip_centre();
  EXPECT_NEAR((c3 - 2.7 * unit(330.0 * kDeg)).norm(), 0.0, 1e-12);

  // Lifting finger 1: the gait's first row is where it starts, finger 1 still down and as
  // the roll before left it; the contacts that remain, {2, 3}, are force-closure there, and
  // finger 1 is off the object from the first sample of its gait on.
  const auto start =
      std::find_if(tr.rows.begin(), tr.rows.end(), [](const auto& row) { return row.phase == 2; });
  ASSERT_NE(start, tr.rows.begin());
  ASSERT_NE(start, tr.rows.end());
  const TrajectoryRow& before_lift = *start;
  ASSERT_TRUE(before_lift.contacts[0].touching);
  EXPECT_EQ(before_lift.q, (start - 1)->q);
  EXPECT_EQ(before_lift.t, (start - 1)->t);
  std::vector<Contact> remaining = before_lift.contacts;
  remaining[0].touching = false;
  EXPECT_TRUE(force_closed(sc.model, remaining));
  for (auto it = start + 1; it != tr.rows.end(); ++it) {
    EXPECT_FALSE(it->contacts[0].touching);
    EXPECT_TRUE(it->contacts[1].touching && it->contacts[2].touching);
  }
  EXPECT_EQ(tr.rows.back().q[0], kParked);
  EXPECT_FALSE(res.final_state.contacts[0].touching);
  EXPECT_EQ(res.final_state.q[0], kParked);
}

TEST(Simulator, GaitThatLeavesASingleContactFails) {
  Scenario sc = three_fingers({90.0, 210.0, std::nullopt});
  sc.phases = {place(2, 330.0), park(0), park(1)};  // the last leaves {3} alone
  const RunResult res = run_scenario(sc);
  ASSERT_TRUE(res.failure);
  EXPECT_EQ(res.failure->phase(), 2);
  EXPECT_NE(std::string(res.failure->what()).find("cannot lift finger 2"), std::string::npos)
      << res.failure->what();
  EXPECT_NE(std::string(res.failure->what()).find("not force-closure"), std::string::npos)
      << res.failure->what();
  // The trajectory of the two gaits that succeeded is kept; finger 2 never left.
  const Trajectory& tr = res.trajectory;
  ASSERT_FALSE(tr.rows.empty());
  EXPECT_EQ(tr.rows.back().phase, 1);
  EXPECT_TRUE(tr.rows.back().contacts[1].touching);
  EXPECT_TRUE(res.final_state.contacts[1].touching);
  EXPECT_EQ(to_string(tr.events.back()).rfind("failure: cannot lift finger 2", 0), 0u);
}

TEST(Simulator, GaitThatLeavesTwoNonForceClosureContactsFails) {
  // Fingers 2 and 3 at 235° and 305°: 70° apart, so not force-closure on their own;
  // with finger 1 at 90° the three hold the disk.
  Scenario sc = three_fingers({90.0, 235.0, 305.0});
  sc.phases = {roll(5.0), park(0)};
  const RunResult res = run_scenario(sc);
  ASSERT_TRUE(res.failure);
  EXPECT_EQ(res.failure->phase(), 1);
  EXPECT_EQ(res.failure->kind(), FailureKind::force_closure);
  // The message names the fingers, their u and the margin before the lift.
  char expected[160];
  std::snprintf(expected, sizeof expected,
                "cannot lift finger 1: the remaining contacts {2: u = %.4g, 3: u = %.4g} are not "
                "force-closure (ε was ",
                res.trajectory.rows.back().contacts[1].u, res.trajectory.rows.back().contacts[2].u);
  EXPECT_EQ(std::string(res.failure->what()).rfind(expected, 0), 0u) << res.failure->what();
  const Trajectory& tr = res.trajectory;
  ASSERT_GT(tr.rows.size(), 2u);
  EXPECT_EQ(tr.rows.back().kind, PhaseKind::roll);
  EXPECT_EQ(tr.rows.back().t, 1.0);
  EXPECT_TRUE(tr.rows.back().fc);
  EXPECT_TRUE(tr.rows.back().contacts[0].touching);
  std::vector<Contact> remaining = tr.rows.back().contacts;
  remaining[0].touching = false;
  EXPECT_FALSE(force_closed(sc.model, remaining));
}

TEST(Simulator, GaitScenarioTwiceGivesIdenticalCsv) {
  Scenario sc = three_fingers({90.0, 210.0, std::nullopt});
  sc.phases = {place(2, 330.0), roll(15.0), park(0)};
  const std::string a = trajectory_csv(run_scenario(sc).trajectory, 3);
  const std::string b = trajectory_csv(run_scenario(sc).trajectory, 3);
  EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 60);
  EXPECT_EQ(a, b);
}

// until: event, then a gait: the gait starts from where the object really is.
TEST(Simulator, GaitAfterARollStoppedByAnEventStartsFromTheAchievedPose) {
  Scenario sc = three_fingers({90.0, 210.0, std::nullopt});
  sc.phases = {place(2, 330.0), roll_to_event(60.0), park(0)};
  // Stop the roll early at a joint limit of finger 2, found from a free run.
  Scenario free = sc;
  free.phases.pop_back();
  const RunResult probe = run_scenario(free);
  ASSERT_FALSE(probe.failure) << probe.failure->what();
  double q2_min = 10.0, q2_max = -10.0;
  for (const TrajectoryRow& row : probe.trajectory.rows)
    if (row.phase == 1) {
      q2_min = std::min(q2_min, row.q[1][1]);
      q2_max = std::max(q2_max, row.q[1][1]);
    }
  ASSERT_LT(q2_min, q2_max);
  const double q_start = probe.trajectory.rows.front().q[1][1];
  const double limit = 0.5 * (q_start + (q2_max - q_start > q_start - q2_min ? q2_max : q2_min));
  sc.model.fingers[1].limits[1] =
      limit > q_start ? JointLimits{-3.2, limit} : JointLimits{limit, 3.2};
  const RunResult res = run_scenario(sc);
  ASSERT_FALSE(res.failure) << res.failure->what();
  const Trajectory& tr = res.trajectory;
  ASSERT_EQ(tr.phases.size(), 3u);
  EXPECT_EQ(stopped_by_text(tr.phases[1]), "joint_limit: finger 2 joint 2");
  EXPECT_GT(tr.phases[1].rotation, 0.0);
  EXPECT_LT(tr.phases[1].rotation, 59.0 * kDeg);
  EXPECT_EQ(stopped_by_text(tr.phases[2]), "end");
  const TrajectoryRow* roll_end = nullptr;
  for (const TrajectoryRow& row : tr.rows) {
    if (row.phase == 1) roll_end = &row;
    if (row.phase != 2) continue;
    ASSERT_NE(roll_end, nullptr);
    EXPECT_EQ(row.X_WO.theta, roll_end->X_WO.theta);
    EXPECT_EQ(row.X_WO.p, roll_end->X_WO.p);
  }
  EXPECT_EQ(res.final_state.X_WO.theta, roll_end->X_WO.theta);
  EXPECT_FALSE(res.final_state.contacts[0].touching);
}

// ---------------------------------------------------------------------------------------
// 6. Failure handling: returned, not thrown, with the trajectory up to the failure.

TEST(Simulator, UnreachableGaitTargetIsReturnedAsFailure) {
  // Finger 3 (base at 330°) cannot reach the far side of the disk.
  Scenario sc = three_fingers({90.0, 210.0, 330.0});
  sc.phases = {roll(10.0), place(2, 150.0)};
  RunResult res;
  ASSERT_NO_THROW(res = run_scenario(sc));
  ASSERT_TRUE(res.failure);
  EXPECT_EQ(res.failure->phase(), 1);
  EXPECT_EQ(res.failure->kind(), FailureKind::unreachable);
  EXPECT_NE(std::string(res.failure->what())
                .find("gait of finger 3: finger 3 cannot reach its "
                      "target u = 2.6179938779914944"),
            std::string::npos)
      << res.failure->what();
  const Trajectory& tr = res.trajectory;
  ASSERT_GT(tr.rows.size(), 2u);
  EXPECT_EQ(tr.rows.back().phase, 0);
  EXPECT_EQ(tr.rows.back().t, 1.0);
  EXPECT_NEAR(tr.rows.back().X_WO.theta, 10.0 * kDeg, 1e-9);
  EXPECT_EQ(res.final_state.t, 1.0);
  EXPECT_EQ(res.final_state.q, tr.rows.back().q);
  ASSERT_EQ(tr.phases.size(), 2u);
  EXPECT_EQ(tr.events.back().phase, 1);
  EXPECT_EQ(to_string(tr.events.back()).rfind("failure: ", 0), 0u);
  EXPECT_EQ(tr.events.back().t, res.failure->t());
  // The summary figures cover the rows that were kept.
  EXPECT_GT(tr.steps, 0);
  EXPECT_LT(tr.max_residual, 1e-8);
}

TEST(Simulator, KinematicSingularityDuringARollIsReturnedAsFailure) {
  // On the ellipse (2.4 cos u, 2 sin u) a 90° turn stretches the fingers straight.
  Scenario sc = circle_roll();
  sc.model.curve = make_ellipse(2.4, 2.0);
  sc.phases = {roll(90.0)};
  RunResult res;
  ASSERT_NO_THROW(res = run_scenario(sc));
  ASSERT_TRUE(res.failure);
  EXPECT_NE(std::string(res.failure->what()).find("singularity"), std::string::npos)
      << res.failure->what();
  const Trajectory& tr = res.trajectory;
  ASSERT_GT(tr.rows.size(), 10u);
  EXPECT_GT(tr.rows.back().t, 0.5);
  EXPECT_LE(tr.rows.back().t, res.failure->t());
  EXPECT_EQ(to_string(tr.events.back()).rfind("failure: ", 0), 0u);
  for (const TrajectoryRow& row : tr.rows) EXPECT_TRUE(std::isfinite(row.X_WO.theta));
}

// ---------------------------------------------------------------------------------------
// 7. Faults provoked on purpose: each ends the run with its kind, the time, the
// phase and the cause, and the trajectory up to that instant is complete and valid.

// Every row finite, times non-decreasing, the failure at the last row's time.
void expect_valid_up_to_failure(const RunResult& res) {
  ASSERT_TRUE(res.failure);
  const Trajectory& tr = res.trajectory;
  ASSERT_FALSE(tr.rows.empty());
  double t = -1.0;
  for (const TrajectoryRow& row : tr.rows) {
    EXPECT_GE(row.t, t);
    t = row.t;
    EXPECT_TRUE(std::isfinite(row.X_WO.p.x()) && std::isfinite(row.X_WO.p.y()) &&
                std::isfinite(row.X_WO.theta));
    for (const auto& q : row.q)
      for (const double v : q) EXPECT_TRUE(std::isfinite(v));
    EXPECT_TRUE(std::isfinite(row.residual));
    EXPECT_LT(row.residual, 1e-6);
  }
  EXPECT_EQ(res.failure->t(), tr.rows.back().t);
  EXPECT_EQ(res.final_state.t, tr.rows.back().t);
  ASSERT_FALSE(tr.events.empty());
  EXPECT_EQ(to_string(tr.events.back()), std::string("failure: ") + res.failure->what());
  EXPECT_EQ(tr.events.back().phase, res.failure->phase());
  ASSERT_FALSE(tr.phases.empty());
  EXPECT_EQ(tr.phases.back().t_end, res.failure->t());
}

TEST(SimulatorFaults, TooMuchWork) {
  Scenario sc = circle_roll();
  sc.model.integrator.max_steps = 5;
  const RunResult res = run_scenario(sc);
  expect_valid_up_to_failure(res);
  EXPECT_EQ(res.failure->kind(), FailureKind::solver);
  EXPECT_EQ(res.failure->phase(), 0);
  EXPECT_NE(std::string(res.failure->what()).find("too much work"), std::string::npos)
      << res.failure->what();
  EXPECT_EQ(res.trajectory.rows.size(), 6u);  // the start and 5 steps
  EXPECT_EQ(res.trajectory.steps, 5);
}

TEST(SimulatorFaults, RepeatedErrorTestFailures) {
  // Steps may not shrink below 0.05 s while the tolerance asks for much smaller ones.
  Scenario sc = circle_roll();
  sc.model.integrator.rtol = 1e-12;
  sc.model.integrator.atol = 1e-14;
  sc.model.integrator.min_step = 0.05;
  sc.model.integrator.max_nonlinear_iterations =
      50;  // the corrector converges; the error test fails
  const RunResult res = run_scenario(sc);
  expect_valid_up_to_failure(res);
  EXPECT_EQ(res.failure->kind(), FailureKind::solver);
  EXPECT_NE(std::string(res.failure->what()).find("CV_ERR_FAILURE"), std::string::npos)
      << res.failure->what();
}

TEST(SimulatorFaults, RepeatedConvergenceFailures) {
  Scenario sc = circle_roll();
  sc.model.integrator.method = IntegratorSettings::Method::bdf;
  sc.model.integrator.min_step = 0.2;
  sc.model.integrator.max_nonlinear_iterations = 1;
  sc.model.integrator.max_convergence_failures = 1;
  const RunResult res = run_scenario(sc);
  expect_valid_up_to_failure(res);
  EXPECT_EQ(res.failure->kind(), FailureKind::solver);
  EXPECT_NE(std::string(res.failure->what()).find("CV_CONV_FAILURE"), std::string::npos)
      << res.failure->what();
}

TEST(SimulatorFaults, KinematicSingularityHasItsKind) {
  Scenario sc = circle_roll();
  sc.model.curve = make_ellipse(2.4, 2.0);
  sc.phases = {roll(90.0)};
  const RunResult res = run_scenario(sc);
  expect_valid_up_to_failure(res);
  EXPECT_EQ(res.failure->kind(), FailureKind::kinematic_singularity) << res.failure->what();
}

TEST(SimulatorFaults, StopEndsTheRunAtTheNextStep) {
  // Asked before every step: the 12th answer stops the run, in the middle of the roll.
  Scenario sc = circle_roll();
  sc.model.integrator.max_step = 0.01;
  int asked = 0;
  RunControl control;
  control.stop = [&]() -> std::optional<std::string> {
    if (++asked < 12) return std::nullopt;
    return std::string("stopped by the test");
  };
  const RunResult res = run_scenario(sc, control);
  expect_valid_up_to_failure(res);
  EXPECT_EQ(res.failure->kind(), FailureKind::interrupted);
  EXPECT_STREQ(res.failure->what(), "stopped by the test");
  EXPECT_EQ(asked, 12);
  // Phase start, then one step per question after the first: the start row and 10 steps.
  EXPECT_EQ(res.trajectory.rows.size(), 11u);
  EXPECT_GT(res.failure->t(), 0.0);
  EXPECT_LT(res.failure->t(), 1.0);

  // Never asked to stop: the run is the same as without a control.
  RunControl never;
  never.stop = [] { return std::optional<std::string>(); };
  const RunResult a = run_scenario(sc, never), b = run_scenario(sc);
  EXPECT_FALSE(a.failure);
  EXPECT_EQ(trajectory_csv(a.trajectory, 2), trajectory_csv(b.trajectory, 2));
}

// A broken invariant is a bug, not a run failure: a state with a NaN joint angle is refused
// by FINGERGAIT_DEMAND (core/error.h) with the file and line, and propagates as
// InternalError instead of being returned as a solver failure (exit 3 in the CLI).
TEST(SimulatorFaults, BrokenInvariantIsNotARunFailure) {
  const Scenario sc = circle_roll();
  State state = initial_state(sc);
  state.q[0][1] = std::numeric_limits<double>::quiet_NaN();
  const PhaseRunner runner(sc.model);
  Trajectory traj;
  try {
    const std::optional<RunError> failure = runner.run(sc.phases.front(), 0, state, traj);
    FAIL() << "returned " << (failure ? failure->what() : "no failure");
  } catch (const InternalError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(what.starts_with("sim/src/simulator.cpp:")) << what;
    EXPECT_NE(what.find(": invariant failed: std::isfinite(state.q[i][0])"), std::string::npos)
        << what;
  }
  EXPECT_TRUE(traj.rows.empty());
}

}  // namespace
}  // namespace fingergait::sim
