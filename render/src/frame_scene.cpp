#include "fingergait/render/frame_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "fingergait/sim/hand.h"

namespace fingergait::render {
namespace {

// Sizes in world units, relative to the finger's link width w or to the curve's ρ.
constexpr double kJointRadius = 0.55;    // · w
constexpr double kBaseHalfSide = 1.2;    // · w
constexpr double kContactRadius = 0.03;  // · ρ
constexpr double kMarkDotRadius = 0.03;  // · ρ
constexpr double kMarkReach = 0.75;      // of the distance to the boundary along O's x-axis
constexpr double kMarkHead = 0.08;       // · ρ, the arrowhead's length
// Widths in pixels at pixel_scale 1.
constexpr double kObjectOutlineWidth = 1.5;
constexpr double kMarkWidth = 2.5;
constexpr double kFingerOutlineWidth = 1.2;
constexpr double kSectorWidth = 2.0;
constexpr double kLabelSize = 20.0;
constexpr double kLabelX = 12.0, kLabelY = 28.0;

void check_row(const sim::Model& model, const sim::TrajectoryRow& row) {
  if (!model.curve) throw std::invalid_argument("frame_scene: the model has no curve");
  if (row.q.size() != model.fingers.size() || row.contacts.size() != model.fingers.size())
    throw std::invalid_argument("frame_scene: the row has " + std::to_string(row.q.size()) +
                                " joint triples and " + std::to_string(row.contacts.size()) +
                                " contacts for " + std::to_string(model.fingers.size()) +
                                " fingers");
}

// The square base plate of a finger, centred on the base, turned with it.
std::vector<Vec2> base_plate(const sim::FingerModel& finger) {
  const double h = kBaseHalfSide * finger.link_width;
  std::vector<Vec2> pts;
  for (const Vec2& c : {Vec2(-h, -h), Vec2(h, -h), Vec2(h, h), Vec2(-h, h)})
    pts.push_back(transform(finger.X_WB, c));
  return pts;
}

// The distance from O's origin to the boundary along O's x-axis, towards +x (sign = 1) or
// −x (sign = −1): where the sampled outline crosses the ray; half of ρ when it does not
// (an origin outside the curve).
double reach_along_x(const Curve& curve, double sign) {
  const std::vector<Vec2> pts = object_outline(curve, Pose2{});
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = pts[i];
    const Vec2& b = pts[(i + 1) % n];
    if ((a.y() <= 0.0 && b.y() > 0.0) || (a.y() > 0.0 && b.y() <= 0.0)) {
      const double x = sign * (a.x() + (b.x() - a.x()) * (-a.y()) / (b.y() - a.y()));
      if (x > 0.0) return x;
    }
  }
  return 0.5 * curve.max_radius();
}

Color darker(const Color& c, float f) { return Color{c.r * f, c.g * f, c.b * f, c.a}; }

}  // namespace

std::string frame_label_text(const sim::TrajectoryRow& row, int frame) {
  char head[128];
  std::snprintf(head, sizeof head, "frame %d  t = %.3f  phase %d (%s)  ", frame, row.t, row.phase,
                std::string(sim::to_string(row.kind)).c_str());
  std::string text = head;
  text += row.fc ? "force-closure" : "not force-closure";
  if (!row.modes.empty()) text += "  modes " + sim::modes_string(row.modes);
  return text;
}

std::vector<Vec2> object_outline(const Curve& curve, const Pose2& X_WO) {
  std::vector<Vec2> pts;
  pts.reserve(kObjectSamples);
  for (int k = 0; k < kObjectSamples; ++k)
    pts.push_back(transform(X_WO, curve.point(kTwoPi * k / kObjectSamples)));
  return pts;
}

std::vector<Vec2> link_rectangle(const sim::FingerModel& finger, const std::array<double, 3>& q,
                                 int j) {
  if (j < 0 || j > 2) throw std::invalid_argument("link_rectangle: link index out of range");
  const sim::FingerKinematics fk = sim::forward_kinematics(finger, q);
  const Vec2& a = fk.joints[static_cast<std::size_t>(j)];
  const Vec2& b = fk.joints[static_cast<std::size_t>(j) + 1];
  const Vec2 d(std::cos(fk.phi[static_cast<std::size_t>(j)]),
               std::sin(fk.phi[static_cast<std::size_t>(j)]));
  const Vec2 side = 0.5 * finger.link_width * perp(d);
  return {a - side, b - side, b + side, a + side};
}

Scene frame_scene(const sim::Model& model, const sim::TrajectoryRow& row, const FrameLabel& label,
                  const View& view) {
  check_row(model, row);
  const Curve& curve = *model.curve;
  const double rho = curve.max_radius();
  const double px = label.pixel_scale;
  Scene scene;
  scene.view = view;
  scene.background = kBackground;

  // The object, filled, at its pose.
  scene.items.push_back(FilledPolygon{.points = object_outline(curve, row.X_WO),
                                      .fill = kObjectFill,
                                      .outline = kObjectOutline,
                                      .outline_width = kObjectOutlineWidth * px});

  // Its orientation: an arrow along O's x-axis through the origin, and a dot at the origin.
  const double tip = kMarkReach * reach_along_x(curve, 1.0);
  const double tail = kMarkReach * reach_along_x(curve, -1.0);
  const double head = std::min(kMarkHead * rho, 0.5 * tip);
  scene.items.push_back(Polyline{
      .points = {transform(row.X_WO, Vec2(-tail, 0.0)), transform(row.X_WO, Vec2(tip - head, 0.0))},
      .color = kObjectMark,
      .width = kMarkWidth * px});
  scene.items.push_back(
      FilledPolygon{.points = {transform(row.X_WO, Vec2(tip, 0.0)),
                               transform(row.X_WO, Vec2(tip - head, 0.5 * head)),
                               transform(row.X_WO, Vec2(tip - head, -0.5 * head))},
                    .fill = kObjectMark});
  scene.items.push_back(
      Disk{.centre = row.X_WO.p, .radius = kMarkDotRadius * rho, .fill = kObjectMark});

  // The fingers that take part in a force-closure contact mode.
  ContactMask active = 0;
  for (const ContactMask m : row.modes) active |= m;

  // Each finger: base plate, links, tip, joints.
  for (std::size_t i = 0; i < model.fingers.size(); ++i) {
    const sim::FingerModel& f = model.fingers[i];
    const bool on = i < 64 && ((active >> i) & 1u) != 0;
    const Color body = on ? kFingerActive : kFingerIdle;
    const double outline_w = kFingerOutlineWidth * px;
    scene.items.push_back(FilledPolygon{.points = base_plate(f),
                                        .fill = darker(kFingerIdle, 0.6f),
                                        .outline = kFingerOutline,
                                        .outline_width = outline_w});
    for (int j = 0; j < 3; ++j)
      scene.items.push_back(FilledPolygon{.points = link_rectangle(f, row.q[i], j),
                                          .fill = body,
                                          .outline = kFingerOutline,
                                          .outline_width = outline_w});
    const sim::FingerKinematics fk = sim::forward_kinematics(f, row.q[i]);
    scene.items.push_back(Disk{.centre = fk.tip_centre(),
                               .radius = f.tip_radius,
                               .fill = body,
                               .outline = kFingerOutline,
                               .outline_width = outline_w});
    for (int j = 0; j < 3; ++j)
      scene.items.push_back(Disk{.centre = fk.joints[static_cast<std::size_t>(j)],
                                 .radius = kJointRadius * f.link_width,
                                 .fill = kJoint});
  }

  // Each contact in touch: its point and the edges of its friction sector, into the object.
  for (const sim::Contact& c : row.contacts) {
    if (!c.touching) continue;
    const Vec2 p_WC = transform(row.X_WO, curve.point(c.u));
    const Vec2 t_W = rotate(row.X_WO.theta, curve.tangent(c.u));
    const Vec2 n_W = rotate(row.X_WO.theta, curve.inward_normal(c.u));
    for (const double sign : {1.0, -1.0}) {
      const Vec2 f_W = (n_W + sign * model.mu * t_W).normalized();
      scene.items.push_back(Polyline{.points = {p_WC, p_WC + kSectorLength * rho * f_W},
                                     .color = kContact,
                                     .width = kSectorWidth * px});
    }
    scene.items.push_back(Disk{.centre = p_WC, .radius = kContactRadius * rho, .fill = kContact});
  }

  // The label.
  scene.items.push_back(Label{.x = kLabelX * px,
                              .y = kLabelY * px,
                              .text = frame_label_text(row, label.frame),
                              .size = kLabelSize * px,
                              .color = kText});
  return scene;
}

View fit_view(const sim::Model& model, const std::vector<sim::TrajectoryRow>& rows) {
  if (rows.empty()) throw std::invalid_argument("fit_view: no rows");
  if (!model.curve) throw std::invalid_argument("fit_view: the model has no curve");
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -x0, y1 = -x0;
  const auto add = [&](const Vec2& p, double r) {
    x0 = std::min(x0, p.x() - r);
    x1 = std::max(x1, p.x() + r);
    y0 = std::min(y0, p.y() - r);
    y1 = std::max(y1, p.y() + r);
  };

  // The bases do not move; the object and the fingers do.
  for (const sim::FingerModel& f : model.fingers)
    for (const Vec2& p : base_plate(f)) add(p, 0.0);
  const std::vector<Vec2> outline_O = object_outline(*model.curve, Pose2{});
  for (const sim::TrajectoryRow& row : rows) {
    check_row(model, row);
    for (const Vec2& p_O : outline_O) add(transform(row.X_WO, p_O), 0.0);
    for (std::size_t i = 0; i < model.fingers.size(); ++i) {
      const sim::FingerModel& f = model.fingers[i];
      const sim::FingerKinematics fk = sim::forward_kinematics(f, row.q[i]);
      for (const Vec2& p : fk.joints) add(p, std::max(0.5, kJointRadius) * f.link_width);
      add(fk.tip_centre(), f.tip_radius);
    }
  }
  if (!std::isfinite(x0) || !std::isfinite(x1) || !std::isfinite(y0) || !std::isfinite(y1))
    throw std::invalid_argument("fit_view: the scene's bounds are not finite");

  // Margins all round, and room for the label at the top.
  const double margin = 0.06 * std::max({x1 - x0, y1 - y0, 1e-9});
  const double height = y1 - y0 + 2.0 * margin;
  return View{x0 - margin, x1 + margin, y0 - margin, y1 + margin + 0.10 * height};
}

}  // namespace fingergait::render
