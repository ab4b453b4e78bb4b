# fingergait::contact — planar rolling-contact kinematics: the contact equations, in the
# namespace fingergait::contact (the pose and twist types they use are core's, core/pose.h).
fingergait_add_library(contact
  SOURCES
    src/contact_equations.cpp
  DEPS fingergait::core)
