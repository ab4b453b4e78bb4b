// Test hooks of exact_sign.cpp, for tests and benches only: not part of the public API, not
// installed. Tests reach it through core/src as a private include directory
// (tests/core/CMakeLists.txt), as tests/sim does for sim/src.
#pragma once

#include <cstdint>

namespace fingergait::test_hooks {

// How many sign decisions went to the exact path (orient3d_exact: expansions, scaled beyond their
// range) in this thread.
std::uint64_t exact_fallback_count();

}  // namespace fingergait::test_hooks
