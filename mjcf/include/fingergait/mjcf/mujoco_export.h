// A run as a MuJoCo model and control sequence (`fingergait export DIR --mujoco OUT`, and
// `--mujoco OUT` on run and plan): OUT/model.xml, an MJCF model of the planar scene, and
// OUT/ctrl.csv, the joint targets over time. Text only: writing them needs no MuJoCo.
//
// The replay protocol (stated at the top of model.xml too): load model.xml, reset to the
// keyframe `start` (mj_resetDataKeyframe), then before every mj_step set ctrl to ctrl.csv
// linearly interpolated at data.time (held at its last row after the end), with the model's
// own timestep and options; nothing else.
//
// The model (model_xml.h). The object is the body `object` with the slide joints object_x,
// object_y and the hinge object_theta in W, so that its qpos is the pose (x, y, θ) of
// trajectory.csv; its geom is the prism over the curve's circumscribed polygon (within
// `mesh_tolerance` of the curve, sim/interference.h), its mass 1 (a gravity load's mass when the
// run has one) centred at O's origin, where the load acts. Finger i's links are bodies
// finger<i>_link<j> with the hinges finger<i>_q<j> (qpos = q_ij, relative as in model.h),
// each limited to its range where it has one (sim/hand.h: joint_range, the joint limits and
// the fold limit of joints 2 and 3, which MuJoCo would not otherwise know: it ignores the
// contacts of a body with its parent), boxes of the link width, and its tip the sphere
// finger<i>_tip of radius r. Only the pairs
// fingergait checks collide (explicit <pair>s, collision="predefined"): links and tips
// against the object, every body of a finger against every body of another and, with
// self_interference, a finger's three self pairs; every pair has friction μ, condim 3.
//
// The grip (grip_targets.h). A position servo of stiffness kp drives each joint; a joint
// target equal to the planned angle would make the tips merely touch, so the object would
// be held by chance. Each target is instead the planned angle plus the torque the joint
// must give over kp,
//   ctrl_ij = q_ij + (τ_ij + A q̈_ij + b q̇_ij + τ^g_ij) / kp,   τ_i = J_iᵀ F_i,
// where F_i is finger i's planned contact force on the object (0 when not touching),
// A and b the joint's armature and damping, τ^g the weight of its links: at the planned
// state the servo then pushes each tip with exactly its planned force. The contact forces
// at a row balance the object's planned motion, m a and I α (from the rows by finite
// differences), against the gravity load and, in a slide row, the slider's push
// f_n (n − sign(v_t) μ t), and squeeze it, each holder aiming at `grip` newtons of normal
// force (or half its max_normal_force, where less), as far inside the friction cones as the
// grasp allows (grip_targets.h: squeeze_forces).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "fingergait/sim/scenario.h"
#include "fingergait/sim/trajectory.h"

namespace fingergait::mjcf {

// The physics of the exported model, written into it. The defaults are those the test
// suite replays with (tests/mujoco/).
struct MujocoSettings {
  double timestep = 5e-4;        // s; Euler (joint damping implicit)
  double impratio = 100.0;       // friction-to-normal impedance ratio (elliptic cones)
  double solref_time = 0.01;     // s, contact solref (time constant, damping ratio 1)
  double mesh_tolerance = 1e-4;  // the polygon's deviation from the curve; ≤ curve_tolerance
  double grip = 10.0;            // N, the normal force each holder's squeeze aims at
  double kp = 1e4;               // N·m/rad, every joint's position servo
  double armature = 1.0;         // kg·m², every finger joint's
  double damping = 100.0;        // N·m·s/rad, every finger joint's
  double link_mass = 0.01;       // kg per link (the tip's included)
};

// What the export wrote, for its one line and the tests.
struct MujocoExport {
  std::string model_xml;
  std::string ctrl_csv;
  std::size_t ctrl_rows = 0;
  std::size_t mesh_vertices = 0;      // the polygon's
  double largest_normal_force = 0.0;  // over the rows and holders, N
  double least_cone_margin = 0.0;     // min over holders of min(a, b) / (a + b), in [0, ½]
  // Rows whose touching fingers cannot squeeze the object (grip_targets.h: squeeze_forces
  // found no forces; fewer than two holders): their targets push with no force.
  std::size_t unheld_rows = 0;
  // Rows where a holder is commanded past its finger's max_normal_force (the aim is at most
  // half of it; only a load too large for that aim passes it).
  std::size_t over_limit_rows = 0;
};

// The export of `rows` (a run of `scenario`, as read back from its directory: ψ unused).
// Throws InputError for rows that do not match the scenario's hand, or settings out of range.
MujocoExport export_mujoco(const sim::Scenario& scenario,
                           const std::vector<sim::TrajectoryRow>& rows,
                           const MujocoSettings& settings = {});

// Writes DIR/model.xml and DIR/ctrl.csv into the directory DIR, each atomically (core/io.h);
// the commands stage DIR (core/output_dir.h), so that nothing is half-written.
void write_mujoco(const std::filesystem::path& dir, const MujocoExport& exported);

}  // namespace fingergait::mjcf
