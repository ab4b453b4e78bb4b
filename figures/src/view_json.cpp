#include "view_json.h"

#include <cmath>
#include <cstdio>

namespace fingergait::figures {

void ViewJson::num(double v, int digits) {
  if (!std::isfinite(v)) {
    out_ += "null";
    return;
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  const std::string_view s(buf);
  out_ += (s == "-0") ? std::string_view("0") : s;
}

void ViewJson::num(const Vec2& p) {
  num(p.x());
  out_ += ',';
  num(p.y());
}

void ViewJson::str(std::string_view s) {
  out_ += '"';
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    char buf[8];
    if (c == '"' || c == '\\') {
      out_ += '\\';
      out_ += static_cast<char>(c);
    } else if (c < 0x20 || c == '<' || c == '>' || c == '&' || c == 0x7f) {
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out_ += buf;
    } else if (c == 0xe2 && i + 2 < s.size() && static_cast<unsigned char>(s[i + 1]) == 0x80 &&
               (static_cast<unsigned char>(s[i + 2]) == 0xa8 ||
                static_cast<unsigned char>(s[i + 2]) == 0xa9)) {
      out_ += static_cast<unsigned char>(s[i + 2]) == 0xa8 ? "\\u2028" : "\\u2029";
      i += 2;
    } else {
      out_ += static_cast<char>(c);
    }
  }
  out_ += '"';
}

void ViewJson::key(std::string_view k) {
  str(k);
  out_ += ':';
}

void ViewJson::field(std::string_view k, double v) {
  key(k);
  num(v);
  out_ += ',';
}

void ViewJson::field(std::string_view k, std::initializer_list<double> v) {
  key(k);
  out_ += '[';
  bool first = true;
  for (const double x : v) {
    if (!first) out_ += ',';
    first = false;
    num(x);
  }
  out_ += "],";
}

std::string html_escape(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (s.substr(i, 3) == "\xe2\x80\xa8" || s.substr(i, 3) == "\xe2\x80\xa9") {
      out += s[i + 2] == '\xa8' ? "&#x2028;" : "&#x2029;";
      i += 2;
      continue;
    }
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace fingergait::figures
