// Placeholder until the curve tests land.
#include <gtest/gtest.h>
