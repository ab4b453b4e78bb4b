// Tests core/src/error.cpp and the tiers of core/error.h: FINGERGAIT_DEMAND throws
// InternalError naming the file, the line and the condition; FINGERGAIT_ASSERT is the same
// check in a debug build and evaluates nothing under NDEBUG.
#include "fingergait/core/error.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <type_traits>

namespace fingergait {
namespace {

TEST(Error, DemandNamesFileLineAndCondition) {
  const int n = 1;
  try {
    FINGERGAIT_DEMAND(n == 2);
    FAIL() << "no exception";
  } catch (const InternalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("tests/core/error_test.cpp:"), std::string::npos) << what;
    EXPECT_TRUE(what.ends_with(": invariant failed: n == 2")) << what;
  }
  EXPECT_NO_THROW(FINGERGAIT_DEMAND(n == 1));
}

TEST(Error, UnreachableThrows) {
  EXPECT_THROW(FINGERGAIT_UNREACHABLE("a case the switch lists"), InternalError);
}

TEST(Error, InternalErrorIsNotInputError) {
  // The CLI maps InputError to exit 2 and anything else to "internal error", exit 1.
  EXPECT_FALSE((std::is_base_of_v<InputError, InternalError>));
  EXPECT_TRUE((std::is_base_of_v<std::logic_error, InternalError>));
}

// A value quoted from the input can neither break the message's line nor cut it short.
TEST(Error, InputErrorIsOneLineWithItsControlCharactersEscaped) {
  const InputError e(std::string("object 'circle:2\0xyz': R is\nnot a number", 40));
  EXPECT_STREQ(e.what(), "object 'circle:2\\x00xyz': R is\\x0anot a number");
}

TEST(Error, AssertIsDebugOnly) {
  int evaluated = 0;
  const auto count = [&] {
    ++evaluated;
    return false;
  };
#ifdef NDEBUG
  FINGERGAIT_ASSERT(count());
  EXPECT_EQ(evaluated, 0);
#else
  EXPECT_THROW(FINGERGAIT_ASSERT(count()), InternalError);
  EXPECT_EQ(evaluated, 1);
#endif
}

}  // namespace
}  // namespace fingergait
