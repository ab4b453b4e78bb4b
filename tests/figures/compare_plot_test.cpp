// Tests figures/src/compare_plot.cpp: the difference strips measure a − b as the comparison
// does (a known shift of θ and of one u), nothing is drawn outside the image, phases are
// shaded and the time where the trajectories part is marked.
#include "fingergait/figures/compare_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/types.h"
#include "fingergait/record/trajectory_csv.h"
#include "fingergait/sim/trajectory.h"

namespace fingergait::figures {
namespace {

using render::FilledPolygon;
using render::Item;
using render::Polyline;
using render::View;

// Two fingers rolling for 1 s (phase 0) then a gait lifting finger 2 (phase 1).
sim::Trajectory sample(double theta_shift, double u1_shift) {
  sim::Trajectory tr;
  for (int i = 0; i <= 40; ++i) {
    sim::TrajectoryRow r;
    r.t = 0.025 * i;
    r.phase = i <= 30 ? 0 : 1;
    r.kind = i <= 30 ? sim::PhaseKind::roll : sim::PhaseKind::gait;
    r.X_WO.theta = 0.5 * r.t * r.t + theta_shift;
    r.q = {{0.1 * i, 0.2, 0.3}, {0.4, 0.5, 0.6}};
    sim::Contact c1, c2;
    c1.touching = true;
    c1.u = 1.0 + 0.2 * r.t + u1_shift;
    c2.touching = i <= 30;
    c2.u = 4.0 - 0.1 * r.t;
    r.contacts = {c1, c2};
    r.fc = true;
    r.modes = {0b11};
    r.epsilon = 0.1 + 0.01 * r.t;
    r.clearance = 0.5;
    tr.rows.push_back(r);
  }
  return tr;
}

record::TrajectoryTable table(const sim::Trajectory& tr, const std::string& name) {
  return record::parse_trajectory_csv(record::trajectory_csv(tr, 2), name);
}

TEST(ComparePlot, TheStripsMeasureTheDifference) {
  const record::TrajectoryTable a = table(sample(0.0, 0.0), "a.csv");
  const record::TrajectoryTable same = table(sample(0.0, 0.0), "b.csv");
  const ComparePlot flat = compare_plot(a, same, record::compare_trajectories(a, same), "a", "b");
  ASSERT_EQ(flat.largest_difference.size(), 3u);
  for (const double d : flat.largest_difference) EXPECT_EQ(d, 0.0);

  const record::TrajectoryTable b = table(sample(2e-3, -5e-3), "b.csv");
  const record::Comparison c = record::compare_trajectories(a, b);
  ASSERT_TRUE(c.first_difference);
  const ComparePlot plot = compare_plot(a, b, c, "a.csv", "b.csv");
  EXPECT_NEAR(plot.largest_difference[0], 2e-3 / kDeg, 1e-9);  // θ in degrees
  EXPECT_NEAR(plot.largest_difference[1], 5e-3, 1e-12);        // u1
  EXPECT_NEAR(plot.largest_difference[2], 0.0, 1e-15);         // ε

  // Every point inside the image; a shaded phase (the second) and the red mark.
  const View& v = plot.scene.view;
  int shaded = 0, marks = 0;
  for (const Item& item : plot.scene.items) {
    if (const auto* l = std::get_if<Polyline>(&item)) {
      for (const Vec2& p : l->points) {
        EXPECT_GE(p.x(), v.x_min);
        EXPECT_LE(p.x(), v.x_max);
        EXPECT_GE(p.y(), v.y_min);
        EXPECT_LE(p.y(), v.y_max);
      }
      if (l->color.r > 0.8f && l->color.g < 0.2f) ++marks;
    }
    if (std::holds_alternative<FilledPolygon>(item)) ++shaded;
  }
  EXPECT_EQ(shaded, 3);  // phase 1 behind each of the three panels
  EXPECT_EQ(marks, 1);
  EXPECT_EQ(v.x_max - v.x_min, 1200.0);
}

TEST(ComparePlot, RejectsWhatItCannotDraw) {
  const record::TrajectoryTable a = table(sample(0.0, 0.0), "a.csv");
  const record::Comparison c = record::compare_trajectories(a, a);
  EXPECT_THROW(compare_plot(a, a, c, "a", "a", {100, 900}), std::invalid_argument);
  record::TrajectoryTable empty = a;
  empty.rows.clear();
  EXPECT_THROW(compare_plot(a, empty, c, "a", "b"), InputError);
  // A value no run holds (an edited file): refused, not drawn off every scale.
  record::TrajectoryTable huge = a;
  huge.rows.back()[0].value = 1e307;
  huge.rows.back()[0].text = "1e+307";
  try {
    compare_plot(a, huge, c, "a", "b");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "a.csv: the row at t = 1e+307 holds t = 1e+307, a magnitude beyond what a plot "
                 "can scale (1e100)");
  }
}

}  // namespace
}  // namespace fingergait::figures
