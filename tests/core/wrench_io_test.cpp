// Tests core/src/wrench_io.cpp and the in-memory points reader: what they read, and the
// one-line refusal (source, line, value) of every kind of malformed text.
#include "fingergait/core/wrench_io.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/error.h"

namespace fingergait {
namespace {

// The message of the InputError that parsing `text` throws ("" if none).
std::string wrench_error(const std::string& text) {
  try {
    parse_wrenches(text, "w.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string points_error(const std::string& text) {
  try {
    parse_point_spline(text, "p.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(WrenchIo, ReadsNumbersCommentsBlankLinesTabsAndCrlf) {
  const std::vector<Wrench> w =
      parse_wrenches("# header\n1 0 0\n\n  -1\t2.5e-3  7 # tail\r\n0 0 -4.9e-324\n", "w.txt");
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0], Wrench(1, 0, 0));
  EXPECT_EQ(w[1], Wrench(-1, 2.5e-3, 7));
  EXPECT_EQ(w[2].z(), -std::numeric_limits<double>::denorm_min());     // any finite double
  EXPECT_EQ(parse_wrenches("1e308 -1e308 0", "w.txt")[0].x(), 1e308);  // no final newline
}

TEST(WrenchIo, RefusesMalformedTextInOneLine) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"", "w.txt: no wrenches (the input is empty)"},
      {"# only a comment\n\n", "w.txt: no wrenches (the input holds only comments)"},
      {"1 0 0\n0 1\n", "w.txt line 2: expected three numbers 'fx fy tau', got 2 fields"},
      {"1 0 0 0\n", "w.txt line 1: expected three numbers 'fx fy tau', got 4 fields"},
      {"1,0,0\n", "w.txt line 1: expected three numbers 'fx fy tau', got 1 field"},
      {"1 0 x\n", "w.txt line 1: 'x' is not a number"},
      {"1 0 0x\n", "w.txt line 1: '0x' is not a number"},
      {"+1 0 0\n", "w.txt line 1: '+1' is not a number"},
      {"1 0 nan\n", "w.txt line 1: 'nan' is not finite"},
      {"1 0 -inf\n", "w.txt line 1: '-inf' is not finite"},
      {"1 0 1e400\n", "w.txt line 1: '1e400' is beyond the range of a double"},
      {"1 0 1e-400\n", "w.txt line 1: '1e-400' is beyond the range of a double"},
      {"1 0 0\n0 1 0\n\x89PNG\x1a\n", "w.txt line 3: not a text file (control byte 0x1a)"},
      {std::string("1 0 0\0", 6), "w.txt line 1: not a text file (control byte 0x00)"},
      {"1 0 " + std::string(100, '7') + "x\n",
       "w.txt line 1: '7777777777777777777777777777777777777777...' is not a number"},
  };
  for (const auto& [text, message] : cases) EXPECT_EQ(wrench_error(text), message) << text;
  EXPECT_EQ(wrench_error(std::string((16u << 20) + 1, ' ')),
            "w.txt: larger than 16 MiB; not a wrench file");
}

TEST(WrenchIo, FilesAreNamedInMessages) {
  try {
    read_wrenches("/nonexistent/w.txt");
    ADD_FAILURE() << "a missing file was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "wrench file '/nonexistent/w.txt': cannot be read");
  }
  try {
    read_wrenches("/");
    ADD_FAILURE() << "a directory was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "wrench file '/': is a directory");
  }
  try {
    read_wrenches("/dev/zero");  // endless: read up to the limit only
    ADD_FAILURE() << "/dev/zero was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "wrench file '/dev/zero': larger than 16 MiB; not a wrench file");
  }
}

TEST(PointsText, ReadsTheSameAsTheFileReader) {
  const auto curve = parse_point_spline("# square\n1 0\n0 1\r\n-1 0\n\n0 -1\n", "p.txt");
  EXPECT_EQ(curve->spec(), "points:p.txt");
  EXPECT_NEAR(curve->point(0.0).x(), 1.0, 1e-15);
}

TEST(PointsText, RefusesMalformedTextInOneLine) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"", "points file 'p.txt': no points (the file is empty or holds only comments)"},
      {"1 0\n0 1\n-1 0\n0 -1 2\n", "points file 'p.txt' line 4: expected two numbers 'x y'"},
      {"1 0\n0 1\n-1 0\n0 \x01\n",
       "points file 'p.txt' line 4: not a text file (control byte 0x01)"},
      {"1 0\n0 1\n-1e7 0\n0 -1\n",
       "points file 'p.txt' line 3: coordinate magnitude above 1e6 is absurd (-1e+07, 0)"},
      {"1 0\n0 1\n-1 0\n0 1e400\n", "points file 'p.txt' line 4: number '1e400' is out of range"},
  };
  for (const auto& [text, message] : cases) EXPECT_EQ(points_error(text), message) << text;
  // Binary data is named as such even where it starts past a first line that looks fine.
  EXPECT_EQ(points_error("\x89PNG\r\n\x1a\n"),
            "points file 'p.txt' line 2: not a text file (control byte 0x1a)");
  // The same limit for points given directly.
  try {
    make_point_spline({{1, 0}, {0, 1}, {-1, 0}, {0, -2e6}}, "api");
    ADD_FAILURE() << "an absurd point was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "object 'points:api' point 4: coordinate magnitude above 1e6 is absurd (0, -2e+06)");
  }
}

TEST(Shapes, AbsurdParametersAreRefused) {
  EXPECT_THROW(parse_object_spec("ellipse:1e7,1"), InputError);
  EXPECT_THROW(parse_object_spec("circle:1e-7"), InputError);
  EXPECT_NO_THROW(parse_object_spec("ellipse:1e-6,1e6"));
  // A huge superellipse exponent is refused (it once hung the arc-length quadrature).
  EXPECT_THROW(make_superellipse(3, 2, 1e4), InputError);
  EXPECT_NO_THROW(make_superellipse(3, 2, 1000));
}

}  // namespace
}  // namespace fingergait
