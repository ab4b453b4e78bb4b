// Placeholder until the exact_sign tests land.
#include <gtest/gtest.h>
