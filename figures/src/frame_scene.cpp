#include "fingergait/figures/frame_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <variant>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/load.h"

namespace fingergait::figures {

using render::Color;
using render::Disk;
using render::FilledPolygon;
using render::Label;
using render::Polyline;
using render::Scene;
using render::View;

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
constexpr double kArrowWidth = 2.5;
constexpr double kRingWidth = 2.0;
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

// The slide given with a row: of a slide row, its finger one of the model's, μ_k finite
// and ≥ 0, and row.slip of one entry per finger or none.
void check_slide(const sim::Model& model, const sim::TrajectoryRow& row,
                 const sim::SlidePhase& slide) {
  if (row.kind != sim::PhaseKind::slide)
    throw std::invalid_argument("frame_scene: a slide given for a " +
                                std::string(sim::to_string(row.kind)) + " row");
  if (slide.finger < 0 || static_cast<std::size_t>(slide.finger) >= model.fingers.size())
    throw std::invalid_argument("frame_scene: the slide's finger " +
                                std::to_string(slide.finger + 1) + " is not one of the " +
                                std::to_string(model.fingers.size()) + " fingers");
  if (!std::isfinite(slide.mu_kinetic) || slide.mu_kinetic < 0.0)
    throw std::invalid_argument("frame_scene: the slide's mu_kinetic is not a finite number >= 0");
  if (!row.slip.empty() && row.slip.size() != model.fingers.size())
    throw std::invalid_argument("frame_scene: the row has " + std::to_string(row.slip.size()) +
                                " slip velocities for " + std::to_string(model.fingers.size()) +
                                " fingers");
}

// An arrow from `from` along the unit direction d, `length` long: a shaft and a triangular
// head `head` long (at most half the length).
void push_arrow(Scene& scene, const Vec2& from, const Vec2& d, double length, double head,
                const Color& color, double width) {
  head = std::min(head, 0.5 * length);
  const Vec2 to = from + length * d;
  const Vec2 base = to - head * d;
  scene.items.push_back(Polyline{.points = {from, base}, .color = color, .width = width});
  scene.items.push_back(FilledPolygon{
      .points = {to, base + 0.5 * head * perp(d), base - 0.5 * head * perp(d)}, .fill = color});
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

std::vector<Vec2> base_plate(const sim::FingerModel& finger) {
  const double h = kBaseHalfSide * finger.link_width;
  std::vector<Vec2> pts;
  for (const Vec2& c : {Vec2(-h, -h), Vec2(h, -h), Vec2(h, h), Vec2(-h, h)})
    pts.push_back(transform(finger.X_WB, c));
  return pts;
}

ObjectMark object_mark(const Curve& curve) {
  const double tip = kMarkReach * reach_along_x(curve, 1.0);
  const double tail = kMarkReach * reach_along_x(curve, -1.0);
  return ObjectMark{.tail = Vec2(-tail, 0.0),
                    .tip = Vec2(tip, 0.0),
                    .head = std::min(kMarkHead * curve.max_radius(), 0.5 * tip)};
}

std::string load_label(const LoadForces& load) {
  char text[64];
  std::snprintf(text, sizeof text, "load %zu: largest force %.3g", load.worst + 1, load.largest);
  return text;
}

LoadForces load_forces(const sim::Model& model, const sim::TrajectoryRow& row, std::size_t slider) {
  LoadForces out;
  if (model.loads.empty()) return out;
  sim::State s;
  s.X_WO = row.X_WO;
  s.q = row.q;
  s.contacts = row.contacts;
  std::vector<int> holders;
  for (std::size_t i = 0; i < row.contacts.size(); ++i)
    if (row.contacts[i].touching && i != slider) holders.push_back(static_cast<int>(i));
  const sim::LoadReport load = sim::load_report(model, s, holders);
  for (const Vec2& f : load.worst_forces_W) out.largest = std::max(out.largest, f.norm());
  out.worst = load.worst;
  for (std::size_t k = 0; k < load.worst_forces_W.size() && out.largest > 0.0; ++k) {
    const Vec2& f = load.worst_forces_W[k];
    if (f.norm() == 0.0) continue;
    const double u = row.contacts[static_cast<std::size_t>(holders[k])].u;
    out.forces.push_back({transform(row.X_WO, model.curve->point(u)), f});
  }
  return out;
}

FrameGeometryConstants frame_geometry_constants() {
  return FrameGeometryConstants{.contact_radius = kContactRadius,
                                .mark_dot_radius = kMarkDotRadius,
                                .joint_radius = kJointRadius,
                                .object_outline_width = kObjectOutlineWidth,
                                .mark_width = kMarkWidth,
                                .finger_outline_width = kFingerOutlineWidth,
                                .sector_width = kSectorWidth,
                                .arrow_width = kArrowWidth,
                                .ring_width = kRingWidth};
}

std::string frame_label_text(const sim::TrajectoryRow& row, int frame,
                             const sim::SlidePhase* slide) {
  char head[128];
  std::snprintf(head, sizeof head, "frame %d  t = %.3f  phase %d (%s)  ", frame, row.t, row.phase,
                std::string(sim::to_string(row.kind)).c_str());
  std::string text = head;
  if (slide != nullptr) text += "finger " + std::to_string(slide->finger + 1) + " slides  ";
  text += row.fc ? "force-closure" : "not force-closure";
  if (!row.modes.empty()) text += "  modes " + sim::modes_string(row.modes);
  return text;
}

const sim::SlidePhase* row_slide(const sim::TrajectoryRow& row,
                                 const std::vector<sim::Phase>& phases) {
  if (row.kind != sim::PhaseKind::slide) return nullptr;
  const std::string at = "frames: the slide row at t = " + format_double(row.t) + " has phase " +
                         std::to_string(row.phase);
  if (row.phase < 0 || static_cast<std::size_t>(row.phase) >= phases.size())
    throw InputError(at + ", but the scenario has " + std::to_string(phases.size()) +
                     " phases (its trajectory and scenario disagree)");
  const auto* slide = std::get_if<sim::SlidePhase>(&phases[static_cast<std::size_t>(row.phase)]);
  if (slide == nullptr)
    throw InputError(
        at + ", which the scenario has as a " +
        std::string(sim::to_string(sim::kind_of(phases[static_cast<std::size_t>(row.phase)]))) +
        ", not a slide (its trajectory and scenario disagree)");
  return slide;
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

namespace {

// The object, filled, at its pose.
void push_object(Scene& scene, const Curve& curve, const Pose2& X_WO, double px) {
  scene.items.push_back(FilledPolygon{.points = object_outline(curve, X_WO),
                                      .fill = kObjectFill,
                                      .outline = kObjectOutline,
                                      .outline_width = kObjectOutlineWidth * px});
}

// Its orientation: an arrow along O's x-axis through the origin, and a dot at the origin.
void push_object_mark(Scene& scene, const Curve& curve, const Pose2& X_WO, double px) {
  const double rho = curve.max_radius();
  const ObjectMark mark = object_mark(curve);
  const double tip = mark.tip.x(), tail = -mark.tail.x(), head = mark.head;
  scene.items.push_back(Polyline{
      .points = {transform(X_WO, Vec2(-tail, 0.0)), transform(X_WO, Vec2(tip - head, 0.0))},
      .color = kObjectMark,
      .width = kMarkWidth * px});
  scene.items.push_back(FilledPolygon{
      .points = {transform(X_WO, Vec2(tip, 0.0)), transform(X_WO, Vec2(tip - head, 0.5 * head)),
                 transform(X_WO, Vec2(tip - head, -0.5 * head))},
      .fill = kObjectMark});
  scene.items.push_back(
      Disk{.centre = X_WO.p, .radius = kMarkDotRadius * rho, .fill = kObjectMark});
}

// A finger at joint angles q in the colour `body`: base plate, links, tip, joints.
void push_finger(Scene& scene, const sim::FingerModel& f, const std::array<double, 3>& q,
                 const Color& body, double px) {
  const double outline_w = kFingerOutlineWidth * px;
  scene.items.push_back(FilledPolygon{.points = base_plate(f),
                                      .fill = darker(kFingerIdle, 0.6f),
                                      .outline = kFingerOutline,
                                      .outline_width = outline_w});
  for (int j = 0; j < 3; ++j)
    scene.items.push_back(FilledPolygon{.points = link_rectangle(f, q, j),
                                        .fill = body,
                                        .outline = kFingerOutline,
                                        .outline_width = outline_w});
  const sim::FingerKinematics fk = sim::forward_kinematics(f, q);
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

// Each finger, the slider in its colour, those that take part in a force-closure contact
// mode in theirs.
void push_fingers(Scene& scene, const sim::Model& model, const sim::TrajectoryRow& row,
                  std::size_t slider, double px) {
  ContactMask active = 0;
  for (const ContactMask m : row.modes) active |= m;
  for (std::size_t i = 0; i < model.fingers.size(); ++i) {
    const bool on = i < 64 && ((active >> i) & 1u) != 0;
    const Color body = i == slider ? kFingerSliding : on ? kFingerActive : kFingerIdle;
    push_finger(scene, model.fingers[i], row.q[i], body, px);
  }
}

// A contact in W: its point, the curve's tangent and inward normal there.
struct ContactFrame {
  Vec2 p_WC, t_W, n_W;
};

ContactFrame contact_frame(const Curve& curve, const Pose2& X_WO, double u) {
  return {transform(X_WO, curve.point(u)), rotate(X_WO.theta, curve.tangent(u)),
          rotate(X_WO.theta, curve.inward_normal(u))};
}

// The edges of a contact's friction sector, into the object.
void push_sector(Scene& scene, const ContactFrame& c, double mu, double rho, const Color& color,
                 double px) {
  for (const double sign : {1.0, -1.0}) {
    const Vec2 f_W = (c.n_W + sign * mu * c.t_W).normalized();
    scene.items.push_back(Polyline{.points = {c.p_WC, c.p_WC + kSectorLength * rho * f_W},
                                   .color = color,
                                   .width = kSectorWidth * px});
  }
}

// Each contact in touch but the slider's: its point and the edges of its friction sector,
// into the object.
void push_held_contacts(Scene& scene, const sim::Model& model, const sim::TrajectoryRow& row,
                        std::size_t slider, double px) {
  const Curve& curve = *model.curve;
  const double rho = curve.max_radius();
  for (std::size_t i = 0; i < row.contacts.size(); ++i) {
    const sim::Contact& c = row.contacts[i];
    if (!c.touching || i == slider) continue;
    const ContactFrame frame = contact_frame(curve, row.X_WO, c.u);
    push_sector(scene, frame, model.mu, rho, kContact, px);
    scene.items.push_back(
        Disk{.centre = frame.p_WC, .radius = kContactRadius * rho, .fill = kContact});
  }
}

// The slider's contact, where it touches: its sector, the slip and the friction force
// f ∝ n − sign(v_t) μ_k t where it slips, and its point as a ring.
void push_slider_contact(Scene& scene, const sim::Model& model, const sim::TrajectoryRow& row,
                         const sim::SlidePhase& slide, double px) {
  const auto slider = static_cast<std::size_t>(slide.finger);
  if (!row.contacts[slider].touching) return;
  const double rho = model.curve->max_radius();
  const ContactFrame c = contact_frame(*model.curve, row.X_WO, row.contacts[slider].u);
  push_sector(scene, c, model.mu, rho, kFingerSliding, px);
  // No slip drawn where v_t is 0 or not recorded (NaN: a slide row of an older layout).
  const double v_t = row.slip.empty() ? 0.0 : row.slip[slider];
  if (v_t != 0.0 && !std::isnan(v_t)) {
    const double s = v_t > 0.0 ? 1.0 : -1.0;
    // v_t is measured along the tip's tangent t_F = −t_O (contact/contact_equations.h): the
    // tip slides over the object along −sign(v_t) t.
    push_arrow(scene, c.p_WC, -s * c.t_W, kSlipLength * rho, kArrowHead * rho, kSlip,
               kArrowWidth * px);
    push_arrow(scene, c.p_WC, (c.n_W - s * slide.mu_kinetic * c.t_W).normalized(),
               kFrictionLength * rho, kArrowHead * rho, kFriction, kArrowWidth * px);
  }
  scene.items.push_back(Disk{.centre = c.p_WC,
                             .radius = kContactRadius * rho,
                             .fill = kBackground,
                             .outline = kFingerSliding,
                             .outline_width = kRingWidth * px});
}

// A load's contact forces: those of the entry that needs the most, scaled to the largest.
void push_load_forces(Scene& scene, const LoadForces& load, double rho, double px) {
  for (const LoadForce& lf : load.forces)
    push_arrow(scene, lf.p_W, lf.f_W.normalized(), kLoadLength * rho * lf.f_W.norm() / load.largest,
               kArrowHead * rho, kLoadForce, kArrowWidth * px);
}

}  // namespace

Scene frame_scene(const sim::Model& model, const sim::TrajectoryRow& row, const FrameLabel& label,
                  const View& view, const sim::SlidePhase* slide) {
  check_row(model, row);
  if (slide != nullptr) check_slide(model, row, *slide);
  // The slider's index, or the number of fingers when there is none.
  const std::size_t slider =
      slide != nullptr ? static_cast<std::size_t>(slide->finger) : model.fingers.size();
  const double px = label.pixel_scale;
  Scene scene;
  scene.view = view;
  scene.background = kBackground;
  push_object(scene, *model.curve, row.X_WO, px);
  push_object_mark(scene, *model.curve, row.X_WO, px);
  push_fingers(scene, model, row, slider, px);
  push_held_contacts(scene, model, row, slider, px);
  if (slide != nullptr) push_slider_contact(scene, model, row, *slide, px);

  const LoadForces load = load_forces(model, row, slider);
  push_load_forces(scene, load, model.curve->max_radius(), px);
  const std::string legend = load.largest > 0.0 ? "  " + load_label(load) : "";

  // The label.
  scene.items.push_back(Label{.x = kLabelX * px,
                              .y = kLabelY * px,
                              .text = frame_label_text(row, label.frame, slide) + legend,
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

}  // namespace fingergait::figures
