// Tests core/src/object_spec.cpp beyond curve_test.cpp's canonical specs and malformed ones:
// each kind makes the curve its closed form describes, and the bounds on lengths (1e-6 to
// 1e6, the ends included; not for the superellipse's exponent) with their one-line messages.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/error.h"
#include "fingergait/core/types.h"

namespace fingergait {
namespace {

std::string input_error_message(const std::string& spec) {
  try {
    parse_object_spec(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(ObjectSpec, EachKindIsItsClosedForm) {
  const auto ellipse = parse_object_spec("ellipse:3,0.5");
  const auto circle = parse_object_spec("circle:1.5");
  const auto super = parse_object_spec("superellipse:2,1,4");
  for (int k = 0; k < 16; ++k) {
    const double u = 0.4 * k;
    EXPECT_NEAR((ellipse->point(u) - Vec2(3.0 * std::cos(u), 0.5 * std::sin(u))).norm(), 0.0,
                1e-15);
    EXPECT_NEAR((circle->point(u) - 1.5 * Vec2(std::cos(u), std::sin(u))).norm(), 0.0, 1e-15);
    // |x/2|⁴ + |y|⁴ = 1, at polar angle u.
    const Vec2 p = super->point(u);
    EXPECT_NEAR(std::pow(std::abs(p.x() / 2.0), 4) + std::pow(std::abs(p.y()), 4), 1.0, 1e-14);
    EXPECT_NEAR(std::atan2(p.y(), p.x()), std::remainder(u, kTwoPi), 1e-14);
  }
  EXPECT_EQ(ellipse->definition(), (std::vector<double>{3.0, 0.5}));
  EXPECT_EQ(circle->definition(), (std::vector<double>{1.5}));
}

TEST(ObjectSpec, LengthsFromOneMillionthToOneMillion) {
  EXPECT_NEAR(parse_object_spec("circle:1e-6")->max_radius(), 1e-6, 1e-20);
  EXPECT_NEAR(parse_object_spec("circle:1e6")->max_radius(), 1e6, 1e-6);
  EXPECT_NEAR(parse_object_spec("ellipse:1e6,2e5")->max_radius(), 1e6, 1e-6);
  const std::vector<std::pair<std::string, std::string>> absurd = {
      {"circle:9.99e-7",
       "object 'circle:9.99e-7': R = '9.99e-7' is absurd; a length must be from "
       "1e-6 to 1e6"},
      {"circle:1000001",
       "object 'circle:1000001': R = '1000001' is absurd; a length must be from "
       "1e-6 to 1e6"},
      {"ellipse:4,2e6",
       "object 'ellipse:4,2e6': B = '2e6' is absurd; a length must be from 1e-6 "
       "to 1e6"},
      {"superellipse:1e-7,1,4",
       "object 'superellipse:1e-7,1,4': A = '1e-7' is absurd; a length "
       "must be from 1e-6 to 1e6"},
  };
  for (const auto& [spec, message] : absurd) EXPECT_EQ(input_error_message(spec), message);
  // The exponent is no length: P = 2 is the smallest allowed, and its bound is the
  // superellipse's own.
  EXPECT_NO_THROW(parse_object_spec("superellipse:2,1,2"));
  EXPECT_EQ(input_error_message("superellipse:2,1,1.999"),
            "object 'superellipse:2,1,1.999': superellipse exponent P must be ≥ 2 (smaller P has "
            "infinite curvature at the axes)");
  EXPECT_EQ(input_error_message("superellipse:2,1,0.5e-6"),
            "object 'superellipse:2,1,0.5e-6': superellipse exponent P must be ≥ 2 (smaller P "
            "has infinite curvature at the axes)");
  // The first bad field is the one named.
  EXPECT_EQ(input_error_message("ellipse:0,x"), "object 'ellipse:0,x': A = '0' must be > 0");
  EXPECT_EQ(input_error_message("ellipse:,"),
            "object 'ellipse:,': A is missing; ellipse needs two numbers A,B");
}

}  // namespace
}  // namespace fingergait
