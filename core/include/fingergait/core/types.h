// Basic types shared by every fingergait module.
//
// Frames. Geometry is named by frame in Drake's monogram style: p_OC is the point C
// measured in the object frame O, n_O a direction expressed in O, X_WO the pose of O in
// the world W. In core/ everything is in the object frame O, so the suffix is dropped
// where no other frame is in sight.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()
#include <numbers>

namespace fingergait {

// π, 2π and one degree in radians: the project's one definition of them.
inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;
inline constexpr double kDeg = std::numbers::pi / 180.0;

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

// A planar wrench [f_x, f_y, tau]^T: a force in O and its moment about O's origin.
using Wrench = Eigen::Vector3d;

// The planar cross product a ⊗ b = a_x b_y − a_y b_x of the paper (section 2).
inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace fingergait
