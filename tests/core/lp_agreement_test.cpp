// Placeholder until the lp_agreement tests land.
#include <gtest/gtest.h>
