// The planar contact equations: how the contact point moves along the boundaries of two
// convex bodies in point contact (Montana 1988; Murray, Li & Sastry 1994, ch. 5, reduced to
// the plane). Frames follow fingergait/core/pose.h.
//
// Conventions.
//   * Each boundary c_B(s_B), B in {O (object), F (finger)}, is parametrised by arc length
//     s_B in B's own frame, counter-clockwise (interior on the left). Its unit tangent is
//     t_B = dc_B/ds_B, its inward normal n_B = J t_B = (-t_B.y, t_B.x) (the one convention of
//     the library, as curve.h's n(u): README, Conventions), and its curvature
//     kappa_B = d(alpha_B)/ds_B, alpha_B the angle of t_B: kappa > 0 convex, 0 straight.
//   * phi is the angle of F in O (theta of X_OF); omega_rel = d(phi)/dt = omega_F - omega_O.
//   * In contact the points coincide and the normals are opposite, n_O = -R(phi) n_F, hence
//     also t_O = -R(phi) t_F: at C the two counter-clockwise tangents run opposite ways.
//   * v_t is the sliding velocity: the velocity of F's material point at C relative to O's
//     material point at C, projected on the FINGER's tangent t_F (equivalently on -t_O).
//     The scalar is the same in every frame; relative_contact_motion() computes it.
//
// Equations. Differentiating the angle condition phi + alpha_F(s_f) = alpha_O(s_o) + pi
// and the point condition X_OF c_F(s_f) = c_O(s_o) gives
//     kappa_o ds_o/dt - kappa_f ds_f/dt = omega_rel,        -(ds_o/dt + ds_f/dt) = v_t,
// whose solution, for kappa_f + kappa_o > 0, is
//     ds_o/dt =  (omega_rel - kappa_f v_t) / (kappa_f + kappa_o),                    (C.1)
//     ds_f/dt = -(omega_rel + kappa_o v_t) / (kappa_f + kappa_o).                    (C.2)
// Rolling without slipping (v_t = 0) gives ds_o/dt = -ds_f/dt: equal arc lengths roll off.
// Checks: a disk of radius r (kappa_f = 1/r) on a straight edge (kappa_o = 0) turning at
// omega_rel moves its contact along the edge at r omega_rel and along its own rim at
// -r omega_rel; on a disk of radius R it traces an epicycloid (tests/contact/).
// With v_t measured along t_O instead of t_F, both v_t terms change sign.
//
// Undefined when kappa_f + kappa_o <= 0: the relative curvature vanishes (or the finger is
// flatter than a concave object), the contact is not locally isolated and the contact
// point is not determined by the motion.
#pragma once

#include <stdexcept>
#include <string>

#include "fingergait/core/pose.h"

namespace fingergait::contact {

// Thrown by contact_rates() when kappa_f + kappa_o <= 0 or an argument is not finite. A
// broken contract of the caller (the engine), not bad user input.
class ContactEquationError : public std::domain_error {
 public:
  explicit ContactEquationError(const std::string& what) : std::domain_error(what) {}
};

// ds_o/dt and ds_f/dt of (C.1) and (C.2).
struct ContactRates {
  double ds_o = 0.0;
  double ds_f = 0.0;
};

// Evaluates (C.1)-(C.2). kappa_o may be zero or negative as long as kappa_f + kappa_o > 0.
// Throws ContactEquationError otherwise or when an argument is not finite.
ContactRates contact_rates(double kappa_o, double kappa_f, double omega_rel, double v_t);

// (C.1)-(C.2) solved for other unknowns. The two equations are linear in the four rates
// (ds_o/dt, ds_f/dt, omega_rel, v_t); given two, they fix the other two. All three solutions
// below are the same two identities,
//     kappa_o ds_o/dt - kappa_f ds_f/dt = omega_rel,        -(ds_o/dt + ds_f/dt) = v_t.
struct ContactMotion {
  double ds_o = 0.0;
  double ds_f = 0.0;
  double omega_rel = 0.0;
  double v_t = 0.0;
};

// Given the contact's rate on the object and the sliding velocity (a rolling contact:
// v_t = 0 and ds_o/dt its free rate):
//     omega_rel = (kappa_f + kappa_o) ds_o/dt + kappa_f v_t,     ds_f/dt = -ds_o/dt - v_t.
// Defined for any curvatures; throws ContactEquationError when an argument is not finite.
ContactMotion contact_motion_from_object_rate(double kappa_o, double kappa_f, double ds_o,
                                              double v_t);

// Given the contact's rate on the object and the relative rotation (a sliding contact whose
// path on the object is commanded and whose rotation is chosen):
//     ds_f/dt = (kappa_o ds_o/dt - omega_rel) / kappa_f,         v_t = -ds_o/dt - ds_f/dt,
// so that, for instance, a tip that does not turn relative to the object (omega_rel = 0)
// slides with v_t = -(kappa_f + kappa_o) ds_o/dt / kappa_f, i.e. (C.1)'s
// ds_o/dt = -kappa_f v_t / (kappa_f + kappa_o). Needs kappa_f > 0 (a finger with a flat
// side cannot be told where on it the contact is from the rotation alone): throws
// ContactEquationError otherwise or when an argument is not finite.
ContactMotion contact_motion_from_rotation(double kappa_o, double kappa_f, double ds_o,
                                           double omega_rel);

// The relative motion of F with respect to O at a contact point, from the two bodies'
// poses and twists in the world.
struct RelativeContactMotion {
  double omega_rel = 0.0;  // omega_F - omega_O
  double v_t = 0.0;        // (v_F(C) - v_O(C)) . t_WF, the sliding velocity of (C.1)-(C.2)
  double v_n = 0.0;        // (v_F(C) - v_O(C)) . n_WF: > 0 separating, < 0 penetrating
};

// p_WC is the contact point and t_WF the finger's unit counter-clockwise tangent at C, both
// in W (n_WF = J t_WF is then the finger's inward normal, which points away from the object).
// Throws ContactEquationError when t_WF is not a unit vector (to 1e-9) or an argument is not
// finite.
RelativeContactMotion relative_contact_motion(const Pose2& X_WO, const Twist2& V_WO,
                                              const Pose2& X_WF, const Twist2& V_WF,
                                              const Vec2& p_WC, const Vec2& t_WF);

}  // namespace fingergait::contact
