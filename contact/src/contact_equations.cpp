#include "fingergait/contact/contact_equations.h"

#include <cmath>
#include <sstream>

namespace fingergait::contact {

namespace {

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

bool finite(const Pose2& X) { return finite(X.p) && std::isfinite(X.theta); }

bool finite(const Twist2& V) { return finite(V.v) && std::isfinite(V.omega); }

}  // namespace

ContactRates contact_rates(double kappa_o, double kappa_f, double omega_rel, double v_t) {
  // Reject non-finite input and a vanishing relative curvature.
  if (!std::isfinite(kappa_o) || !std::isfinite(kappa_f) || !std::isfinite(omega_rel) ||
      !std::isfinite(v_t)) {
    throw ContactEquationError("contact_rates: non-finite argument");
  }
  const double kappa_sum = kappa_f + kappa_o;
  if (!(kappa_sum > 0.0)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "contact_rates: singular contact, kappa_f + kappa_o = " << kappa_sum
        << " <= 0 (kappa_o = " << kappa_o << ", kappa_f = " << kappa_f << ")";
    throw ContactEquationError(msg.str());
  }

  // (C.1) and (C.2).
  return ContactRates{(omega_rel - kappa_f * v_t) / kappa_sum,
                      -(omega_rel + kappa_o * v_t) / kappa_sum};
}

ContactMotion contact_motion_from_object_rate(double kappa_o, double kappa_f, double ds_o,
                                              double v_t) {
  if (!std::isfinite(kappa_o) || !std::isfinite(kappa_f) || !std::isfinite(ds_o) ||
      !std::isfinite(v_t)) {
    throw ContactEquationError("contact_motion_from_object_rate: non-finite argument");
  }
  // The angle condition solved for omega_rel, the point condition for ds_f.
  return ContactMotion{ds_o, -ds_o - v_t, (kappa_f + kappa_o) * ds_o + kappa_f * v_t, v_t};
}

ContactMotion contact_motion_from_rotation(double kappa_o, double kappa_f, double ds_o,
                                           double omega_rel) {
  if (!std::isfinite(kappa_o) || !std::isfinite(kappa_f) || !std::isfinite(ds_o) ||
      !std::isfinite(omega_rel)) {
    throw ContactEquationError("contact_motion_from_rotation: non-finite argument");
  }
  if (!(kappa_f > 0.0)) {
    std::ostringstream msg;
    msg.precision(17);
    msg << "contact_motion_from_rotation: kappa_f = " << kappa_f << " <= 0";
    throw ContactEquationError(msg.str());
  }
  // The angle condition solved for ds_f, the point condition for v_t.
  const double ds_f = (kappa_o * ds_o - omega_rel) / kappa_f;
  return ContactMotion{ds_o, ds_f, omega_rel, -ds_o - ds_f};
}

RelativeContactMotion relative_contact_motion(const Pose2& X_WO, const Twist2& V_WO,
                                              const Pose2& X_WF, const Twist2& V_WF,
                                              const Vec2& p_WC, const Vec2& t_WF) {
  if (!finite(X_WO) || !finite(V_WO) || !finite(X_WF) || !finite(V_WF) || !finite(p_WC) ||
      !finite(t_WF)) {
    throw ContactEquationError("relative_contact_motion: non-finite argument");
  }
  if (std::abs(t_WF.norm() - 1.0) > 1e-9) {
    throw ContactEquationError("relative_contact_motion: t_WF is not a unit vector");
  }

  // Velocity of F's material point at C relative to O's, projected on t_F and on the finger's
  // inward normal n_F = J t_F.
  const Vec2 v_rel = point_velocity(X_WF, V_WF, p_WC) - point_velocity(X_WO, V_WO, p_WC);
  return RelativeContactMotion{V_WF.omega - V_WO.omega, v_rel.dot(t_WF), v_rel.dot(perp(t_WF))};
}

}  // namespace fingergait::contact
