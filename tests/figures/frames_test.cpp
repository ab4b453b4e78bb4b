// Tests the frame export (frames.h): the frame times and the interpolation between rows
// (the slip within one slide), the trajectory.csv round trip (the slip and holding force of a
// slide included), the slide's sheet caption and the export's check of the slides, the box filter
// and the contact sheet's grid, and, drawn with the renderer, that the drawn pose agrees with the
// trajectory, that drawing needs no display, and that the files do not depend on the number of
// threads.
#include "fingergait/figures/frames.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/figures/frame_scene.h"
#include "fingergait/record/compare.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/render/renderer.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"
#include "frame_encoders.h"
#include "support/example_run.h"
#include "support/test_paths.h"

namespace fingergait::figures {
namespace {

using render::ImageRgba8;
using render::Item;
using render::pixel_map;
using render::PixelMap;
using render::Polyline;
using render::Renderer;
using render::RendererOptions;
using render::Scene;
using render::View;

namespace fs = std::filesystem;

using Example = test_support::ExampleRun;
const Example& example() { return test_support::example_run(); }

void expect_same_row(const sim::TrajectoryRow& a, const sim::TrajectoryRow& b) {
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.phase, b.phase);
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.X_WO.p.x(), b.X_WO.p.x());
  EXPECT_EQ(a.X_WO.p.y(), b.X_WO.p.y());
  EXPECT_EQ(a.X_WO.theta, b.X_WO.theta);
  ASSERT_EQ(a.q.size(), b.q.size());
  for (std::size_t i = 0; i < a.q.size(); ++i)
    for (std::size_t j = 0; j < 3; ++j) EXPECT_EQ(a.q[i][j], b.q[i][j]);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    EXPECT_EQ(a.contacts[i].touching, b.contacts[i].touching);
    if (a.contacts[i].touching) {
      EXPECT_EQ(a.contacts[i].u, b.contacts[i].u);
    }
  }
  EXPECT_EQ(a.fc, b.fc);
  EXPECT_EQ(a.modes, b.modes);
  EXPECT_EQ(a.epsilon, b.epsilon);
  EXPECT_EQ(a.clearance, b.clearance);
  EXPECT_EQ(a.residual, b.residual);
  EXPECT_EQ(a.slip, b.slip);
  EXPECT_EQ(a.holding_force, b.holding_force);
}

// A one-finger row whose every number is a linear function of t.
sim::TrajectoryRow linear_row(double t, int phase) {
  sim::TrajectoryRow r;
  r.t = t;
  r.phase = phase;
  r.kind = phase % 2 ? sim::PhaseKind::gait : sim::PhaseKind::roll;
  r.X_WO = Pose2{Vec2(1.0 + 2.0 * t, -3.0 * t), 0.5 * t};
  r.q = {{0.1 * t, -0.2 * t, 0.3 + 0.05 * t}};
  r.contacts = {sim::Contact{true, 1.0 + 0.1 * t, 0.0}};
  r.fc = phase % 2 == 0;
  r.modes = phase % 2 == 0 ? std::vector<ContactMask>{1} : std::vector<ContactMask>{};
  r.epsilon = 10.0 + phase;
  r.clearance = 20.0 + phase;
  r.residual = 30.0 + phase;
  return r;
}

TEST(FrameStates, FixedTimesFirstAndLastRowsExactly) {
  const std::vector<sim::TrajectoryRow>& rows = example().result.trajectory.rows;
  ASSERT_GT(rows.size(), 100u);
  const std::vector<FrameState> s = frame_states(rows, 40);
  ASSERT_EQ(s.size(), 40u);
  const double t0 = rows.front().t, t1 = rows.back().t;
  for (int k = 0; k < 40; ++k) {
    EXPECT_EQ(s[k].frame, k + 1);
    EXPECT_NEAR(s[k].row.t, t0 + (t1 - t0) * k / 39.0, 1e-12);
  }
  expect_same_row(s.front().row, rows.front());
  expect_same_row(s.back().row, rows.back());
  EXPECT_EQ(s.back().row.t, t1);
  EXPECT_EQ(s.front().row.t, t0);
  // The example rotates the ellipse by 120°.
  EXPECT_NEAR(s.back().row.X_WO.theta, 2.0 * M_PI / 3.0, 1e-9);
  // One frame: the first instant.
  const std::vector<FrameState> one = frame_states(rows, 1);
  ASSERT_EQ(one.size(), 1u);
  expect_same_row(one[0].row, rows.front());
}

TEST(FrameStates, LinearBetweenTheRowsAroundEachTime) {
  // Rows at uneven times, two of them at the same instant (a phase boundary).
  const std::vector<double> times = {0.0, 0.3, 1.0, 1.0, 2.5, 4.0};
  std::vector<sim::TrajectoryRow> rows;
  for (std::size_t i = 0; i < times.size(); ++i)
    rows.push_back(linear_row(times[i], static_cast<int>(i)));
  const std::vector<FrameState> s = frame_states(rows, 9);  // t = 0, 0.5, …, 4
  ASSERT_EQ(s.size(), 9u);
  for (int k = 0; k < 9; ++k) {
    const double t = 0.5 * k;
    const sim::TrajectoryRow& r = s[k].row;
    const sim::TrajectoryRow expect = linear_row(t, 0);
    EXPECT_DOUBLE_EQ(r.t, t);
    EXPECT_NEAR(r.X_WO.p.x(), expect.X_WO.p.x(), 1e-12) << "t = " << t;
    EXPECT_NEAR(r.X_WO.p.y(), expect.X_WO.p.y(), 1e-12) << "t = " << t;
    EXPECT_NEAR(r.X_WO.theta, expect.X_WO.theta, 1e-12) << "t = " << t;
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(r.q[0][j], expect.q[0][j], 1e-12) << "t = " << t;
    EXPECT_NEAR(r.contacts[0].u, expect.contacts[0].u, 1e-12) << "t = " << t;
    // The discrete fields come from the last row at or before t.
    int before = 0;
    for (std::size_t i = 0; i < times.size(); ++i)
      if (times[i] <= t) before = static_cast<int>(i);
    EXPECT_EQ(r.phase, before) << "t = " << t;
    EXPECT_EQ(r.kind, rows[before].kind);
    EXPECT_EQ(r.fc, rows[before].fc);
    EXPECT_EQ(r.modes, rows[before].modes);
    EXPECT_EQ(r.epsilon, rows[before].epsilon);
  }
  // t = 1 sits on the later of the two rows at 1.0, unchanged.
  expect_same_row(s[2].row, rows[3]);
}

TEST(FrameStates, AnglesAndParametersTakeTheShortWayRound) {
  sim::TrajectoryRow a = linear_row(0.0, 0), b = linear_row(1.0, 0);
  a.q[0][0] = M_PI - 0.1;
  b.q[0][0] = -M_PI + 0.1;  // 0.2 further on, across ±π
  a.contacts[0].u = kTwoPi - 0.1;
  b.contacts[0].u = 0.1;                                      // 0.2 further on, across 0
  const std::vector<FrameState> s = frame_states({a, b}, 5);  // t = 0, 0.25, 0.5, …
  EXPECT_NEAR(std::remainder(s[2].row.q[0][0] - M_PI, kTwoPi), 0.0, 1e-12);
  EXPECT_NEAR(s[1].row.contacts[0].u, kTwoPi - 0.05, 1e-12);
  EXPECT_NEAR(s[3].row.contacts[0].u, 0.05, 1e-12);
  EXPECT_NEAR(s[2].row.contacts[0].u, 0.0, 1e-12);
  EXPECT_GE(s[2].row.contacts[0].u, 0.0);
  EXPECT_LT(s[2].row.contacts[0].u, kTwoPi);
}

TEST(FrameStates, ContactsThatChangeAreNotInterpolated) {
  sim::TrajectoryRow a = linear_row(0.0, 1), b = linear_row(1.0, 1);
  a.contacts[0] = sim::Contact{false, 0.0, 0.0};
  b.contacts[0] = sim::Contact{true, 2.0, 0.0};
  std::vector<FrameState> s = frame_states({a, b}, 3);
  EXPECT_FALSE(s[1].row.contacts[0].touching);
  EXPECT_TRUE(s[2].row.contacts[0].touching);
  a.contacts[0] = sim::Contact{true, 1.5, 0.0};
  b.contacts[0] = sim::Contact{false, 0.0, 0.0};
  s = frame_states({a, b}, 3);
  EXPECT_TRUE(s[1].row.contacts[0].touching);
  EXPECT_EQ(s[1].row.contacts[0].u, 1.5);
}

// The slip within one slide phase is interpolated; across phases, or from a slide into a
// row of another kind, it is row i's.
TEST(FrameStates, SlipLinearWithinOneSlide) {
  sim::TrajectoryRow a = linear_row(0.0, 2), b = linear_row(1.0, 2);
  a.kind = b.kind = sim::PhaseKind::slide;
  a.slip = {0.4};
  b.slip = {-0.2};
  std::vector<FrameState> s = frame_states({a, b}, 5);  // t = 0, 0.25, …, 1
  EXPECT_NEAR(s[1].row.slip[0], 0.25, 1e-15);
  EXPECT_NEAR(s[2].row.slip[0], 0.1, 1e-15);
  EXPECT_EQ(s[4].row.slip[0], -0.2);
  b.phase = 3;
  s = frame_states({a, b}, 5);
  EXPECT_EQ(s[1].row.slip[0], 0.4);
  EXPECT_EQ(s[3].row.slip[0], 0.4);
  b.phase = 2;
  b.kind = sim::PhaseKind::roll;
  s = frame_states({a, b}, 5);
  EXPECT_EQ(s[2].row.slip[0], 0.4);
}

TEST(FrameStates, RejectsBadInput) {
  const std::vector<sim::TrajectoryRow> rows = {linear_row(0.0, 0), linear_row(1.0, 0)};
  EXPECT_THROW(frame_states(rows, 0), InputError);
  EXPECT_THROW(frame_states({}, 40), InputError);
  EXPECT_THROW(frame_states({linear_row(1.0, 0), linear_row(0.5, 0)}, 4), InputError);
  EXPECT_THROW(frame_states({linear_row(0.0, 0), linear_row(NAN, 0)}, 4), InputError);
}

TEST(TrajectoryRows, RoundTripThroughTrajectoryCsv) {
  const sim::Trajectory& tr = example().result.trajectory;
  const int n = static_cast<int>(example().scenario.model.fingers.size());
  const record::TrajectoryTable table =
      record::parse_trajectory_csv(record::trajectory_csv(tr, n), "test.csv");
  const std::vector<sim::TrajectoryRow> rows = record::trajectory_rows(table);
  ASSERT_EQ(rows.size(), tr.rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    expect_same_row(rows[i], tr.rows[i]);
    if (HasFatalFailure() || HasNonfatalFailure()) break;
  }
  // A mode naming a fifth finger of a three-finger hand.
  std::string csv = record::trajectory_csv(tr, n);
  const std::size_t at = csv.find(",12,");
  ASSERT_NE(at, std::string::npos);
  csv.replace(at, 4, ",15,");
  EXPECT_THROW(record::trajectory_rows(record::parse_trajectory_csv(csv, "bad.csv")), InputError);
}

// scenarios/ellipse_slide.yaml through trajectory.csv: its slide rows' slip velocities and
// holding forces come back exactly, as `fingergait render` reads them.
TEST(TrajectoryRows, SlipAndHoldingForceRoundTrip) {
  const sim::Scenario sc =
      record::load_scenario(std::string(FINGERGAIT_SOURCE_DIR) + "/scenarios/ellipse_slide.yaml");
  const sim::RunResult result = sim::run_scenario(sc);
  ASSERT_FALSE(result.failure) << result.failure->what();
  const sim::Trajectory& tr = result.trajectory;
  const int n = static_cast<int>(sc.model.fingers.size());
  const std::vector<sim::TrajectoryRow> rows = record::trajectory_rows(
      record::parse_trajectory_csv(record::trajectory_csv(tr, n), "slide.csv"));
  ASSERT_EQ(rows.size(), tr.rows.size());
  int slipping = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    expect_same_row(rows[i], tr.rows[i]);
    if (HasFatalFailure() || HasNonfatalFailure()) break;
    if (rows[i].kind == sim::PhaseKind::slide && rows[i].slip[0] != 0.0) ++slipping;
  }
  EXPECT_GT(slipping, 10);
}

// The slip arrow of a simulated slide points where the slider's contact point really moves
// over the object from one row to the next (the object held still in both shipped slides),
// and the friction arrow leans the same way (the tip drags the object along).
TEST(FrameScene, SlipArrowPointsWhereTheContactMoves) {
  for (const char* name : {"ellipse_slide", "ellipse_slide_relocate"}) {
    SCOPED_TRACE(name);
    const sim::Scenario sc =
        record::load_scenario(std::string(FINGERGAIT_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    const sim::RunResult result = sim::run_scenario(sc);
    ASSERT_FALSE(result.failure) << result.failure->what();
    const std::vector<sim::TrajectoryRow>& rows = result.trajectory.rows;
    const Curve& curve = *sc.model.curve;
    int checked = 0;
    for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
      const sim::TrajectoryRow& a = rows[k];
      const sim::TrajectoryRow& b = rows[k + 1];
      const sim::SlidePhase* slide = row_slide(a, sc.phases);
      if (slide == nullptr || b.phase != a.phase) continue;
      const auto f = static_cast<std::size_t>(slide->finger);
      if (std::abs(a.slip[f]) < 1e-3) continue;
      const Vec2 moved = transform(b.X_WO, curve.point(b.contacts[f].u)) -
                         transform(a.X_WO, curve.point(a.contacts[f].u));
      const Scene scene = frame_scene(sc.model, a, FrameLabel{}, View{-10, 10, -10, 10}, slide);
      std::optional<Vec2> slip, friction;
      for (const Item& it : scene.items)
        if (const auto* l = std::get_if<Polyline>(&it)) {
          const Vec2 d = (l->points.back() - l->points.front()).normalized();
          if (l->color.r == kSlip.r && l->color.g == kSlip.g && l->color.b == kSlip.b) slip = d;
          if (l->color.r == kFriction.r && l->color.g == kFriction.g && l->color.b == kFriction.b)
            friction = d;
        }
      ASSERT_TRUE(slip && friction) << "t = " << a.t;
      EXPECT_GT(slip->dot(moved.normalized()), 0.99) << "t = " << a.t;
      EXPECT_GT(friction->dot(*slip), 0.0) << "t = " << a.t;
      ++checked;
    }
    EXPECT_GT(checked, 20);
  }
}

// With a load the frame draws the contact forces of the entry that needs the most: one
// arrow per holder, the longest kLoadLength ρ, the arrows' forces summing with the load to
// zero (the directions weighted by the lengths, which are proportional to the forces), and
// the legend in the label; without one, none of it.
TEST(FrameScene, ALoadsContactForcesAsArrowsWithALegend) {
  sim::Scenario sc = record::load_scenario(std::string(FINGERGAIT_SOURCE_DIR) +
                                           "/scenarios/ellipse_rotate_120.yaml");
  sc.phases.resize(1);
  const sim::RunResult plain = sim::run_scenario(sc);
  ASSERT_FALSE(plain.failure);
  const auto arrows = [](const Scene& scene) {
    std::vector<Vec2> out;
    for (const Item& it : scene.items)
      if (const auto* l = std::get_if<Polyline>(&it))
        if (l->color.r == kLoadForce.r && l->color.g == kLoadForce.g && l->color.b == kLoadForce.b)
          out.push_back(l->points.back() - l->points.front());
    return out;
  };
  const auto label = [](const Scene& scene) {
    for (const Item& it : scene.items)
      if (const auto* l = std::get_if<render::Label>(&it)) return l->text;
    return std::string();
  };
  const View view{-10, 10, -10, 10};
  const Scene without = frame_scene(sc.model, plain.trajectory.rows[5], FrameLabel{}, view);
  EXPECT_TRUE(arrows(without).empty());
  EXPECT_EQ(label(without).find("load"), std::string::npos);
  sim::Load gravity;
  gravity.gravity = Vec2(0.0, -9.81);
  gravity.mass = 1.0;
  sc.model.loads = {gravity};
  const sim::RunResult loaded = sim::run_scenario(sc);
  ASSERT_FALSE(loaded.failure);
  const sim::TrajectoryRow& row = loaded.trajectory.rows[5];
  const Scene scene = frame_scene(sc.model, row, FrameLabel{}, view);
  const std::vector<Vec2> a = arrows(scene);
  ASSERT_EQ(a.size(), 2u);  // fingers 1 and 2 hold in the first roll
  const double rho = sc.model.curve->max_radius();
  // The shafts end a head's length short of the tips: with it the longest is kLoadLength ρ,
  // and the forces balance
  // the weight up to the scale (the load's torque about the origin aside, which the
  // contacts' moments take).
  Vec2 sum = Vec2::Zero();
  for (const Vec2& d : a) sum += d + kArrowHead * rho * d.normalized();
  EXPECT_GT(sum.normalized().y(), 0.999) << sum.transpose();
  EXPECT_NEAR(std::max(a[0].norm(), a[1].norm()) + kArrowHead * rho, kLoadLength * rho, 1e-9);
  EXPECT_NE(label(scene).find("  load 1: largest force "), std::string::npos) << label(scene);
}

TEST(BoxDownscale, MeanOfEachBlockRounded) {
  ImageRgba8 img{5, 3, std::vector<std::uint8_t>(4 * 15)};
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x)
      for (int c = 0; c < 4; ++c)
        img.pixels[4 * (y * 5 + x) + c] = static_cast<std::uint8_t>(10 * x + 50 * y + c);
  const ImageRgba8 out = box_downscale(img, 2);
  ASSERT_EQ(out.width, 2);
  ASSERT_EQ(out.height, 1);
  // Block (0,0): x 0..1, y 0..1 → mean 10·0.5 + 50·0.5 + c = 30 + c.
  EXPECT_EQ(out.at(0, 0)[0], 30);
  EXPECT_EQ(out.at(0, 0)[3], 33);
  EXPECT_EQ(out.at(1, 0)[0], 50);  // x 2..3: 25 + 25
  EXPECT_EQ(box_downscale(img, 1).pixels, img.pixels);
}

TEST(SheetLayout, EightColumnsLikeFig8) {
  const SheetLayout l = sheet_layout(960, 720, 40);
  EXPECT_EQ(l.columns, 8);
  EXPECT_EQ(l.rows, 5);
  EXPECT_EQ(l.factor, 4);
  EXPECT_EQ(l.thumb_width, 240);
  EXPECT_EQ(l.thumb_height, 180);
  EXPECT_EQ(l.width, l.gap + 8 * (240 + l.gap));
  EXPECT_EQ(l.cell_x(9), l.cell_x(1));
  EXPECT_GT(l.cell_y(8), l.cell_y(7) + 180);
  // Many frames still fit on a sheet.
  const SheetLayout big = sheet_layout(960, 720, 10000);
  EXPECT_LE(big.width, kMaxFrameSide);
  EXPECT_LE(big.height, kMaxFrameSide);
  EXPECT_EQ(sheet_layout(960, 720, 3).columns, 3);
}

TEST(ContactSheet, EachThumbnailInItsCellWithItsNumberUnder) {
  const SheetLayout l = sheet_layout(960, 720, 10);  // 240 x 180 thumbnails, 8 columns
  ASSERT_EQ(l.thumb_width, 240);
  std::vector<ImageRgba8> thumbs;
  for (int k = 0; k < 10; ++k)
    thumbs.push_back(ImageRgba8{
        240, 180, std::vector<std::uint8_t>(4 * 240 * 180, static_cast<std::uint8_t>(10 * k))});
  // A renderer too small for all ten captions at once: they take several drawings.
  Renderer renderer(RendererOptions{.width = 500, .height = 30});
  const ImageRgba8 sheet = contact_sheet(l, thumbs, renderer);
  ASSERT_EQ(sheet.width, l.width);
  ASSERT_EQ(sheet.height, l.height);
  for (int k = 0; k < 10; ++k) {
    const int x = l.cell_x(k), y = l.cell_y(k);
    EXPECT_EQ(sheet.at(x, y)[0], 10 * k) << "cell " << k;
    EXPECT_EQ(sheet.at(x + 239, y + 179)[1], 10 * k) << "cell " << k;
    EXPECT_EQ(sheet.at(x - 1, y)[0], 150) << "cell " << k;  // the grey frame
    // Dark pixels of the number in the caption strip, centred under the thumbnail.
    int dark = 0;
    double sx = 0.0;
    for (int yy = y + 181; yy < y + 180 + l.caption; ++yy)
      for (int xx = x; xx < x + 240; ++xx)
        if (sheet.at(xx, yy)[0] < 128) {
          ++dark;
          sx += xx + 0.5;
        }
    EXPECT_GT(dark, 5) << "cell " << k;
    if (dark > 0) {
      EXPECT_NEAR(sx / dark, x + 120.0, 3.0) << "cell " << k;
    }
  }
  EXPECT_EQ(sheet.at(sheet.width - 1, sheet.height - 1)[0], 255);  // white elsewhere
}

// Captions as the export writes them: legible (at least 11 px tall at the default size, the
// frame's own label being about 5 px in its thumbnail), inside the strip, across most of it.
TEST(ContactSheet, CaptionsSayTheTimeThePhaseAndTheModesLegibly) {
  sim::TrajectoryRow row;
  row.t = 1.6274;
  row.kind = sim::PhaseKind::roll;
  row.fc = true;
  row.modes = {0b011, 0b110};
  EXPECT_EQ(sheet_caption_text(row, 7), "7   t 1.627   roll   FC 12 23");
  row.fc = false;
  row.kind = sim::PhaseKind::gait;
  EXPECT_EQ(sheet_caption_text(row, 12), "12   t 1.627   gait   not FC");
  // A slide's caption names its sliding finger.
  row.kind = sim::PhaseKind::slide;
  row.fc = true;
  row.modes = {0b110};
  sim::SlidePhase slide;
  slide.finger = 0;
  EXPECT_EQ(sheet_caption_text(row, 20, &slide), "20   t 1.627   slide 1   FC 23");
  EXPECT_EQ(sheet_caption_text(row, 20), "20   t 1.627   slide   FC 23");

  const SheetLayout l = sheet_layout(960, 720, 3);
  std::vector<ImageRgba8> thumbs(
      3, ImageRgba8{240, 180, std::vector<std::uint8_t>(4 * 240 * 180, 255)});
  const std::vector<std::string> captions{
      "1   t 0.000   roll   FC 12", "2   t 0.282   gait   FC 13", "3   t 11.000   roll   not FC"};
  Renderer renderer(RendererOptions{.width = 960, .height = 720});
  const ImageRgba8 sheet = contact_sheet(l, thumbs, renderer, captions);
  for (int k = 0; k < 3; ++k) {
    const int x = l.cell_x(k), y = l.cell_y(k) + 181;
    int top = l.caption, bottom = -1, left = 240, right = -1;
    for (int yy = 0; yy < l.caption - 1; ++yy)
      for (int xx = 0; xx < 240; ++xx)
        if (sheet.at(x + xx, y + yy)[0] < 128) {
          top = std::min(top, yy);
          bottom = std::max(bottom, yy);
          left = std::min(left, xx);
          right = std::max(right, xx);
        }
    ASSERT_GE(bottom, 0) << "caption " << k;
    EXPECT_GE(bottom - top + 1, 11) << "caption " << k;   // digits and capitals, in pixels
    EXPECT_GT(right - left + 1, 120) << "caption " << k;  // across half the strip or more
    EXPECT_GT(left, 0) << "caption " << k;                // not cut at the strip's sides
    EXPECT_LT(right, 239) << "caption " << k;
  }
  EXPECT_THROW(contact_sheet(l, thumbs, renderer, {"only one"}), std::invalid_argument);
}

// The object's fill-colour pixels of an image: their centroid and the angle of their
// principal axis (from the second moments), in pixels (x right, y down, centres at +0.5).
struct Blob {
  double n = 0.0, cx = 0.0, cy = 0.0, angle = 0.0;
};
Blob object_blob(const ImageRgba8& img) {
  const int fr = static_cast<int>(std::lround(kObjectFill.r * 255.0f));
  const int fg = static_cast<int>(std::lround(kObjectFill.g * 255.0f));
  const int fb = static_cast<int>(std::lround(kObjectFill.b * 255.0f));
  double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto p = img.at(x, y);
      if (std::abs(p[0] - fr) > 3 || std::abs(p[1] - fg) > 3 || std::abs(p[2] - fb) > 3) continue;
      const double px = x + 0.5, py = y + 0.5;
      n += 1.0;
      sx += px;
      sy += py;
      sxx += px * px;
      syy += py * py;
      sxy += px * py;
    }
  Blob b;
  b.n = n;
  if (n == 0.0) return b;
  b.cx = sx / n;
  b.cy = sy / n;
  Eigen::Matrix2d c;
  c << sxx / n - b.cx * b.cx, sxy / n - b.cx * b.cy, sxy / n - b.cx * b.cy, syy / n - b.cy * b.cy;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(c);
  const Eigen::Vector2d major = es.eigenvectors().col(1);  // largest eigenvalue
  b.angle = std::atan2(major.y(), major.x());
  return b;
}

TEST(FrameExport, DrawnPoseAgreesWithTheTrajectory) {
  const Example& ex = example();
  const std::vector<sim::TrajectoryRow>& rows = ex.result.trajectory.rows;
  const std::vector<FrameState> states = frame_states(rows, 40);
  const View view = fit_view(ex.scenario.model, rows);
  const PixelMap map = pixel_map(view, 960, 720);
  Renderer renderer(RendererOptions{.width = 960, .height = 720});
  for (const int k : {1, 6, 8, 13, 20, 26, 33, 40}) {
    const sim::TrajectoryRow& r = states[k - 1].row;
    const ImageRgba8 img =
        renderer.draw(frame_scene(ex.scenario.model, r, FrameLabel{k, 1.0}, view));
    const Blob b = object_blob(img);
    // The ellipse covers π a b scale² pixels, less its outline and what is drawn on it.
    const double area = M_PI * 4.0 * 2.5 * map.scale * map.scale;
    EXPECT_GT(b.n, 0.9 * area) << "frame " << k;
    const Vec2 c = map.to_pixel(r.X_WO.p);
    EXPECT_NEAR(b.cx, c.x(), 1.0) << "frame " << k;
    EXPECT_NEAR(b.cy, c.y(), 1.0) << "frame " << k;
    // θ in the image is −θ (y down); the ellipse's axis is θ modulo 180°.
    const double d = std::remainder(b.angle - (-r.X_WO.theta), M_PI);
    EXPECT_NEAR(d * 180.0 / M_PI, 0.0, 1.0) << "frame " << k << ", theta " << r.X_WO.theta;
    std::printf("frame %2d: centroid off by (%+.3f, %+.3f) px, axis off by %+.3f deg\n", k,
                b.cx - c.x(), b.cy - c.y(), d * 180.0 / M_PI);
  }
}

TEST(FrameExport, DrawsWithoutADisplay) {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  const Example& ex = example();
  const std::vector<sim::TrajectoryRow>& rows = ex.result.trajectory.rows;
  Renderer renderer(RendererOptions{.width = 320, .height = 240});
  const ImageRgba8 img =
      renderer.draw(frame_scene(ex.scenario.model, rows.front(), FrameLabel{1, 240.0 / 720.0},
                                fit_view(ex.scenario.model, rows)));
  EXPECT_EQ(img.width, 320);
  EXPECT_GT(object_blob(img).n, 1000.0);
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FrameExport, FilesIndependentOfThreadCount) {
  const Example& ex = example();
  const fs::path base =
      fs::temp_directory_path() / ("fingergait_frames_test_" + std::to_string(::getpid()));
  fs::remove_all(base);
  std::vector<fs::path> dirs;
  // 1, 2 and 3 threads, and 2 with a renderer set up beforehand (ExportOptions::renderer).
  render::RendererThread shared(render::RendererOptions{.width = 480, .height = 360},
                                render::opaque_warm_up());
  for (const int variant : {1, 2, 3, 4}) {
    const int threads = variant == 4 ? 2 : variant;
    const fs::path dir = base / std::to_string(variant);
    fs::create_directories(dir / "frames");
    // A frame left by an earlier, longer export, and a file that is not a frame.
    std::ofstream(dir / "frames" / "frame_0009.png") << "stale";
    std::ofstream(dir / "frames" / "notes.txt") << "kept";
    ExportOptions o;
    o.count = 8;
    o.width = 480;
    o.height = 360;
    o.threads = threads;
    if (variant == 4) o.renderer = &shared;
    int calls = 0;
    double last = 0.0;
    bool increasing = true;
    const ExportResult r =
        export_frames(ex.scenario.model, ex.result.trajectory.rows, dir, o, [&](double f) {
          increasing &= f > last;
          last = f;
          ++calls;
        });
    EXPECT_EQ(r.frames, 8);
    EXPECT_EQ(r.threads, threads);
    EXPECT_EQ(calls, 9);
    EXPECT_TRUE(increasing);
    EXPECT_EQ(last, 1.0);
    const SheetLayout l = sheet_layout(480, 360, 8);
    EXPECT_EQ(r.sheet_width, l.width);
    EXPECT_EQ(r.sheet_height, l.height);
    EXPECT_FALSE(fs::exists(dir / "frames" / "frame_0009.png"));
    EXPECT_TRUE(fs::exists(dir / "frames" / "notes.txt"));
    dirs.push_back(dir);
  }
  std::vector<std::string> names;
  for (int k = 1; k <= 8; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frames/frame_%04d.png", k);
    names.push_back(name);
  }
  names.push_back("contact_sheet.png");
  for (const std::string& name : names) {
    const std::string a = bytes_of(dirs[0] / name);
    ASSERT_GT(a.size(), 8u) << name;
    EXPECT_EQ(a.substr(1, 3), "PNG") << name;
    for (std::size_t d = 1; d < dirs.size(); ++d)
      EXPECT_TRUE(a == bytes_of(dirs[d] / name))
          << name << " differs between variant 1 and " << d + 1;
  }
  // Only the frames and the sheet: no temporary files left behind.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dirs[1] / "frames")) ++files;
  EXPECT_EQ(files, 9u);
  fs::remove_all(base);
}

// The encoders run every submitted job once, on the image as it was drawn, with no more
// than encoders + 2 buffers in flight; with 0 encoders the job runs inside submit.
TEST(FrameEncoders, RunsEveryJobOnceOnItsImage) {
  for (const int encoders : {0, 1, 3}) {
    std::mutex m;
    std::vector<int> seen(50, 0);
    std::atomic<int> in_flight{0}, most{0};
    bool pixels_ok = true;
    {
      internal::FrameEncoders pool(encoders, [&](int frame, const ImageRgba8& image) {
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        const std::lock_guard lock(m);
        ++seen[static_cast<std::size_t>(frame)];
        pixels_ok &= image.width == frame + 1 && image.pixels.size() == 1 &&
                     image.pixels[0] == static_cast<std::uint8_t>(frame);
        --in_flight;
      });
      for (int k = 0; k < 50; ++k) {
        ImageRgba8& image = pool.acquire();
        most = std::max(most.load(), ++in_flight);
        image.width = k + 1;
        image.pixels.assign(1, static_cast<std::uint8_t>(k));
        pool.submit(k, image);
      }
      pool.finish();
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 50) << encoders << " encoders";
    EXPECT_TRUE(pixels_ok) << encoders << " encoders";
    EXPECT_LE(most.load(), encoders > 0 ? encoders + 2 : 1) << encoders << " encoders";
  }
}

// A job's error reaches the drawing thread (from acquire, submit or finish), and the pool
// still stops and joins its threads.
TEST(FrameEncoders, AJobsErrorReachesTheDrawingThread) {
  for (const int encoders : {0, 2}) {
    bool caught = false;
    try {
      internal::FrameEncoders pool(encoders, [](int frame, const ImageRgba8&) {
        if (frame == 3) throw std::runtime_error("disk full at frame 3");
      });
      for (int k = 0; k < 40; ++k) pool.submit(k, pool.acquire());
      pool.finish();
    } catch (const std::runtime_error& e) {
      caught = std::string(e.what()) == "disk full at frame 3";
    }
    EXPECT_TRUE(caught) << encoders << " encoders";
  }
}

TEST(FrameExport, RejectsBadOptions) {
  const Example& ex = example();
  const fs::path dir = fs::temp_directory_path();
  ExportOptions o;
  o.width = 0;
  EXPECT_THROW(export_frames(ex.scenario.model, ex.result.trajectory.rows, dir, o), InputError);
  o.width = kMaxFrameSide + 1;
  EXPECT_THROW(export_frames(ex.scenario.model, ex.result.trajectory.rows, dir, o), InputError);
  o = ExportOptions{};
  o.count = 0;
  EXPECT_THROW(export_frames(ex.scenario.model, ex.result.trajectory.rows, dir, o), InputError);
}

// A slide row whose phase the scenario has as a roll: refused before anything is drawn.
TEST(FrameExport, RejectsASlideTheScenarioDoesNotHave) {
  const Example& ex = example();
  std::vector<sim::TrajectoryRow> rows = ex.result.trajectory.rows;
  ASSERT_FALSE(ex.scenario.phases.empty());
  ASSERT_TRUE(std::holds_alternative<sim::RollPhase>(ex.scenario.phases[0]));
  rows[3].kind = sim::PhaseKind::slide;
  rows[3].phase = 0;
  const fs::path dir =
      fs::temp_directory_path() / ("fingergait_bad_slide_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  ExportOptions o;
  o.count = 2;
  o.width = 64;
  o.height = 48;
  EXPECT_THROW(export_frames(ex.scenario.model, rows, ex.scenario.phases, dir, o), InputError);
  EXPECT_FALSE(fs::exists(dir / "frames"));
  EXPECT_FALSE(fs::exists(dir / "contact_sheet.png"));
  // The phases of the run itself: no slide row, drawn.
  EXPECT_EQ(export_frames(ex.scenario.model, ex.result.trajectory.rows, ex.scenario.phases, dir, o)
                .frames,
            2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fingergait::figures
