// Tests the scene of a frame (frame_scene.h): the items it holds for a known state, the
// object at its pose, the links at the forward-kinematics positions (computed here by hand),
// the contacts and their friction sectors, the label, and the run's fixed view.
#include "fingergait/render/frame_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/curve.h"

namespace fingergait::render {
namespace {

constexpr double kTol = 1e-12;

// Two fingers on either side of the ellipse (4 cos u, 2.5 sin u), μ = 0.3.
sim::Model two_finger_model() {
  sim::Model m;
  m.curve = make_ellipse(4.0, 2.5);
  m.mu = 0.3;
  sim::FingerModel f1;
  f1.X_WB = Pose2{Vec2(-7.0, 1.0), -0.2};
  f1.links = {3.0, 2.5, 1.5};
  f1.link_width = 0.3;
  f1.tip_radius = 0.7;
  sim::FingerModel f2 = f1;
  f2.X_WB = Pose2{Vec2(6.5, -2.0), 2.9};
  f2.links = {2.0, 3.0, 1.0};
  f2.link_width = 0.25;
  f2.tip_radius = 0.5;
  m.fingers = {f1, f2};
  return m;
}

// Finger 1 touches at u = 1.2; finger 2 is free; the FC mode {1} is made up for the test.
sim::TrajectoryRow known_row() {
  sim::TrajectoryRow r;
  r.t = 1.25;
  r.phase = 3;
  r.kind = sim::PhaseKind::gait;
  r.X_WO = Pose2{Vec2(1.0, -0.5), 0.3};
  r.q = {{0.2, 0.3, -0.4}, {-0.5, 1.1, 0.7}};
  r.contacts = {sim::Contact{true, 1.2, 0.0}, sim::Contact{false, 0.0, 0.0}};
  r.fc = false;
  r.modes = {ContactMask{1}};
  return r;
}

// The joints of a 3R finger from the model's definition (model.h), independently of
// sim::forward_kinematics: φ_j = angle + q_1 + … + q_j, p_{j+1} = p_j + l_j (cos φ_j, sin φ_j).
std::array<Vec2, 4> joints_by_hand(const sim::FingerModel& f, const std::array<double, 3>& q) {
  std::array<Vec2, 4> p;
  p[0] = f.X_WB.p;
  double phi = f.X_WB.theta;
  for (int j = 0; j < 3; ++j) {
    phi += q[j];
    p[j + 1] = p[j] + f.links[j] * Vec2(std::cos(phi), std::sin(phi));
  }
  return p;
}

template <class T>
std::vector<T> items_of(const Scene& s) {
  std::vector<T> out;
  for (const Item& it : s.items)
    if (const T* p = std::get_if<T>(&it)) out.push_back(*p);
  return out;
}

bool same(const Color& a, const Color& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
}

View wide_view() { return View{-15.0, 15.0, -12.0, 12.0}; }

TEST(FrameScene, HoldsEveryItemInOrder) {
  const sim::Model m = two_finger_model();
  const Scene s = frame_scene(m, known_row(), FrameLabel{7, 1.0}, wide_view());
  // Object, mark line, arrowhead, mark dot; per finger base, 3 links, tip, 3 joints; per contact in
  // touch two sector edges and a point; the label.
  ASSERT_EQ(s.items.size(), 4u + 2u * 8u + 3u + 1u);
  EXPECT_TRUE(std::holds_alternative<FilledPolygon>(s.items.front()));
  EXPECT_TRUE(std::holds_alternative<Label>(s.items.back()));
  EXPECT_EQ(s.view.x_min, -15.0);
  EXPECT_EQ(s.view.y_max, 12.0);
  EXPECT_TRUE(same(s.background, kBackground));
}

TEST(FrameScene, ObjectPolygonAtThePose) {
  const sim::Model m = two_finger_model();
  const sim::TrajectoryRow row = known_row();
  const Scene s = frame_scene(m, row, FrameLabel{}, wide_view());
  const auto& obj = std::get<FilledPolygon>(s.items.front());
  EXPECT_TRUE(same(obj.fill, kObjectFill));
  ASSERT_EQ(obj.points.size(), static_cast<std::size_t>(kObjectSamples));

  // Every vertex, taken back into O, lies on the ellipse at its own parameter.
  const double c = std::cos(0.3), sn = std::sin(0.3);
  for (int k = 0; k < kObjectSamples; ++k) {
    const Vec2 d = obj.points[k] - Vec2(1.0, -0.5);
    const Vec2 p_O(c * d.x() + sn * d.y(), -sn * d.x() + c * d.y());
    const double u = kTwoPi * k / kObjectSamples;
    EXPECT_NEAR(p_O.x(), 4.0 * std::cos(u), kTol);
    EXPECT_NEAR(p_O.y(), 2.5 * std::sin(u), kTol);
  }

  // Its area centroid is the pose's position, its first vertex on O's x-axis.
  double a = 0.0, cx = 0.0, cy = 0.0;
  for (std::size_t i = 0; i < obj.points.size(); ++i) {
    const Vec2& p = obj.points[i];
    const Vec2& q = obj.points[(i + 1) % obj.points.size()];
    const double w = p.x() * q.y() - q.x() * p.y();
    a += w;
    cx += (p.x() + q.x()) * w;
    cy += (p.y() + q.y()) * w;
  }
  EXPECT_GT(a, 0.0);  // counter-clockwise
  EXPECT_NEAR(cx / (3.0 * a), 1.0, 1e-9);
  EXPECT_NEAR(cy / (3.0 * a), -0.5, 1e-9);
  EXPECT_NEAR(obj.points[0].x(), 1.0 + 4.0 * c, kTol);
  EXPECT_NEAR(obj.points[0].y(), -0.5 + 4.0 * sn, kTol);
  EXPECT_NEAR(0.5 * a, M_PI * 4.0 * 2.5, 0.01);
}

TEST(FrameScene, OrientationMarkAlongTheObjectXAxis) {
  const Scene s = frame_scene(two_finger_model(), known_row(), FrameLabel{}, wide_view());
  // A line along O's x-axis through the origin, three quarters of the way to the vertices
  // (±4) on either side, less the arrowhead at +x.
  const auto& line = std::get<Polyline>(s.items[1]);
  ASSERT_EQ(line.points.size(), 2u);
  EXPECT_TRUE(same(line.color, kObjectMark));
  const Vec2 o(1.0, -0.5), x_W(std::cos(0.3), std::sin(0.3));
  const double head = 0.08 * 4.0;
  EXPECT_NEAR((line.points[0] - (o - 3.0 * x_W)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((line.points[1] - (o + (3.0 - head) * x_W)).norm(), 0.0, 1e-9);
  // The head: a triangle whose tip is at +3 along x.
  const auto& arrow = std::get<FilledPolygon>(s.items[2]);
  ASSERT_EQ(arrow.points.size(), 3u);
  EXPECT_TRUE(same(arrow.fill, kObjectMark));
  EXPECT_NEAR((arrow.points[0] - (o + 3.0 * x_W)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((0.5 * (arrow.points[1] + arrow.points[2]) - (o + (3.0 - head) * x_W)).norm(), 0.0,
              1e-9);
  const auto& dot = std::get<Disk>(s.items[3]);
  EXPECT_NEAR((dot.centre - o).norm(), 0.0, kTol);
}

TEST(FrameScene, LinksAtTheForwardKinematicsPositions) {
  const sim::Model m = two_finger_model();
  const sim::TrajectoryRow row = known_row();
  const Scene s = frame_scene(m, row, FrameLabel{}, wide_view());
  for (std::size_t i = 0; i < 2; ++i) {
    const sim::FingerModel& f = m.fingers[i];
    const std::array<Vec2, 4> p = joints_by_hand(f, row.q[i]);
    const std::size_t first = 4 + 8 * i;                      // the finger's base plate
    const Color body = i == 0 ? kFingerActive : kFingerIdle;  // finger 1 is in the mode
    for (int j = 0; j < 3; ++j) {
      const auto& link = std::get<FilledPolygon>(s.items[first + 1 + j]);
      ASSERT_EQ(link.points.size(), 4u);
      EXPECT_TRUE(same(link.fill, body)) << "finger " << i + 1;
      // The short sides' midpoints are the joints; the short sides are link_width long
      // and perpendicular to the axis; the long sides are the link's length.
      const Vec2 a = 0.5 * (link.points[0] + link.points[3]);
      const Vec2 b = 0.5 * (link.points[1] + link.points[2]);
      EXPECT_NEAR((a - p[j]).norm(), 0.0, 1e-12) << "finger " << i + 1 << " link " << j + 1;
      EXPECT_NEAR((b - p[j + 1]).norm(), 0.0, 1e-12) << "finger " << i + 1 << " link " << j + 1;
      EXPECT_NEAR((link.points[3] - link.points[0]).norm(), f.link_width, 1e-12);
      EXPECT_NEAR((link.points[1] - link.points[0]).norm(), f.links[j], 1e-12);
      EXPECT_NEAR((link.points[3] - link.points[0]).dot(b - a), 0.0, 1e-12);
      // Counter-clockwise.
      EXPECT_GT(cross2(link.points[1] - link.points[0], link.points[2] - link.points[1]), 0.0);
      // link_rectangle() is the same rectangle.
      const std::vector<Vec2> r = link_rectangle(f, row.q[i], j);
      for (int k = 0; k < 4; ++k) EXPECT_NEAR((r[k] - link.points[k]).norm(), 0.0, kTol);
    }
    // The tip circle at the distal end of link 3, then the joints as small disks.
    const auto& tip = std::get<Disk>(s.items[first + 4]);
    EXPECT_NEAR((tip.centre - p[3]).norm(), 0.0, 1e-12);
    EXPECT_EQ(tip.radius, f.tip_radius);
    EXPECT_TRUE(same(tip.fill, body));
    for (int j = 0; j < 3; ++j) {
      const auto& joint = std::get<Disk>(s.items[first + 5 + j]);
      EXPECT_NEAR((joint.centre - p[j]).norm(), 0.0, 1e-12);
      EXPECT_LT(joint.radius, f.link_width);
      EXPECT_TRUE(same(joint.fill, kJoint));
    }
    // The base plate is centred on the base.
    const auto& base = std::get<FilledPolygon>(s.items[first]);
    Vec2 centre = Vec2::Zero();
    for (const Vec2& q : base.points) centre += 0.25 * q;
    EXPECT_NEAR((centre - f.X_WB.p).norm(), 0.0, 1e-12);
  }
}

TEST(FrameScene, ContactPointAndFrictionSectorIntoTheObject) {
  const sim::Model m = two_finger_model();
  const sim::TrajectoryRow row = known_row();
  const Scene s = frame_scene(m, row, FrameLabel{}, wide_view());
  // p_WC = X_WO p_O(1.2).
  const double u = 1.2, th = 0.3;
  const Vec2 p_O(4.0 * std::cos(u), 2.5 * std::sin(u));
  const Vec2 p_W = Vec2(1.0, -0.5) + Vec2(std::cos(th) * p_O.x() - std::sin(th) * p_O.y(),
                                          std::sin(th) * p_O.x() + std::cos(th) * p_O.y());
  const std::size_t first = 4 + 16;
  const auto& point = std::get<Disk>(s.items[first + 2]);
  EXPECT_TRUE(same(point.fill, kContact));
  EXPECT_NEAR((point.centre - p_W).norm(), 0.0, 1e-12);

  // The edges n ± μt in O: t ∝ p'(u) = (−4 sin u, 2.5 cos u), n = t turned by +90°.
  const Vec2 t_O = Vec2(-4.0 * std::sin(u), 2.5 * std::cos(u)).normalized();
  const Vec2 n_O(-t_O.y(), t_O.x());
  double angles[2];
  for (int e = 0; e < 2; ++e) {
    const auto& edge = std::get<Polyline>(s.items[first + e]);
    ASSERT_EQ(edge.points.size(), 2u);
    EXPECT_TRUE(same(edge.color, kContact));
    EXPECT_NEAR((edge.points[0] - p_W).norm(), 0.0, 1e-12);
    const Vec2 d_W = edge.points[1] - edge.points[0];
    const Vec2 d_O(std::cos(th) * d_W.x() + std::sin(th) * d_W.y(),
                   -std::sin(th) * d_W.x() + std::cos(th) * d_W.y());
    EXPECT_NEAR(d_O.norm(), kSectorLength * 4.0, 1e-9);
    // Along n + μt for the first edge, n − μt for the second.
    const Vec2 f = (n_O + (e == 0 ? 0.3 : -0.3) * t_O).normalized();
    EXPECT_NEAR((d_O.normalized() - f).norm(), 0.0, 1e-12);
    angles[e] = std::atan2(cross2(n_O, d_O), n_O.dot(d_O));
    // The edge's far end is inside the ellipse.
    const Vec2 end_O = p_O + d_O;
    EXPECT_LT(std::pow(end_O.x() / 4.0, 2) + std::pow(end_O.y() / 2.5, 2), 1.0);
  }
  // The sector's half-angle is atan μ on either side of the normal (t is n turned by −90°,
  // so n + μt lies clockwise of n).
  EXPECT_NEAR(angles[0], -std::atan(0.3), 1e-12);
  EXPECT_NEAR(angles[1], std::atan(0.3), 1e-12);
}

TEST(FrameScene, LabelText) {
  sim::TrajectoryRow row = known_row();
  EXPECT_EQ(frame_label_text(row, 7),
            "frame 7  t = 1.250  phase 3 (gait)  not force-closure  modes 1");
  row.fc = true;
  row.kind = sim::PhaseKind::roll;
  row.modes = {ContactMask{0b011}, ContactMask{0b110}};
  EXPECT_EQ(frame_label_text(row, 12),
            "frame 12  t = 1.250  phase 3 (roll)  force-closure  modes 12 23");
  row.fc = false;
  row.modes.clear();
  EXPECT_EQ(frame_label_text(row, 1), "frame 1  t = 1.250  phase 3 (roll)  not force-closure");

  const Scene s = frame_scene(two_finger_model(), known_row(), FrameLabel{7, 2.0}, wide_view());
  const auto& label = std::get<Label>(s.items.back());
  EXPECT_EQ(label.text, frame_label_text(known_row(), 7));
  EXPECT_EQ(label.size, 40.0);  // 20 px at pixel scale 2
  EXPECT_GT(label.x, 0.0);
  EXPECT_GT(label.y, label.size * 0.5);
}

TEST(FrameScene, NoModesNoHighlight) {
  sim::TrajectoryRow row = known_row();
  row.modes.clear();
  const Scene s = frame_scene(two_finger_model(), row, FrameLabel{}, wide_view());
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_TRUE(same(std::get<FilledPolygon>(s.items[4 + 8 * i + 1]).fill, kFingerIdle));
  // No contact in touch: no contact items.
  row.contacts[0].touching = false;
  EXPECT_EQ(frame_scene(two_finger_model(), row, FrameLabel{}, wide_view()).items.size(),
            4u + 16u + 1u);
}

TEST(FrameScene, RejectsARowOfAnotherHand) {
  sim::TrajectoryRow row = known_row();
  row.q.pop_back();
  EXPECT_THROW(frame_scene(two_finger_model(), row, FrameLabel{}, wide_view()),
               std::invalid_argument);
  EXPECT_THROW(fit_view(two_finger_model(), {}), std::invalid_argument);
}

TEST(FitView, ContainsEverythingAtEveryRowWithRoomForTheLabel) {
  const sim::Model m = two_finger_model();
  std::vector<sim::TrajectoryRow> rows;
  for (int k = 0; k < 5; ++k) {
    sim::TrajectoryRow r = known_row();
    r.X_WO = Pose2{Vec2(0.5 * k, -0.3 * k), 0.4 * k};
    r.q[0][0] += 0.1 * k;
    r.q[1][1] -= 0.2 * k;
    rows.push_back(r);
  }
  const View v = fit_view(m, rows);
  double left = 1e9, right = -1e9, top = -1e9, bottom = 1e9;
  for (const sim::TrajectoryRow& r : rows) {
    // Every item's points (disks with their radius) lie inside the view.
    for (const Item& it : frame_scene(m, r, FrameLabel{}, v).items) {
      std::vector<std::pair<Vec2, double>> pts;
      if (const auto* p = std::get_if<FilledPolygon>(&it))
        for (const Vec2& q : p->points) pts.emplace_back(q, 0.0);
      if (const auto* l = std::get_if<Polyline>(&it))
        for (const Vec2& q : l->points) pts.emplace_back(q, 0.0);
      if (const auto* d = std::get_if<Disk>(&it)) pts.emplace_back(d->centre, d->radius);
      for (const auto& [q, rad] : pts) {
        left = std::min(left, q.x() - rad);
        right = std::max(right, q.x() + rad);
        bottom = std::min(bottom, q.y() - rad);
        top = std::max(top, q.y() + rad);
      }
    }
  }
  // The bounds of the drawing, widened by 6% of its larger side, and by a further 10% of
  // the height at the top for the label.
  const double margin = 0.06 * std::max(right - left, top - bottom);
  EXPECT_NEAR(v.x_min, left - margin, 1e-9);
  EXPECT_NEAR(v.x_max, right + margin, 1e-9);
  EXPECT_NEAR(v.y_min, bottom - margin, 1e-9);
  EXPECT_NEAR(v.y_max, top + margin + 0.10 * (top - bottom + 2.0 * margin), 1e-9);
}

}  // namespace
}  // namespace fingergait::render
