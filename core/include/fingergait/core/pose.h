// Planar poses and twists, and the frame convention of the whole library.
//
// Frames (Drake's monogram notation). X_AB is the pose of frame B in frame A; p_AQ is the
// point Q measured from A's origin and expressed in A; a vector with one frame letter, t_A or
// v_A, is expressed in A. Letters in use: W world, O object, F a finger tip body, C a contact
// point. Angles are counter-clockwise positive, in radians.
//
// A twist V_WB = (omega, v_W) holds B's angular velocity and the velocity of B's origin, both
// measured in W. The material point of B at Q then moves with v_W + omega J (p_WQ - p_WBo),
// where J = [[0, -1], [1, 0]] turns a vector by +90 degrees.
#pragma once

#include <cmath>

#include "fingergait/core/types.h"

namespace fingergait {

// X_AB: p is the origin of B measured in A, theta the angle of B's x-axis in A.
struct Pose2 {
  Vec2 p = Vec2::Zero();
  double theta = 0.0;
};

// V_WB: omega = d(theta)/dt, v = d(p)/dt of the pose X_WB.
struct Twist2 {
  double omega = 0.0;
  Vec2 v = Vec2::Zero();
};

// J v: v turned by +90 degrees.
inline Vec2 perp(const Vec2& v) { return Vec2(-v.y(), v.x()); }

// R(theta) v.
inline Vec2 rotate(double theta, const Vec2& v) {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

// p_AQ = p_AB + R(theta_AB) p_BQ.
inline Vec2 transform(const Pose2& X_AB, const Vec2& p_BQ) {
  return X_AB.p + rotate(X_AB.theta, p_BQ);
}

// X_AC = X_AB X_BC.
inline Pose2 compose(const Pose2& X_AB, const Pose2& X_BC) {
  return Pose2{transform(X_AB, X_BC.p), X_AB.theta + X_BC.theta};
}

// X_BA = X_AB^-1.
inline Pose2 inverse(const Pose2& X_AB) { return Pose2{rotate(-X_AB.theta, -X_AB.p), -X_AB.theta}; }

// Velocity in W of the material point of body B that is at p_WQ: v + omega J (p_WQ - p_WBo).
inline Vec2 point_velocity(const Pose2& X_WB, const Twist2& V_WB, const Vec2& p_WQ) {
  return V_WB.v + V_WB.omega * perp(p_WQ - X_WB.p);
}

}  // namespace fingergait
