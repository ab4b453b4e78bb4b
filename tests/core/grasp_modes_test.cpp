// Placeholder until the grasp_modes tests land.
#include <gtest/gtest.h>
