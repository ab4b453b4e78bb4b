// Placeholder until the io tests land.
#include <gtest/gtest.h>
