// Tests view.html's JSON writer and HTML escaping (figures/src/view_json.h): strings escaped
// as hand-written expectations say and read back by nlohmann::json to what they were (a
// name with </script>, quotes, control characters, U+2028, non-ASCII), numbers in their
// fixed form and read back within their digits, fields and their commas.
#include "view_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

namespace fingergait::figures {
namespace {

std::string str(const std::string& s) {
  ViewJson j;
  j.str(s);
  return j.text();
}

std::string num(double v, int digits = kGeometryDigits) {
  ViewJson j;
  j.num(v, digits);
  return j.text();
}

TEST(ViewJsonStr, EscapesWhatCouldEndTheScriptOrTheString) {
  EXPECT_EQ(str("plain"), "\"plain\"");
  EXPECT_EQ(str("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(str("</script>"), "\"\\u003c/script\\u003e\"");
  EXPECT_EQ(str("a&b"), "\"a\\u0026b\"");
  EXPECT_EQ(str("\n\t\x01\x1f\x7f"), "\"\\u000a\\u0009\\u0001\\u001f\\u007f\"");
  // U+2028 and U+2029 (line terminators in JavaScript), and nothing else of UTF-8.
  EXPECT_EQ(str("x\xe2\x80\xa8y\xe2\x80\xa9z"), "\"x\\u2028y\\u2029z\"");
  EXPECT_EQ(str("\xce\xb8 = 120\xc2\xb0, \xe2\x80\xa7 \xf0\x9f\x98\x80"),
            "\"\xce\xb8 = 120\xc2\xb0, \xe2\x80\xa7 \xf0\x9f\x98\x80\"");
  EXPECT_EQ(str(""), "\"\"");
  EXPECT_EQ(str(std::string("a\0b", 3)), "\"a\\u0000b\"");
}

// Whatever the string, the JSON holds no '<', '>', '&', raw control character or line
// terminator, and a JSON parser reads the string back.
TEST(ViewJsonStr, RoundTripsThroughAJsonParser) {
  const std::string evil =
      "</script><script>alert('x')</script><!-- \"q\" \\ & \xe2\x80\xa8\xe2\x80\xa9"
      " \r\n\x7f \xce\xbc=0.3 \xf0\x9f\x98\x80";
  for (const std::string& s :
       {evil, std::string("points:/tmp/a b/c.txt"), std::string(1, '\x1b')}) {
    const std::string j = str(s);
    for (const char c : j) {
      EXPECT_NE(c, '<');
      EXPECT_NE(c, '>');
      EXPECT_NE(c, '&');
      EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f) << int(c);
    }
    EXPECT_EQ(j.find("\xe2\x80\xa8"), std::string::npos);
    EXPECT_EQ(j.find("\xe2\x80\xa9"), std::string::npos);
    EXPECT_EQ(nlohmann::json::parse(j).get<std::string>(), s);
  }
}

// "%.*g": 6 significant digits by default, 10 for times; -0 as 0; not finite as null.
TEST(ViewJsonNum, FixedFormAndRoundTripWithinItsDigits) {
  EXPECT_EQ(num(0.1), "0.1");
  EXPECT_EQ(num(1.0), "1");
  EXPECT_EQ(num(-2.5), "-2.5");
  EXPECT_EQ(num(3.14159265358979), "3.14159");
  EXPECT_EQ(num(123456789.0), "1.23457e+08");
  EXPECT_EQ(num(1e-7), "1e-07");
  EXPECT_EQ(num(-0.0), "0");
  EXPECT_EQ(num(-1e-300 * 1e-300), "0");  // a negative underflow to -0
  EXPECT_EQ(num(NAN), "null");
  EXPECT_EQ(num(INFINITY), "null");
  EXPECT_EQ(num(-INFINITY), "null");
  EXPECT_EQ(num(12.3456789012345, kTimeDigits), "12.3456789");
  EXPECT_EQ(num(0.00012345678901234, kTimeDigits), "0.000123456789");
  // Read back: within half a unit of the last digit.
  for (const double v : {0.123456789, -98765.4321, 6.02214076e23, -1.602176634e-19, 2.0 / 3.0}) {
    for (const int digits : {kGeometryDigits, kTimeDigits}) {
      const double back = std::strtod(num(v, digits).c_str(), nullptr);
      EXPECT_LE(std::abs(back - v), 0.5 * std::pow(10.0, 1 - digits) * std::abs(v) * 1.0000001)
          << v << " to " << digits << " digits";
    }
  }
}

TEST(ViewJson, FieldsPointsAndIntegersWithTheirCommas) {
  ViewJson j;
  j.raw("{");
  j.field("a", 0.5);
  j.field("list", {1.0, -0.0, NAN, 2.25});
  j.field("none", {});
  j.key("p");
  j.num(Vec2(1.5, -2.0));
  j.raw(",");
  j.key("n");
  j.integer(-1234567890123LL);
  j.raw("}");
  EXPECT_EQ(j.text(),
            "{\"a\":0.5,\"list\":[1,0,null,2.25],\"none\":[],\"p\":1.5,-2,\"n\":-1234567890123}");
  // A key is escaped as a string is.
  ViewJson k;
  k.key("<k>");
  EXPECT_EQ(k.text(), "\"\\u003ck\\u003e\":");
}

TEST(HtmlEscape, EntitiesAndLineTerminators) {
  EXPECT_EQ(html_escape("a & b < c > d \"e\" 'f'"),
            "a &amp; b &lt; c &gt; d &quot;e&quot; &#39;f&#39;");
  EXPECT_EQ(html_escape("</title><script>"), "&lt;/title&gt;&lt;script&gt;");
  EXPECT_EQ(html_escape("x\xe2\x80\xa8y\xe2\x80\xa9"), "x&#x2028;y&#x2029;");
  EXPECT_EQ(html_escape("\xce\xb8 \xe2\x80\xa7 \xe2\x80"), "\xce\xb8 \xe2\x80\xa7 \xe2\x80");
  EXPECT_EQ(html_escape("&amp;"), "&amp;amp;");
  EXPECT_EQ(html_escape(""), "");
}

}  // namespace
}  // namespace fingergait::figures
