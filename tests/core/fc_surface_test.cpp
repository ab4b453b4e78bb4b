// Placeholder until the fc_surface tests land.
#include <gtest/gtest.h>
