// Placeholder until the force_closure tests land.
#include <gtest/gtest.h>
