# fingergait::contact — planar rolling-contact kinematics (the contact equations) and the
# planar pose/twist types every module above core uses.
fingergait_add_library(contact
  SOURCES
    src/contact_equations.cpp
  DEPS fingergait::core)
