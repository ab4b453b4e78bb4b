// Tests the scene of a frame (frame_scene.h): the items it holds for a known state, the
// object at its pose, the links at the forward-kinematics positions (computed here by hand),
// the contacts and their friction sectors, the label, the run's fixed view, and a slide row's
// sliding finger: its colour, its slip and friction arrows, its label and its phase lookup.
#include "fingergait/figures/frame_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/error.h"

namespace fingergait::figures {
namespace {

using render::Color;
using render::Disk;
using render::FilledPolygon;
using render::Item;
using render::Label;
using render::Polyline;
using render::Scene;
using render::View;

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

// ---- a slide row -------------------------------------------------------------------------

// Finger 1 slides at u = 1.2 with slip velocity v_t (μ_k = 0.2, not the model's μ = 0.3),
// finger 2 holds at u = 4.5; phase 1 of slide_phases() is the slide.
sim::TrajectoryRow slide_row(double v_t) {
  sim::TrajectoryRow r = known_row();
  r.phase = 1;
  r.kind = sim::PhaseKind::slide;
  r.contacts = {sim::Contact{true, 1.2, 0.0}, sim::Contact{true, 4.5, 0.0}};
  r.slip = {v_t, 0.0};
  r.fc = false;
  r.modes = {ContactMask{0b10}};
  return r;
}

sim::SlidePhase the_slide() {
  sim::SlidePhase s;
  s.finger = 0;
  s.mu_kinetic = 0.2;
  return s;
}

std::vector<sim::Phase> slide_phases() { return {sim::RollPhase{}, the_slide(), sim::GaitPhase{}}; }

// The world contact point, tangent and inward normal of the ellipse (4 cos u, 2.5 sin u) at u,
// at the pose of known_row(), by hand: t ∝ p'(u), n = t turned by +90°.
struct ContactFrame {
  Vec2 p_WC, t_W, n_W;
};
ContactFrame contact_by_hand(double u) {
  const double th = 0.3, c = std::cos(th), sn = std::sin(th);
  const auto R = [&](const Vec2& v) {
    return Vec2(c * v.x() - sn * v.y(), sn * v.x() + c * v.y());
  };
  const Vec2 t_O = Vec2(-4.0 * std::sin(u), 2.5 * std::cos(u)).normalized();
  return {Vec2(1.0, -0.5) + R(Vec2(4.0 * std::cos(u), 2.5 * std::sin(u))), R(t_O),
          R(Vec2(-t_O.y(), t_O.x()))};
}

bool same_points(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) return false;
  return true;
}

// Two items equal in every field.
bool same_item(const Item& a, const Item& b) {
  if (a.index() != b.index()) return false;
  if (const auto* p = std::get_if<FilledPolygon>(&a)) {
    const auto& q = std::get<FilledPolygon>(b);
    return same_points(p->points, q.points) && same(p->fill, q.fill) &&
           same(p->outline, q.outline) && p->outline_width == q.outline_width;
  }
  if (const auto* p = std::get_if<Polyline>(&a)) {
    const auto& q = std::get<Polyline>(b);
    return same_points(p->points, q.points) && same(p->color, q.color) && p->width == q.width &&
           p->closed == q.closed;
  }
  if (const auto* p = std::get_if<Disk>(&a)) {
    const auto& q = std::get<Disk>(b);
    return p->centre == q.centre && p->radius == q.radius && same(p->fill, q.fill) &&
           same(p->outline, q.outline) && p->outline_width == q.outline_width;
  }
  const auto& p = std::get<Label>(a);
  const auto& q = std::get<Label>(b);
  return p.x == q.x && p.y == q.y && p.text == q.text && p.size == q.size && same(p.color, q.color);
}

// The unit direction of a two-point polyline.
Vec2 direction(const Polyline& l) { return (l.points[1] - l.points[0]).normalized(); }

TEST(FrameSceneSlide, TheSliderInItsColourWithItsSlipAndFrictionArrows) {
  const sim::Model m = two_finger_model();
  const sim::SlidePhase slide = the_slide();
  for (const double v_t : {0.7, -0.4}) {
    SCOPED_TRACE("v_t = " + std::to_string(v_t));
    const Scene s = frame_scene(m, slide_row(v_t), FrameLabel{}, wide_view(), &slide);
    // Object 4, fingers 2 × 8, finger 2's contact 3; the slider's two sector edges, the slip
    // arrow and the friction arrow (shaft and head each) and its ring; the label.
    ASSERT_EQ(s.items.size(), 4u + 16u + 3u + 7u + 1u);

    // Finger 1's links and tip in the slider's colour, finger 2 (in the mode {2}) in orange.
    for (int j = 1; j <= 3; ++j) {
      EXPECT_TRUE(same(std::get<FilledPolygon>(s.items[4 + j]).fill, kFingerSliding));
      EXPECT_TRUE(same(std::get<FilledPolygon>(s.items[12 + j]).fill, kFingerActive));
    }
    EXPECT_TRUE(same(std::get<Disk>(s.items[4 + 4]).fill, kFingerSliding));
    EXPECT_TRUE(same(std::get<Disk>(s.items[12 + 4]).fill, kFingerActive));

    // Finger 2's contact as before: red edges and a red point at u = 4.5.
    const ContactFrame c2 = contact_by_hand(4.5);
    for (int e = 0; e < 2; ++e)
      EXPECT_TRUE(same(std::get<Polyline>(s.items[20 + e]).color, kContact));
    const auto& point2 = std::get<Disk>(s.items[22]);
    EXPECT_TRUE(same(point2.fill, kContact));
    EXPECT_NEAR((point2.centre - c2.p_WC).norm(), 0.0, 1e-12);

    // The slider's sector: the edges n ± μ t (the model's μ) in the slider's colour.
    const ContactFrame c = contact_by_hand(1.2);
    for (int e = 0; e < 2; ++e) {
      const auto& edge = std::get<Polyline>(s.items[23 + e]);
      EXPECT_TRUE(same(edge.color, kFingerSliding));
      EXPECT_NEAR((edge.points[0] - c.p_WC).norm(), 0.0, 1e-12);
      const Vec2 f = (c.n_W + (e == 0 ? 0.3 : -0.3) * c.t_W).normalized();
      EXPECT_NEAR((direction(edge) - f).norm(), 0.0, 1e-12);
    }

    // The slip arrow: from p_WC along −sign(v_t) t (v_t is along the tip's tangent, −t),
    // kSlipLength ρ to the head's tip.
    const double sign = v_t > 0.0 ? 1.0 : -1.0;
    const auto& slip = std::get<Polyline>(s.items[25]);
    const auto& slip_head = std::get<FilledPolygon>(s.items[26]);
    EXPECT_TRUE(same(slip.color, kSlip));
    EXPECT_TRUE(same(slip_head.fill, kSlip));
    EXPECT_NEAR((slip.points[0] - c.p_WC).norm(), 0.0, 1e-12);
    EXPECT_NEAR((direction(slip) + sign * c.t_W).norm(), 0.0, 1e-12);
    EXPECT_NEAR((slip_head.points[0] - (c.p_WC - kSlipLength * 4.0 * sign * c.t_W)).norm(), 0.0,
                1e-12);

    // The friction force: from p_WC along normalize(n − sign(v_t) μ_k t), into the object.
    const Vec2 f = (c.n_W - sign * 0.2 * c.t_W).normalized();
    const auto& friction = std::get<Polyline>(s.items[27]);
    const auto& friction_head = std::get<FilledPolygon>(s.items[28]);
    EXPECT_TRUE(same(friction.color, kFriction));
    EXPECT_TRUE(same(friction_head.fill, kFriction));
    EXPECT_NEAR((friction.points[0] - c.p_WC).norm(), 0.0, 1e-12);
    EXPECT_NEAR((direction(friction) - f).norm(), 0.0, 1e-12);
    EXPECT_NEAR((friction_head.points[0] - (c.p_WC + kFrictionLength * 4.0 * f)).norm(), 0.0,
                1e-12);
    // μ_k < μ: inside the sector, on the slip arrow's side (the tip drags the object along).
    EXPECT_LT(std::abs(f.dot(c.t_W)), (c.n_W + 0.3 * c.t_W).normalized().dot(c.t_W));
    EXPECT_LT(sign * f.dot(c.t_W), 0.0);
    EXPECT_GT(f.dot(direction(slip)), 0.0);

    // The point as a ring: white inside, outlined in the slider's colour.
    const auto& ring = std::get<Disk>(s.items[29]);
    EXPECT_NEAR((ring.centre - c.p_WC).norm(), 0.0, 1e-12);
    EXPECT_TRUE(same(ring.fill, kBackground));
    EXPECT_TRUE(same(ring.outline, kFingerSliding));
    EXPECT_GT(ring.outline_width, 0.0);
  }
}

TEST(FrameSceneSlide, AtRestNoArrows) {
  const sim::Model m = two_finger_model();
  const sim::SlidePhase slide = the_slide();
  const Scene moving = frame_scene(m, slide_row(0.7), FrameLabel{}, wide_view(), &slide);
  const Scene rest = frame_scene(m, slide_row(0.0), FrameLabel{}, wide_view(), &slide);
  // The four arrow items gone, nothing else changed.
  ASSERT_EQ(rest.items.size(), moving.items.size() - 4);
  for (std::size_t i = 0; i < rest.items.size(); ++i)
    EXPECT_TRUE(same_item(rest.items[i], moving.items[i < 25 ? i : i + 4])) << "item " << i;
  for (const Item& it : rest.items) {
    if (const auto* l = std::get_if<Polyline>(&it)) {
      EXPECT_FALSE(same(l->color, kSlip));
      EXPECT_FALSE(same(l->color, kFriction));
    }
  }
  // No slip logged at all: at rest too.
  sim::TrajectoryRow no_slip = slide_row(0.7);
  no_slip.slip.clear();
  EXPECT_EQ(frame_scene(m, no_slip, FrameLabel{}, wide_view(), &slide).items.size(),
            rest.items.size());
}

TEST(FrameSceneSlide, LabelNamesTheSlidingFinger) {
  const sim::SlidePhase slide = the_slide();
  EXPECT_EQ(frame_label_text(slide_row(0.7), 7, &slide),
            "frame 7  t = 1.250  phase 1 (slide)  finger 1 slides  not force-closure  modes 2");
  sim::TrajectoryRow row = slide_row(0.0);
  row.fc = true;
  EXPECT_EQ(frame_label_text(row, 3, &slide),
            "frame 3  t = 1.250  phase 1 (slide)  finger 1 slides  force-closure  modes 2");
  const Scene s = frame_scene(two_finger_model(), row, FrameLabel{3, 1.0}, wide_view(), &slide);
  EXPECT_NE(std::get<Label>(s.items.back()).text.find("finger 1 slides"), std::string::npos);
  // Without the slide, the label of before.
  EXPECT_EQ(frame_label_text(row, 3),
            "frame 3  t = 1.250  phase 1 (slide)  force-closure  modes 2");
}

TEST(FrameSceneSlide, OtherRowsDrawTheSameItemsAsWithoutTheSlide) {
  const sim::Model m = two_finger_model();
  // A gait row and a roll row: no slide found, the same items as frame_scene of old.
  for (const sim::PhaseKind kind : {sim::PhaseKind::gait, sim::PhaseKind::roll}) {
    sim::TrajectoryRow row = known_row();
    row.kind = kind;
    row.phase = kind == sim::PhaseKind::gait ? 2 : 0;
    const sim::SlidePhase* slide = row_slide(row, slide_phases());
    EXPECT_EQ(slide, nullptr);
    const Scene with = frame_scene(m, row, FrameLabel{4, 1.5}, wide_view(), slide);
    const Scene plain = frame_scene(m, row, FrameLabel{4, 1.5}, wide_view());
    ASSERT_EQ(with.items.size(), 4u + 16u + 3u + 1u);
    ASSERT_EQ(with.items.size(), plain.items.size());
    for (std::size_t i = 0; i < with.items.size(); ++i)
      EXPECT_TRUE(same_item(with.items[i], plain.items[i])) << "item " << i;
  }
  // A slide row drawn with its slide differs from the same row without it in the slider's
  // links, tip and contact only.
  const std::vector<sim::Phase> phases = slide_phases();
  const sim::TrajectoryRow row = slide_row(0.7);
  const Scene with = frame_scene(m, row, FrameLabel{}, wide_view(), row_slide(row, phases));
  const Scene plain = frame_scene(m, row, FrameLabel{}, wide_view());
  ASSERT_EQ(plain.items.size(), 4u + 16u + 6u + 1u);
  for (std::size_t i = 0; i < 20; ++i) {
    const bool slider_body = i >= 5 && i <= 8;  // finger 1's links and tip
    EXPECT_EQ(same_item(with.items[i], plain.items[i]), !slider_body) << "item " << i;
  }
  // Finger 2's contact, after finger 1's in the plain scene, first in the slide's.
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_TRUE(same_item(with.items[20 + i], plain.items[23 + i]));
}

TEST(FrameSceneSlide, RowSlideLooksThePhaseUpAndRefusesADisagreement) {
  const std::vector<sim::Phase> phases = slide_phases();
  sim::TrajectoryRow row = slide_row(0.7);
  const sim::SlidePhase* slide = row_slide(row, phases);
  ASSERT_NE(slide, nullptr);
  EXPECT_EQ(slide, &std::get<sim::SlidePhase>(phases[1]));
  // A slide row whose phase is a roll, a gait, or no phase of the scenario.
  for (const int phase : {0, 2, 3, -1}) {
    row.phase = phase;
    EXPECT_THROW(row_slide(row, phases), InputError) << "phase " << phase;
  }
  row.phase = 0;
  try {
    row_slide(row, phases);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("phase 0, which the scenario has as a roll, not a slide"),
              std::string::npos)
        << e.what();
  }
  // frame_scene's contract: a slide only for a slide row, its finger one of the hand's.
  const sim::SlidePhase good = the_slide();
  EXPECT_THROW(frame_scene(two_finger_model(), known_row(), FrameLabel{}, wide_view(), &good),
               std::invalid_argument);
  sim::SlidePhase bad = good;
  bad.finger = 2;
  EXPECT_THROW(frame_scene(two_finger_model(), slide_row(0.7), FrameLabel{}, wide_view(), &bad),
               std::invalid_argument);
  sim::TrajectoryRow short_slip = slide_row(0.7);
  short_slip.slip = {0.7};
  EXPECT_THROW(frame_scene(two_finger_model(), short_slip, FrameLabel{}, wide_view(), &good),
               std::invalid_argument);
}

}  // namespace
}  // namespace fingergait::figures
