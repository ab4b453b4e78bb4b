// Where a test, a benchmark or a test-support library finds the project's data (scenarios/,
// tests/golden/, tests/bad/, ...) and the built program: the one way (cmake/
// FingergaitOptions.cmake: fingergait_test_data). The two paths are compiled into one small
// library of each build (tests/support/test_paths.cpp), not into every test source, so that
// a test's object code does not depend on where the tree was cloned and ccache serves it to
// every clone (scripts/test.sh).
#pragma once

namespace fingergait::test_support {

// The source tree's absolute path.
const char* source_dir();
// The built fingergait program's absolute path.
const char* program();

}  // namespace fingergait::test_support

// The names the tests use.
#define FINGERGAIT_SOURCE_DIR (::fingergait::test_support::source_dir())
#define FINGERGAIT_EXE (::fingergait::test_support::program())
