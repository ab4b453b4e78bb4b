// Building the scene of one frame of a run, like the paper's Fig. 8, from a trajectory row
// (sim/trajectory.h) and the model: plain data and forward kinematics, never the
// integrator.
//
// What a frame shows, in drawing order (later items cover earlier ones):
//   1. the object: its curve p_O(u) sampled at kObjectSamples points, mapped to the world
//      by X_WO, filled with kObjectFill (light grey-blue, used by nothing else) and outlined
//      in kObjectOutline;
//   2. its orientation mark, in kObjectMark: an arrow along O's x-axis through O's origin,
//      reaching three quarters of the way to the boundary on either side, its head (a
//      triangle 0.08 ρ long) towards +x, and a small disk at the origin. The arrow is
//      nearly symmetric about the origin so that the fill colour's centroid stays at the
//      origin (the pose test measures it from the pixels);
//   3. each finger: a base plate, the three links as rectangles of link_width centred on
//      their axes (joint j to joint j + 1, forward_kinematics), the circular tip of
//      tip_radius at the tip centre, the joints as small dark disks. Fingers of the FC
//      contact modes in row.modes (their union) are drawn in kFingerActive (orange), the
//      slider of a slide row (below) in kFingerSliding (teal), the others in kFingerIdle
//      (grey);
//   4. each contact in touch but the slider's: the point p_WC = X_WO p_O(u) as a small red
//      disk, and its friction sector as the two edge forces f± = n ± μ t (core/wrench.h,
//      eq. 2.1) drawn from p_WC into the object as short red segments of length
//      kSectorLength · ρ (ρ = the curve's max_radius) along f± / |f±|;
//   5. in a slide row given its slide (frame_scene's `slide`), the slider's contact, when in
//      touch: its sector edges f± as in 4 but in kFingerSliding; where its slip velocity
//      v_t = row.slip[finger] ≠ 0 (and is known: NaN, a slide row of the oldest
//      trajectory.csv layout, draws neither arrow), the slip arrow in kSlip, from p_WC along
//      −sign(v_t) t (kSlipLength · ρ long): the way the tip slides over the object (v_t is measured
//      along the tip's tangent, −t: contact/contact_equations.h), where its contact point moves
//      along the curve; and the friction force arrow in kFriction, from p_WC along the unit
//      direction of n − sign(v_t) μ_k t (kFrictionLength · ρ long): the force
//      f = f_n (n − sign(v_t) μ_k t) the slider exerts on the object (sim/src/phases/slide.h), on
//      the edge of the kinetic cone on the slip's side (the tip drags the object along).
//      μ_k is the slide's mu_kinetic, the sector the model's μ: the arrow lies on the
//      sector's edge when μ_k = μ, inside it when μ_k < μ and outside when μ_k > μ. At the
//      slide's ends (v_t = 0, at rest) neither arrow is drawn. Each arrow is a shaft and a
//      triangular head kArrowHead · ρ long.
//      Last, the point p_WC as a ring: a white disk outlined in kFingerSliding;
//   6. with a load (model.loads), the contact forces of the load entry that needs the
//      largest normal force in this row (sim/load.h: load_report of the row's contacts, a
//      slide's holders): an arrow in kLoadForce from each holder's p_WC along its force f_i
//      on the object, kLoadLength · ρ · |f_i| / max_k |f_k| long (the largest force gets the
//      full length); the label then ends with its legend, "  load 1: largest force 41.7"
//      (max_k |f_k|, to 3 significant digits);
//   7. the label, in pixels at the top left:
//      "frame k  t = 1.234  phase p (roll|gait|slide)  force-closure|not force-closure"
//      with "  finger N slides" (N from 1) after the phase in a slide row given its slide,
//      followed by "  modes 12 23" when the row has FC contact modes.
// A row of another kind, or a slide row drawn without its slide, is drawn by 1–4 and 6
// alone (its slider, if any, then grey and red like any other finger).
#pragma once

#include <string>
#include <vector>

#include "fingergait/render/scene.h"
#include "fingergait/sim/model.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/trajectory.h"

namespace fingergait::figures {

inline constexpr render::Color kBackground{1.0f, 1.0f, 1.0f, 1.0f};
inline constexpr render::Color kObjectFill{0.72f, 0.80f, 0.90f, 1.0f};  // light grey-blue
inline constexpr render::Color kObjectOutline{0.20f, 0.28f, 0.42f, 1.0f};
inline constexpr render::Color kObjectMark{0.10f, 0.18f, 0.45f, 1.0f};
inline constexpr render::Color kFingerIdle{0.62f, 0.62f, 0.64f, 1.0f};    // grey
inline constexpr render::Color kFingerActive{0.96f, 0.58f, 0.20f, 1.0f};  // orange: in an FC mode
// Teal: the slider of a slide row, its sector edges and its contact ring. Its red is 0, which
// no blend of the other colours of a frame reaches but black text's.
inline constexpr render::Color kFingerSliding{0.0f, 0.55f, 0.60f, 1.0f};
inline constexpr render::Color kFingerOutline{0.15f, 0.15f, 0.17f, 1.0f};
inline constexpr render::Color kJoint{0.12f, 0.12f, 0.14f, 1.0f};
inline constexpr render::Color kContact{0.80f, 0.08f, 0.08f, 1.0f};    // points and sectors
inline constexpr render::Color kSlip{0.55f, 0.10f, 0.75f, 1.0f};       // purple: the slip arrow
inline constexpr render::Color kFriction{0.05f, 0.45f, 0.10f, 1.0f};   // green: the friction force
inline constexpr render::Color kLoadForce{0.85f, 0.10f, 0.55f, 1.0f};  // magenta: a load's forces
inline constexpr render::Color kText{0.0f, 0.0f, 0.0f, 1.0f};

inline constexpr int kObjectSamples = 256;
inline constexpr double kSectorLength = 0.25;    // of the curve's max_radius ρ
inline constexpr double kSlipLength = 0.30;      // · ρ
inline constexpr double kFrictionLength = 0.40;  // · ρ, beyond the sector's edges
inline constexpr double kArrowHead = 0.06;       // · ρ
inline constexpr double kLoadLength = 0.60;      // · ρ, the largest contact force's arrow

// A load's contact forces as a frame and the view page draw them: the forces of the load
// entry that needs the most (sim/load.h: load_report, worst_forces_W) on the row's holders —
// its touching fingers but `slider` (a slide row's, else none) —, each at its contact point in
// W; an arrow is kLoadLength · ρ · |f| / largest long. Empty without a load.
struct LoadForce {
  Vec2 p_W = Vec2::Zero();  // the contact point
  Vec2 f_W = Vec2::Zero();  // the force on the object, ≠ 0
};
struct LoadForces {
  std::vector<LoadForce> forces;
  double largest = 0.0;   // max |f| (0: none drawn)
  std::size_t worst = 0;  // the entry (0-based)
};
LoadForces load_forces(const sim::Model& model, const sim::TrajectoryRow& row,
                       std::size_t slider = static_cast<std::size_t>(-1));

// What the label says of them: "load K: largest force F" (K from 1, F to 3 significant
// digits), for the frames and view.html alike.
std::string load_label(const LoadForces& load);

// How a frame is annotated: its number (from 1) in the label, and the pixel scale of the
// label and of every line width and outline (1 at 960 x 720; frames of another size scale
// it with their height so that every size looks alike).
struct FrameLabel {
  int frame = 1;
  double pixel_scale = 1.0;
};

// The label text of a row: "frame 3  t = 0.25  phase 0 (roll)  force-closure  modes 12",
// with "  finger N slides" after the phase when `slide` is given (N = slide->finger + 1).
// t is printed with three decimals.
std::string frame_label_text(const sim::TrajectoryRow& row, int frame,
                             const sim::SlidePhase* slide = nullptr);

// The slide a row shows: phases[row.phase] for a slide row, nullptr for a row of another
// kind. Throws InputError when a slide row's phase is not an index of `phases` or
// phases[row.phase] is not a slide (a recorded run whose scenario.yaml disagrees with its
// trajectory.csv).
const sim::SlidePhase* row_slide(const sim::TrajectoryRow& row,
                                 const std::vector<sim::Phase>& phases);

// The scene of `row` seen through `view`. row.q and row.contacts must hold one entry per
// finger of the model, row.slip one or none (none: v_t = 0); contacts not in touch are not
// drawn. `slide`, given for a slide row only (row_slide), draws its slider as step 5 above;
// its finger must be one of the model's. A broken contract throws std::invalid_argument.
render::Scene frame_scene(const sim::Model& model, const sim::TrajectoryRow& row,
                          const FrameLabel& label, const render::View& view,
                          const sim::SlidePhase* slide = nullptr);

// The world points of the object's boundary at pose X_WO: kObjectSamples points of p_O(u),
// u = 2π k / kObjectSamples, counter-clockwise.
std::vector<Vec2> object_outline(const Curve& curve, const Pose2& X_WO);

// The corners of link j (0-based) of a finger at joint angles q, counter-clockwise: the
// rectangle of width link_width centred on the axis from joint j to joint j + 1.
std::vector<Vec2> link_rectangle(const sim::FingerModel& finger, const std::array<double, 3>& q,
                                 int j);

// The square base plate of a finger, centred on its base and turned with it, in W,
// counter-clockwise.
std::vector<Vec2> base_plate(const sim::FingerModel& finger);

// The orientation mark of step 2 in O: the arrow's tail (−x), its tip (+x) and the
// length of its head.
struct ObjectMark {
  Vec2 tail;
  Vec2 tip;
  double head = 0.0;
};
ObjectMark object_mark(const Curve& curve);

// The sizes a frame draws with, for the view page (view_page.h) to draw alike: radii as
// multiples of ρ (contact, mark dot) or of the link width (joint), line widths in pixels at
// pixel scale 1.
struct FrameGeometryConstants {
  double contact_radius, mark_dot_radius, joint_radius;
  double object_outline_width, mark_width, finger_outline_width, sector_width, arrow_width,
      ring_width;
};
FrameGeometryConstants frame_geometry_constants();

// One view for a whole run, so that every frame is drawn at the same scale: the bounding
// box of the object's outline and of every finger (base plate, link rectangles, tip
// circle) over all rows, widened by 6% of its larger side on every side and by a further
// 10% of its height at the top for the label. Throws std::invalid_argument for no rows.
render::View fit_view(const sim::Model& model, const std::vector<sim::TrajectoryRow>& rows);

}  // namespace fingergait::figures
