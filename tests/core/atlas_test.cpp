// Placeholder until the atlas tests land.
#include <gtest/gtest.h>
