// The JSON text of view.html's data (view_page.cpp), written by hand so that every number
// has one fixed form (the same run, the same bytes) and every string is safe inside a
// <script> element; and HTML text escaping for the page's title.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

#include "fingergait/core/types.h"

namespace fingergait::figures {

// Digits: positions and directions to 6 significant digits (a micro-unit of a unit-sized
// scene, far below a pixel), times to 10 (rows a CVODE step apart stay apart), the
// readout's values to 6.
inline constexpr int kGeometryDigits = 6;
inline constexpr int kTimeDigits = 10;

class ViewJson {
 public:
  void raw(std::string_view s) { out_ += s; }
  // "%.*g" of v ("-0" as "0"), null when not finite.
  void num(double v, int digits = kGeometryDigits);
  // x,y
  void num(const Vec2& p);
  void integer(long long v) { out_ += std::to_string(v); }
  // A JSON string: " and \ escaped, every control character, <, >, &, DEL, U+2028 and
  // U+2029 as \u escapes, so that no "</script>" nor a line terminator of JavaScript appears.
  void str(std::string_view s);
  // "k":
  void key(std::string_view k);
  // "k":v, and "k":[v, …], (each with its trailing comma).
  void field(std::string_view k, double v);
  void field(std::string_view k, std::initializer_list<double> v);
  std::string& text() { return out_; }

 private:
  std::string out_;
};

// HTML text: &, <, >, " and ' as entities, U+2028 and U+2029 as character references.
std::string html_escape(std::string_view s);

}  // namespace fingergait::figures
