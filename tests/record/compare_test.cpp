// Tests the trajectory comparison (record/compare.cpp): the first differing cell, per-kind
// tolerances, row counts, slide columns, and runs compared in time. The reader's own tests are
// trajectory_csv_test.cpp.
#include "fingergait/record/compare.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"
#include "fingergait/sim/trajectory.h"
#include "record/sample_trajectory.h"
#include "support/test_paths.h"

namespace fingergait::record {
namespace {

using namespace fingergait::sim;  // the scenarios and trajectories the files hold
using namespace sample;

TEST(CompareTrajectories, IdenticalTrajectories) {
  const TrajectoryTable a = table_of(sample_trajectory());
  const Comparison c = compare_trajectories(a, a);
  EXPECT_TRUE(c.identical);
  EXPECT_FALSE(c.first_difference);
  EXPECT_FALSE(c.largest);
  EXPECT_EQ(c.rows_a, 6u);
  EXPECT_EQ(c.rows_b, 6u);
}

TEST(CompareTrajectories, FindsTheFirstDifferingRowAndColumn) {
  const Trajectory base = sample_trajectory();
  Trajectory other = base;
  other.rows[4].q[0][0] += 1e-3;        // row 4, column q1_1
  other.rows[2].contacts[1].u += 2e-6;  // row 2, column u2: the first
  other.rows[2].contacts[2].u += 5e-6;  // row 2, column u3: after u2
  other.rows[1].q[2][1] += 3e-8;        // within tolerance
  const Comparison c = compare_trajectories(table_of(base), table_of(other));
  EXPECT_FALSE(c.identical);
  ASSERT_TRUE(c.first_difference);
  const CellDeviation& d = *c.first_difference;
  EXPECT_EQ(d.row, 2u);
  EXPECT_EQ(d.column_name, "u2");
  EXPECT_EQ(d.column, table_of(base).column("u2"));
  EXPECT_EQ(d.a, format_double(base.rows[2].contacts[1].u));
  EXPECT_EQ(d.b, format_double(other.rows[2].contacts[1].u));
  EXPECT_EQ(bits(d.t), bits(base.rows[2].t));
  EXPECT_NEAR(d.deviation, 2e-6, 1e-15);
  EXPECT_EQ(d.tolerance, 1e-7);
  EXPECT_FALSE(d.exact);
  EXPECT_FALSE(d.missing_row);
  EXPECT_FALSE(c.largest);  // not reported when they part

  // Symmetric: b against a parts at the same cell.
  const Comparison back = compare_trajectories(table_of(other), table_of(base));
  ASSERT_TRUE(back.first_difference);
  EXPECT_EQ(back.first_difference->row, 2u);
  EXPECT_EQ(back.first_difference->column_name, "u2");
  EXPECT_EQ(back.first_difference->a, d.b);
}

// A trajectory with one cell of row 3 moved by `delta` (column picked by name).
Trajectory perturbed(const std::string& column, double delta) {
  Trajectory tr = sample_trajectory();
  TrajectoryRow& r = tr.rows[3];
  if (column == "t")
    r.t += delta;
  else if (column == "x")
    r.X_WO.p.x() += delta;
  else if (column == "theta")
    r.X_WO.theta += delta;
  else if (column == "q2_3")
    r.q[1][2] += delta;
  else if (column == "u3")
    r.contacts[2].u += delta;
  else if (column == "epsilon")
    r.epsilon += delta;
  else if (column == "clearance")
    r.clearance += delta;
  else if (column == "residual")
    r.residual += delta;
  else
    ADD_FAILURE() << column;
  return tr;
}

TEST(CompareTrajectories, ToleranceOfEachColumnKind) {
  struct Case {
    const char* column;
    double tolerance;
  };
  const TrajectoryTable a = table_of(sample_trajectory());
  // Row 3 is an event of its own (fc 0): its t is an event's time.
  for (const Case& k : {Case{"t", 1e-7}, Case{"x", 1e-7}, Case{"theta", 1e-7}, Case{"q2_3", 1e-7},
                        Case{"u3", 1e-7}, Case{"epsilon", 1e-3}, Case{"clearance", 1e-2}}) {
    SCOPED_TRACE(k.column);
    // Within: 0.6 of the tolerance, reported as the largest deviation.
    const Comparison in = compare_trajectories(a, table_of(perturbed(k.column, 0.6 * k.tolerance)));
    EXPECT_FALSE(in.identical);
    EXPECT_FALSE(in.first_difference);
    ASSERT_TRUE(in.largest);
    EXPECT_EQ(in.largest->column_name, k.column);
    EXPECT_EQ(in.largest->row, 3u);
    EXPECT_NEAR(in.largest_ratio, 0.6, 1e-3);
    // Beyond: 1.5 of the tolerance parts them at that cell.
    const Comparison out =
        compare_trajectories(a, table_of(perturbed(k.column, -1.5 * k.tolerance)));
    ASSERT_TRUE(out.first_difference);
    EXPECT_EQ(out.first_difference->column_name, k.column);
    EXPECT_EQ(out.first_difference->row, 3u);
    EXPECT_EQ(out.first_difference->tolerance, k.tolerance);
    // A scale of 2 lets 1.5 of the tolerance through; a scale of 0 lets nothing through.
    EXPECT_FALSE(compare_trajectories(a, table_of(perturbed(k.column, -1.5 * k.tolerance)),
                                      CompareTolerances{}.scaled(2.0))
                     .first_difference);
    EXPECT_TRUE(compare_trajectories(a, table_of(perturbed(k.column, 1e-3 * k.tolerance)),
                                     CompareTolerances{}.scaled(0.0))
                    .first_difference);
  }
}

TEST(CompareTrajectories, ResidualsAgreeBelowTheFloorOrWithinItsAbsoluteTolerance) {
  Trajectory base = sample_trajectory();
  // Both below 1e-7: any ratio agrees.
  Trajectory small = base;
  small.rows[3].residual = 9e-8;
  const Comparison below = compare_trajectories(table_of(base), table_of(small));
  EXPECT_FALSE(below.identical);
  EXPECT_FALSE(below.first_difference);
  EXPECT_FALSE(below.largest);
  // The group is still reported, as compared below its floor.
  const auto residual = std::find_if(below.groups.begin(), below.groups.end(),
                                     [](const GroupDeviation& g) { return g.group == "residual"; });
  ASSERT_NE(residual, below.groups.end());
  EXPECT_TRUE(residual->below_floor);
  EXPECT_EQ(residual->tolerance, 1e-7);
  // One above the floor: the absolute tolerance 1e-8 decides.
  base.rows[3].residual = 2e-7;
  const Comparison near = compare_trajectories(table_of(base), table_of(perturbed("residual", 0)));
  ASSERT_TRUE(near.first_difference);
  EXPECT_EQ(near.first_difference->column_name, "residual");
  EXPECT_EQ(near.first_difference->floor, 1e-7);
  Trajectory close = base;
  close.rows[3].residual = 2.05e-7;
  EXPECT_FALSE(compare_trajectories(table_of(base), table_of(close)).first_difference);
  close.rows[3].residual = 2.2e-7;
  EXPECT_TRUE(compare_trajectories(table_of(base), table_of(close)).first_difference);
  // A cell above the floor is the group's, however much larger a pair below it differs.
  close.rows[3].residual = 2.05e-7;
  close.rows[4].residual = base.rows[4].residual + 9e-8;  // after the one above
  ASSERT_LT(close.rows[4].residual, 1e-7);
  const Comparison mixed = compare_trajectories(table_of(base), table_of(close));
  ASSERT_FALSE(mixed.first_difference);
  const auto group = std::find_if(mixed.groups.begin(), mixed.groups.end(),
                                  [](const GroupDeviation& g) { return g.group == "residual"; });
  ASSERT_NE(group, mixed.groups.end());
  EXPECT_FALSE(group->below_floor);
  EXPECT_EQ(group->t, base.rows[3].t);
  EXPECT_NEAR(group->largest, 5e-9, 1e-15);
}

TEST(CompareTrajectories, ExactColumnsHaveNoTolerance) {
  const Trajectory base = sample_trajectory();
  const auto part_at = [&](const Trajectory& other) {
    const Comparison c = compare_trajectories(table_of(base), table_of(other));
    EXPECT_TRUE(c.first_difference);
    if (!c.first_difference) return std::string();
    EXPECT_TRUE(c.first_difference->exact);
    EXPECT_EQ(c.first_difference->row, 2u);
    return c.first_difference->column_name;
  };
  Trajectory o = base;
  o.rows[2].phase = 1;
  EXPECT_EQ(part_at(o), "phase");
  o = base;
  o.rows[2].kind = PhaseKind::gait;
  EXPECT_EQ(part_at(o), "kind");
  o = base;
  o.rows[2].contacts[0].touching = false;  // contact1 differs before u1
  EXPECT_EQ(part_at(o), "contact1");
  o = base;
  o.rows[2].fc = false;
  EXPECT_EQ(part_at(o), "fc");
  o = base;
  o.rows[2].modes = {0b011};
  EXPECT_EQ(part_at(o), "modes");
  // Clearance inf against a finite one: beyond any tolerance.
  o = base;
  o.rows[5].clearance = 1e300;
  const Comparison c = compare_trajectories(table_of(base), table_of(o));
  ASSERT_TRUE(c.first_difference);
  EXPECT_EQ(c.first_difference->column_name, "clearance");
  EXPECT_EQ(c.first_difference->a, "inf");
}

TEST(CompareTrajectories, ARowCountMismatchPartsAtTheFirstMissingRow) {
  const Trajectory base = sample_trajectory();
  Trajectory shorter = base;
  shorter.rows.resize(4);
  for (const bool a_shorter : {false, true}) {
    SCOPED_TRACE(a_shorter ? "a shorter" : "b shorter");
    const Comparison c = a_shorter ? compare_trajectories(table_of(shorter), table_of(base))
                                   : compare_trajectories(table_of(base), table_of(shorter));
    EXPECT_FALSE(c.identical);
    ASSERT_TRUE(c.first_difference);
    const CellDeviation& d = *c.first_difference;
    EXPECT_TRUE(d.missing_row);
    EXPECT_EQ(d.row, 4u);
    EXPECT_EQ(bits(d.t), bits(base.rows[4].t));
    EXPECT_EQ(a_shorter ? d.a : d.b, "");
    EXPECT_EQ(a_shorter ? d.b : d.a, format_double(base.rows[4].t));
    EXPECT_EQ(c.rows_a, a_shorter ? 4u : 6u);
    EXPECT_EQ(c.rows_b, a_shorter ? 6u : 4u);
  }
  // A difference in a common row comes first.
  shorter.rows[1].X_WO.p.y() += 1.0;
  const Comparison c = compare_trajectories(table_of(base), table_of(shorter));
  ASSERT_TRUE(c.first_difference);
  EXPECT_FALSE(c.first_difference->missing_row);
  EXPECT_EQ(c.first_difference->row, 1u);
  EXPECT_EQ(c.first_difference->column_name, "y");
}

// A run that failed before its first row keeps a trajectory.csv of its header alone.
TEST(CompareTrajectories, ATrajectoryOfNoRowsPartsAtTheOthersFirstRow) {
  const Trajectory base = sample_trajectory();
  Trajectory empty = base;
  empty.rows.clear();
  for (const bool a_empty : {false, true}) {
    SCOPED_TRACE(a_empty ? "a empty" : "b empty");
    const Comparison c = a_empty ? compare_trajectories(table_of(empty), table_of(base))
                                 : compare_trajectories(table_of(base), table_of(empty));
    EXPECT_FALSE(c.identical);
    ASSERT_TRUE(c.first_difference);
    const CellDeviation& d = *c.first_difference;
    EXPECT_TRUE(d.missing_row);
    EXPECT_EQ(d.row, 0u);
    EXPECT_EQ(bits(d.t), bits(base.rows[0].t));
    EXPECT_EQ(a_empty ? d.a : d.b, "");
    EXPECT_EQ(a_empty ? d.b : d.a, format_double(base.rows[0].t));
    EXPECT_EQ(c.rows_a, a_empty ? 0u : base.rows.size());
  }
  const Comparison c = compare_trajectories(table_of(empty), table_of(empty));
  EXPECT_TRUE(c.identical);
  EXPECT_FALSE(c.first_difference);
}

TEST(CompareTrajectories, DifferentHandsCannotBeCompared) {
  Trajectory two = sample_trajectory();
  for (TrajectoryRow& r : two.rows) {
    r.q.pop_back();
    r.contacts.pop_back();
    r.modes.clear();
  }
  const TrajectoryTable a = table_of(sample_trajectory(), "three.csv");
  const TrajectoryTable b = parse_trajectory_csv(trajectory_csv(two, 2), "two.csv");
  EXPECT_EQ(b.fingers, 2);
  EXPECT_THROW(compare_trajectories(a, b), InputError);
  EXPECT_THROW(CompareTolerances{}.scaled(-1.0), InputError);
}

// Slide rows: the slip velocities and the holding force (inf too) read back bit for bit,
// and compare_trajectories sees a change in either.
TEST(ReadTrajectory, SlideRowsReadBackAndCompare) {
  Trajectory tr = sample_trajectory();
  for (std::size_t i = 0; i < 4; ++i) {
    TrajectoryRow& r = tr.rows[i];
    r.kind = PhaseKind::slide;
    r.slip = {0.0, 0.0, i == 0 ? 0.0 : -0.3 * static_cast<double>(i) - 1e-17};
    r.holding_force = i == 3 ? kInf : 2.318830164 + 0.01 * static_cast<double>(i);
  }
  const std::string csv = trajectory_csv(tr, kFingers);
  const TrajectoryTable t = parse_trajectory_csv(csv, "test.csv");
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(t.rows[i][t.column("kind")].text, "slide");
    EXPECT_EQ(bits(t.rows[i][t.column("vt3")].value), bits(tr.rows[i].slip[2]));
    EXPECT_EQ(bits(t.rows[i][t.column("holding_force")].value), bits(*tr.rows[i].holding_force));
  }
  EXPECT_EQ(t.rows[3][t.column("holding_force")].text, "inf");
  EXPECT_EQ(t.rows[4][t.column("holding_force")].text, "");  // a gait row
  EXPECT_EQ(t.rows[4][t.column("vt1")].text, "0");
  EXPECT_EQ(t.rows[4][t.column("vt2")].text, "");  // finger 2 lifted
  EXPECT_TRUE(compare_trajectories(t, t).identical);

  Trajectory slip = tr;
  slip.rows[2].slip[2] += 1e-5;
  const Comparison a = compare_trajectories(t, table_of(slip));
  ASSERT_TRUE(a.first_difference);
  EXPECT_EQ(a.first_difference->column_name, "vt3");
  Trajectory force = tr;
  *force.rows[1].holding_force += 0.1;
  const Comparison b = compare_trajectories(t, table_of(force));
  ASSERT_TRUE(b.first_difference);
  EXPECT_EQ(b.first_difference->column_name, "holding_force");
  Trajectory within = tr;
  *within.rows[1].holding_force += 1e-3;
  EXPECT_FALSE(compare_trajectories(t, table_of(within)).first_difference);
}

// ---------------------------------------------------------------------------------------
// Comparison in time: runs with other step sequences, a changed roll, an extra event, and
// the interpolant against the circle roll's closed form.

constexpr double kDeg = std::numbers::pi / 180.0;

Scenario shipped(const std::string& name) {
  return load_scenario(
      (std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios" / (name + ".yaml"))
          .lexically_normal()
          .string());
}

TrajectoryTable run_table(const Scenario& sc, const std::string& source) {
  const RunResult r = run_scenario(sc);
  EXPECT_FALSE(r.failure) << source << ": " << (r.failure ? r.failure->what() : "");
  return parse_trajectory_csv(
      trajectory_csv(r.trajectory, static_cast<int>(sc.model.fingers.size())), source);
}

// The quintic profile of rolls (scenario.h).
double quintic(double tau) { return tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau)); }

TEST(CompareInTime, ARunAtRtol1e9AgreesWithOneAt1e10ThoughItsStepsDiffer) {
  for (const char* name : {"circle_roll", "ellipse_rotate_120", "superellipse_four_fingers"}) {
    SCOPED_TRACE(name);
    Scenario sc = shipped(name);
    ASSERT_EQ(sc.model.integrator.rtol, 1e-10);
    const TrajectoryTable golden = run_table(sc, "golden.csv");
    sc.model.integrator.rtol = 1e-9;
    const TrajectoryTable other = run_table(sc, "rtol9.csv");
    EXPECT_NE(golden.rows.size(), other.rows.size());  // other steps
    const Comparison c = compare_trajectories(golden, other);
    EXPECT_FALSE(c.identical);
    EXPECT_FALSE(c.first_difference)
        << c.first_difference->column_name << " at t = " << c.first_difference->t << ": "
        << c.first_difference->a << " vs " << c.first_difference->b;
    // The state far within its tolerance; every group reported.
    ASSERT_GE(c.groups.size(), 6u);
    for (const GroupDeviation& g : c.groups) {
      if (g.group == "pose" || g.group == "joints" || g.group == "u") {
        EXPECT_LT(g.ratio, 0.5) << g.group << " " << g.largest << " at t = " << g.t;
      }
    }
    // And the other way round.
    EXPECT_FALSE(compare_trajectories(other, golden).first_difference);
  }
}

// The first roll of the paper's example turned 24.001° instead of 24°: θ itself parts from
// the golden by 0.001° s(t), which passes the tolerance 1e-7 at t_θ; the comparison parts in
// that roll, no later than the first rows after t_θ, at a state column whose deviation is
// beyond its tolerance there.
TEST(CompareInTime, ARollOf24Point001DegreesPartsInThatRollAtTheRightTime) {
  Scenario sc = shipped("ellipse_rotate_120");
  const TrajectoryTable golden = run_table(sc, "golden.csv");
  RollPhase& first = std::get<RollPhase>(sc.phases[0]);
  ASSERT_EQ(first.rotation, 24.0 * kDeg);
  ASSERT_EQ(first.duration, 1.0);
  first.rotation = 24.001 * kDeg;
  const TrajectoryTable changed = run_table(sc, "changed.csv");
  const Comparison c = compare_trajectories(golden, changed);
  ASSERT_TRUE(c.first_difference);
  const CellDeviation& d = *c.first_difference;
  // t_θ by bisection on the closed form.
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.001 * kDeg * quintic(mid) > 1e-7 ? hi : lo) = mid;
  }
  const double t_theta = hi;
  EXPECT_FALSE(d.event);
  EXPECT_FALSE(d.missing_row);
  EXPECT_GT(d.t, 0.25 * t_theta);
  EXPECT_LE(d.t, t_theta + 0.05) << d.column_name;
  EXPECT_TRUE(d.column_name == "theta" || d.column_name[0] == 'q' || d.column_name[0] == 'u')
      << d.column_name;
  EXPECT_GT(d.deviation, d.tolerance);
  if (d.column_name == "theta") {
    EXPECT_NEAR(d.deviation, 0.001 * kDeg * quintic(d.t), 1e-10);
  }
}

// An extra phase at the end, and an extra phase in the middle, are caught where they begin.
TEST(CompareInTime, AnExtraEventIsCaughtAtIt) {
  Scenario sc = shipped("circle_roll");
  const TrajectoryTable golden = run_table(sc, "golden.csv");
  RollPhase more = std::get<RollPhase>(sc.phases[0]);
  more.rotation = 1.0 * kDeg;
  more.duration = 0.1;
  sc.phases.push_back(more);
  const TrajectoryTable longer = run_table(sc, "longer.csv");
  for (const bool golden_first : {true, false}) {
    const Comparison c =
        golden_first ? compare_trajectories(golden, longer) : compare_trajectories(longer, golden);
    ASSERT_TRUE(c.first_difference);
    EXPECT_TRUE(c.first_difference->event);
    EXPECT_EQ(c.first_difference->t, 1.0);  // where the extra roll begins
  }
  // The same 60° as two rolls of 30°: the first ends at 0.5 s, an event the golden has not.
  Scenario split = shipped("circle_roll");
  RollPhase half = std::get<RollPhase>(split.phases[0]);
  half.rotation = 30.0 * kDeg;
  half.duration = 0.5;
  split.phases = {half, half};
  const Comparison c = compare_trajectories(golden, run_table(split, "split.csv"));
  ASSERT_TRUE(c.first_difference);
  EXPECT_LE(c.first_difference->t, 0.5);
}

// The interpolant of the comparison on the circle roll (rows at CVODE's steps): at the
// midpoints between rows θ follows the closed form θ(t) = 60° s(t), and the interpolated
// joints and contact parameters keep each tip centre on the circle of radius R + r about the
// disk's centre at the angle u (the epicycloid's rolling circle): far below the 1e-7 the
// comparison allows.
TEST(CompareInTime, TheInterpolantFollowsTheCircleRollsClosedForm) {
  const Scenario sc = shipped("circle_roll");
  const TrajectoryTable t = run_table(sc, "circle.csv");
  ASSERT_GT(t.rows.size(), 50u);
  const std::size_t theta = t.column("theta");
  const double R = 2.0, r = sc.model.fingers[0].tip_radius;
  double worst_theta = 0.0, worst_tip = 0.0;
  for (std::size_t k = 0; k + 1 < t.rows.size(); ++k) {
    const double t0 = t.rows[k][0].value, t1 = t.rows[k + 1][0].value;
    if (t1 - t0 < 1e-9) continue;
    const double tm = 0.5 * (t0 + t1);
    worst_theta =
        std::max(worst_theta, std::abs(interpolate_at(t, theta, tm) - 60.0 * kDeg * quintic(tm)));
    const double th = interpolate_at(t, theta, tm);
    for (int f = 0; f < 2; ++f) {
      std::array<double, 3> q{};
      for (int j = 0; j < 3; ++j)
        q[static_cast<std::size_t>(j)] = interpolate_at(
            t, t.column("q" + std::to_string(f + 1) + "_" + std::to_string(j + 1)), tm);
      const double u = interpolate_at(t, t.column("u" + std::to_string(f + 1)), tm);
      const Vec2 tip =
          forward_kinematics(sc.model.fingers[static_cast<std::size_t>(f)], q).tip_centre();
      const Vec2 want = (R + r) * Vec2(std::cos(u + th), std::sin(u + th));
      worst_tip = std::max(worst_tip, (tip - want).norm());
    }
  }
  EXPECT_LT(worst_theta, 1e-11);
  EXPECT_LT(worst_tip, 1e-8);
  RecordProperty("worst_theta", std::to_string(worst_theta));
  RecordProperty("worst_tip", std::to_string(worst_tip));
  std::printf("interpolation error on the circle roll: theta %.3g, tip centre %.3g\n", worst_theta,
              worst_tip);
}

}  // namespace
}  // namespace fingergait::record
