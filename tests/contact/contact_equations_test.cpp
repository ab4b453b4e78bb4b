// Tests the planar contact equations (C.1)-(C.2) against closed-form rolling and sliding.
#include "fingergait/contact/contact_equations.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>

#include "fingergait/core/types.h"

namespace fingergait::contact {
namespace {

// Classical fourth-order Runge-Kutta over [0, t_end] with n equal steps.
template <std::size_t N, class F>
std::array<double, N> rk4(F f, std::array<double, N> y, double t_end, int n) {
  const double h = t_end / n;
  auto axpy = [](const std::array<double, N>& a, double s, const std::array<double, N>& b) {
    std::array<double, N> r{};
    for (std::size_t i = 0; i < N; ++i) r[i] = a[i] + s * b[i];
    return r;
  };
  for (int k = 0; k < n; ++k) {
    const double t = k * h;
    const auto k1 = f(t, y);
    const auto k2 = f(t + h / 2, axpy(y, h / 2, k1));
    const auto k3 = f(t + h / 2, axpy(y, h / 2, k2));
    const auto k4 = f(t + h, axpy(y, h, k3));
    for (std::size_t i = 0; i < N; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return y;
}

// A disk of radius r in its frame F, counter-clockwise by arc length: c_F(s) = r(cos, sin).
Vec2 disk_point(double r, double s) { return r * Vec2(std::cos(s / r), std::sin(s / r)); }
Vec2 disk_tangent(double r, double s) { return Vec2(-std::sin(s / r), std::cos(s / r)); }

// The object "line": the half-plane y <= 0, whose boundary runs counter-clockwise towards
// -x: c_O(s) = (-s, 0), t_O = (-1, 0), n_O = (0, 1), kappa_o = 0.
Vec2 line_point(double s) { return Vec2(-s, 0.0); }

// A time-varying angular velocity and its integral.
double omega_of(double t) { return 1.0 + 0.5 * std::cos(2.0 * t); }
double angle_of(double t) { return t + 0.25 * std::sin(2.0 * t); }

TEST(ContactRates, HandValues) {
  // Disk r = 2 on a line turning at omega = 3: ds_o = r omega, ds_f = -r omega.
  const ContactRates a = contact_rates(0.0, 0.5, 3.0, 0.0);
  EXPECT_DOUBLE_EQ(a.ds_o, 6.0);
  EXPECT_DOUBLE_EQ(a.ds_f, -6.0);
  // Pure sliding (omega = 0) on a line: the contact slides along the edge only.
  const ContactRates b = contact_rates(0.0, 0.5, 0.0, 1.5);
  EXPECT_DOUBLE_EQ(b.ds_o, -1.5);
  EXPECT_DOUBLE_EQ(b.ds_f, 0.0);
  // The two identities the equations come from, on a general case.
  const double ko = 0.7, kf = 1.3, w = -0.4, vt = 0.9;
  const ContactRates c = contact_rates(ko, kf, w, vt);
  EXPECT_NEAR(ko * c.ds_o - kf * c.ds_f, w, 1e-15);
  EXPECT_NEAR(-(c.ds_o + c.ds_f), vt, 1e-15);
}

TEST(ContactRates, SingularAndNonFiniteThrow) {
  EXPECT_THROW(contact_rates(0.0, 0.0, 1.0, 0.0), ContactEquationError);
  EXPECT_THROW(contact_rates(-1.0, 1.0, 1.0, 0.0), ContactEquationError);
  EXPECT_THROW(contact_rates(-2.0, 1.0, 1.0, 0.0), ContactEquationError);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(contact_rates(nan, 1.0, 1.0, 0.0), ContactEquationError);
  EXPECT_THROW(contact_rates(0.0, inf, 1.0, 0.0), ContactEquationError);
  EXPECT_THROW(contact_rates(0.0, 1.0, nan, 0.0), ContactEquationError);
  EXPECT_THROW(contact_rates(0.0, 1.0, 1.0, inf), ContactEquationError);
  // A finger more curved than a concave object is still a regular contact.
  EXPECT_NO_THROW(contact_rates(-0.5, 1.0, 1.0, 0.0));
  try {
    contact_rates(-1.0, 0.5, 1.0, 0.0);
    FAIL() << "no exception";
  } catch (const ContactEquationError& e) {
    EXPECT_NE(std::string(e.what()).find("singular"), std::string::npos) << e.what();
  }
}

// The other two solutions of (C.1)-(C.2) give back the rates contact_rates starts from,
// over a grid of curvatures (convex, straight and concave objects) and rates.
TEST(ContactMotion, InvertsContactRates) {
  for (const double ko : {-0.4, 0.0, 0.25, 1.7})
    for (const double kf : {0.5, 1.0 / 0.7, 3.0})
      for (const double w : {-1.3, 0.0, 0.6})
        for (const double vt : {-0.9, 0.0, 2.2}) {
          const ContactRates c = contact_rates(ko, kf, w, vt);
          const ContactMotion a = contact_motion_from_object_rate(ko, kf, c.ds_o, vt);
          EXPECT_NEAR(a.omega_rel, w, 1e-14);
          EXPECT_NEAR(a.ds_f, c.ds_f, 1e-14);
          EXPECT_EQ(a.v_t, vt);
          const ContactMotion b = contact_motion_from_rotation(ko, kf, c.ds_o, w);
          EXPECT_NEAR(b.v_t, vt, 1e-14);
          EXPECT_NEAR(b.ds_f, c.ds_f, 1e-14);
          EXPECT_EQ(b.omega_rel, w);
        }
}

// By hand: a tip of radius 0.5 (kappa_f = 2) that does not turn (omega_rel = 0) while its
// contact runs along a straight edge at 1.5 slides by -1.5 and stays on the same tip point;
// around a disk of radius 2 (kappa_o = 0.5) at ds_o/dt = 2 its centre orbits at radius 2.5,
// so it slides by -(2 + 0.5) / 2 * 2 = -2.5 and its contact runs around the tip at
// 0.5 * 2 / 2 = 0.5 (the normal turns at 1 rad/s, so does the tip point, of radius 0.5).
TEST(ContactMotion, NonTurningTipByHand) {
  const ContactMotion line = contact_motion_from_rotation(0.0, 2.0, 1.5, 0.0);
  EXPECT_DOUBLE_EQ(line.v_t, -1.5);
  EXPECT_DOUBLE_EQ(line.ds_f, 0.0);
  const ContactMotion disk = contact_motion_from_rotation(0.5, 2.0, 2.0, 0.0);
  EXPECT_DOUBLE_EQ(disk.v_t, -2.5);
  EXPECT_DOUBLE_EQ(disk.ds_f, 0.5);
  // Rolling on the disk: omega_rel = (2 + 0.5) * 2 and the arcs balance.
  const ContactMotion roll = contact_motion_from_object_rate(0.5, 2.0, 2.0, 0.0);
  EXPECT_DOUBLE_EQ(roll.omega_rel, 5.0);
  EXPECT_DOUBLE_EQ(roll.ds_f, -2.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(contact_motion_from_rotation(0.0, 0.0, 1.0, 0.0), ContactEquationError);
  EXPECT_THROW(contact_motion_from_rotation(0.0, -1.0, 1.0, 0.0), ContactEquationError);
  EXPECT_THROW(contact_motion_from_rotation(0.0, 1.0, nan, 0.0), ContactEquationError);
  EXPECT_THROW(contact_motion_from_object_rate(0.0, 1.0, 1.0, nan), ContactEquationError);
}

TEST(RelativeContactMotion, SlidingAndSeparatingSigns) {
  // A non-rotating disk of radius 1 on the line, centre (0, 1), moving with (V, W).
  const Pose2 X_WO{};
  const Twist2 V_WO{};
  const Pose2 X_WF{Vec2(0.0, 1.0), 0.0};
  const Twist2 V_WF{0.0, Vec2(2.0, 0.5)};
  // The finger's counter-clockwise tangent at its lowest point is +x.
  const RelativeContactMotion m =
      relative_contact_motion(X_WO, V_WO, X_WF, V_WF, Vec2(0.0, 0.0), Vec2(1.0, 0.0));
  EXPECT_DOUBLE_EQ(m.omega_rel, 0.0);
  EXPECT_DOUBLE_EQ(m.v_t, 2.0);
  EXPECT_DOUBLE_EQ(m.v_n, 0.5);  // lifting off the line: separating
  EXPECT_THROW(relative_contact_motion(X_WO, V_WO, X_WF, V_WF, Vec2(0, 0), Vec2(2, 0)),
               ContactEquationError);
}

// A disk of radius r rolls without slipping on the line while turning at omega(t): the
// contact point moves along the line by r times the angle turned, and along the rim by
// minus that. v_t is computed from the bodies' world motion, not assumed.
TEST(ContactEquations, DiskRollsOnLine) {
  const double r = 0.7;
  const double x0 = 0.3;
  // State: phi (finger angle), x (centre), s_o, s_f. Contact at the disk's lowest point.
  const std::array<double, 4> y0{0.0, x0, -x0, r * (-kPi / 2)};
  auto f = [&](double t, const std::array<double, 4>& y) {
    const double w = omega_of(t);
    const Pose2 X_WF{Vec2(y[1], r), y[0]};
    const Twist2 V_WF{w, Vec2(-r * w, 0.0)};  // rolling: centre moves by -r dphi
    const Vec2 p_WC = line_point(y[2]);
    const Vec2 t_WF = rotate(y[0], disk_tangent(r, y[3]));
    const RelativeContactMotion m =
        relative_contact_motion(Pose2{}, Twist2{}, X_WF, V_WF, p_WC, t_WF);
    const ContactRates c = contact_rates(0.0, 1.0 / r, m.omega_rel, m.v_t);
    return std::array<double, 4>{w, -r * w, c.ds_o, c.ds_f};
  };
  const double t_end = 3.0;
  const auto y = rk4(f, y0, t_end, 3000);
  const double dphi = angle_of(t_end);
  EXPECT_NEAR(y[0], dphi, 1e-12);
  EXPECT_NEAR(y[2] - y0[2], r * dphi, 1e-10);   // s_o gains r dphi
  EXPECT_NEAR(y[3] - y0[3], -r * dphi, 1e-10);  // s_f loses r dphi
  // The contact coordinates describe the kinematic contact: the point (x, 0) under the
  // centre, at the rim point pointing straight down.
  EXPECT_NEAR(line_point(y[2]).x(), y[1], 1e-10);
  const Vec2 p_WC_f = transform(Pose2{Vec2(y[1], r), y[0]}, disk_point(r, y[3]));
  EXPECT_NEAR((p_WC_f - Vec2(y[1], 0.0)).norm(), 0.0, 1e-10);
}

// The same disk slides as well: its centre moves at V(t) while it turns at omega(t). The
// contact follows the centre along the line, and moves on the rim only by the rotation.
TEST(ContactEquations, DiskRollsAndSlidesOnLine) {
  const double r = 0.5;
  auto v_of = [](double t) { return 0.8 - 0.3 * t; };
  const std::array<double, 4> y0{0.2, 0.0, 0.0, r * (-kPi / 2 - 0.2)};
  auto f = [&](double t, const std::array<double, 4>& y) {
    const double w = omega_of(t);
    const Pose2 X_WF{Vec2(y[1], r), y[0]};
    const Twist2 V_WF{w, Vec2(v_of(t), 0.0)};
    const RelativeContactMotion m = relative_contact_motion(
        Pose2{}, Twist2{}, X_WF, V_WF, line_point(y[2]), rotate(y[0], disk_tangent(r, y[3])));
    const ContactRates c = contact_rates(0.0, 1.0 / r, m.omega_rel, m.v_t);
    return std::array<double, 4>{w, v_of(t), c.ds_o, c.ds_f};
  };
  const double t_end = 2.0;
  const auto y = rk4(f, y0, t_end, 2000);
  const double dx = 0.8 * t_end - 0.15 * t_end * t_end;
  EXPECT_NEAR(y[1], dx, 1e-12);
  EXPECT_NEAR(y[2], -dx, 1e-10);
  EXPECT_NEAR(y[3] - y0[3], -r * angle_of(t_end), 1e-10);
}

// A disk of radius r rolls without slipping around a fixed disk of radius R: a point of its
// rim traces the epicycloid ((R+r) cos a - r cos((R+r)a/r), (R+r) sin a - r sin((R+r)a/r)),
// a the angle of the centre. The finger's pose is rebuilt from the contact coordinates
// alone, X_OF = (c_O(s_o) - R(phi) c_F(s_f), phi), so the test sees any error in s_o or s_f.
TEST(ContactEquations, DiskOnDiskTracesEpicycloid) {
  const double R = 1.5;
  const double r = 0.7;
  // State: phi, s_o, s_f. At t = 0 the contact is at (R, 0); the finger's rim point at
  // angle pi (the marked point M) touches it.
  const std::array<double, 3> y0{0.0, 0.0, r * kPi};
  auto f = [&](double t, const std::array<double, 3>&) {
    const double w = omega_of(t);
    const ContactRates c = contact_rates(1.0 / R, 1.0 / r, w, 0.0);
    return std::array<double, 3>{w, c.ds_o, c.ds_f};
  };
  // Check the traced point at several instants, more than a full turn of the centre.
  for (const double t_end : {0.5, 2.0, 7.0, 13.0}) {
    const auto y = rk4(f, y0, t_end, static_cast<int>(t_end * 1000));
    const Pose2 X_OF{disk_point(R, y[1]) - rotate(y[0], disk_point(r, y[2])), y[0]};
    const Vec2 p_OM = transform(X_OF, disk_point(r, y0[2]));
    // Closed form: the centre has turned by a = r Phi / (R + r).
    const double a = r * angle_of(t_end) / (R + r);
    const double k = (R + r) / r;
    const Vec2 epicycloid((R + r) * std::cos(a) - r * std::cos(k * a),
                          (R + r) * std::sin(a) - r * std::sin(k * a));
    EXPECT_NEAR((p_OM - epicycloid).norm(), 0.0, 1e-10) << "t = " << t_end;
    // The rebuilt finger centre sits at distance R + r, at angle a.
    EXPECT_NEAR((X_OF.p - (R + r) * Vec2(std::cos(a), std::sin(a))).norm(), 0.0, 1e-10);
  }
}

// Two disks on fixed axles, object radius R about the origin and finger radius r about
// (R + r, 0), spinning at unrelated rates (a slipping gear pair). The contact stays at the
// world point (R, 0); in each body it moves back by that body's rotation. This exercises the
// v_t terms with both curvatures non-zero.
TEST(ContactEquations, SlippingGearPair) {
  const double R = 1.2;
  const double r = 0.4;
  const Vec2 c_f(R + r, 0.0);
  auto w_o = [](double t) { return 0.6 + 0.2 * t; };
  auto w_f = [](double t) { return -1.1 + std::sin(t); };
  // State: theta_o, theta_f, s_o, s_f.
  const std::array<double, 4> y0{0.0, 0.0, 0.0, r * kPi};
  auto f = [&](double t, const std::array<double, 4>& y) {
    const Pose2 X_WO{Vec2::Zero(), y[0]};
    const Pose2 X_WF{c_f, y[1]};
    const Twist2 V_WO{w_o(t), Vec2::Zero()};
    const Twist2 V_WF{w_f(t), Vec2::Zero()};
    const Vec2 p_WC = transform(X_WO, disk_point(R, y[2]));
    const Vec2 t_WF = rotate(y[1], disk_tangent(r, y[3]));
    const RelativeContactMotion m = relative_contact_motion(X_WO, V_WO, X_WF, V_WF, p_WC, t_WF);
    const ContactRates c = contact_rates(1.0 / R, 1.0 / r, m.omega_rel, m.v_t);
    return std::array<double, 4>{w_o(t), w_f(t), c.ds_o, c.ds_f};
  };
  const double t_end = 2.5;
  const auto y = rk4(f, y0, t_end, 2500);
  const double th_o = 0.6 * t_end + 0.1 * t_end * t_end;
  const double th_f = -1.1 * t_end + 1.0 - std::cos(t_end);
  EXPECT_NEAR(y[2], -R * th_o, 1e-10);
  EXPECT_NEAR(y[3] - y0[3], -r * th_f, 1e-10);
  // Both contact coordinates still name the world point (R, 0).
  EXPECT_NEAR((transform(Pose2{Vec2::Zero(), y[0]}, disk_point(R, y[2])) - Vec2(R, 0)).norm(), 0.0,
              1e-10);
  EXPECT_NEAR((transform(Pose2{c_f, y[1]}, disk_point(r, y[3])) - Vec2(R, 0)).norm(), 0.0, 1e-10);
}

}  // namespace
}  // namespace fingergait::contact
