// model.xml's text (mujoco_export.h, "The model").
#pragma once

#include <string>
#include <vector>

#include "fingergait/core/types.h"
#include "fingergait/mjcf/mujoco_export.h"

namespace fingergait::mjcf::internal {

struct ModelInputs {
  const sim::Scenario* scenario = nullptr;
  const MujocoSettings* settings = nullptr;
  std::vector<Vec2> outline;  // the object's polygon in O, counter-clockwise
  double mass = 1.0;
  double izz = 1.0;
  Vec2 gravity = Vec2::Zero();
  std::vector<double> qpos0;  // the keyframe: x, y, θ, then q finger-major
  std::vector<double> ctrl0;  // the first row's targets
  double key_time = 0.0;      // the first row's t
  std::string note;           // what of the scenario the model leaves out, for the comment
};

std::string model_xml(const ModelInputs& in);

// The polar moment of area of a polygon about the origin over its area: I = m · this.
double polar_moment_per_area(const std::vector<Vec2>& polygon);

}  // namespace fingergait::mjcf::internal
