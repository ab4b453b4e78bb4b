// Tests the labels' text (render/src/text.h) on the CPU: UTF-8 decoding by hand, advances
// against DejaVu Sans's own advance widths (its hmtx table, 2048 units an em), the pen's
// placement by shifting, and the blending against the "over" formula.
#include "text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "fingergait/core/error.h"
#include "fingergait/render/renderer.h"

namespace fingergait::render::internal {
namespace {

const std::string& font() {
  static const std::string path = RendererOptions{}.font_path;
  return path;
}

TextRasterizer& text() {
  static TextRasterizer t(font());
  return t;
}

ImageRgba8 filled(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
  ImageRgba8 im{w, h, {}};
  for (int i = 0; i < w * h; ++i) im.pixels.insert(im.pixels.end(), {r, g, b, a});
  return im;
}

ImageRgba8 drawn(const Label& label, const ImageRgba8& background) {
  ImageRgba8 im = background;
  text().draw(label, im);
  return im;
}

int changed_pixels(const ImageRgba8& a, const ImageRgba8& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.pixels.size(); i += 4)
    n += a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] ||
         a.pixels[i + 2] != b.pixels[i + 2] || a.pixels[i + 3] != b.pixels[i + 3];
  return n;
}

TEST(DecodeUtf8, CodePointsAndMalformedSequences) {
  // "H", θ (CE B8), € (E2 82 AC), U+1F600 (F0 9F 98 80).
  EXPECT_EQ(decode_utf8("H\xce\xb8\xe2\x82\xac\xf0\x9f\x98\x80"),
            (std::u32string{U'H', U'\u03b8', U'\u20ac', U'\U0001F600'}));
  EXPECT_EQ(decode_utf8(""), std::u32string());
  // A lone continuation byte, a byte that starts nothing (F8), each one U+FFFD.
  EXPECT_EQ(decode_utf8("a\x80"
                        "b\xf8"
                        "c"),
            (std::u32string{U'a', U'\uFFFD', U'b', U'\uFFFD', U'c'}));
  // Overlong "/" (C0 AF), a surrogate (ED A0 80), past U+10FFFF (F4 90 80 80): one U+FFFD each.
  EXPECT_EQ(decode_utf8("\xc0\xaf|\xed\xa0\x80|\xf4\x90\x80\x80"),
            (std::u32string{U'\uFFFD', U'|', U'\uFFFD', U'|', U'\uFFFD'}));
  // A sequence cut short by an ASCII byte, or by the end: the byte after it is kept.
  EXPECT_EQ(decode_utf8("\xe2\x82Z"), (std::u32string{U'\uFFFD', U'Z'}));
  EXPECT_EQ(decode_utf8("\xe2Z"), (std::u32string{U'\uFFFD', U'Z'}));
  EXPECT_EQ(decode_utf8("Z\xe2\x82"), (std::u32string{U'Z', U'\uFFFD'}));
  // The largest code point and the smallest of each length are fine.
  EXPECT_EQ(decode_utf8("\xf4\x8f\xbf\xbf\xc2\x80\xe0\xa0\x80\xf0\x90\x80\x80"),
            (std::u32string{U'\U0010FFFF', U'\u0080', U'\u0800', U'\U00010000'}));
}

// The advances are the font's hmtx widths scaled to the em: at 2048 px a unit is a pixel
// (the blanks, which have no outline to render: space 651, U+2003 2048, U+2009 409, U+2007
// 1303; at 4096 px the space is 1302), at 512 px a quarter (H 1540, e 1260, é 1260, ° 1024,
// − 1716, and U+FFFD 2100 for a malformed byte: widths whose quarter is a whole pixel, so
// the hinting's rounding leaves them exact).
TEST(TextAdvance, TheFontsAdvanceWidthsScaledToTheEm) {
  EXPECT_DOUBLE_EQ(text().advance(" \u2003\u2009\u2007", 2048), 651 + 2048 + 409 + 1303);
  EXPECT_DOUBLE_EQ(text().advance(" ", 4096), 2 * 651);
  EXPECT_DOUBLE_EQ(text().advance("He", 512), (1540 + 1260) / 4);
  EXPECT_DOUBLE_EQ(text().advance("\u00e9\u00b0\u2212", 512), (1260 + 1024 + 1716) / 4);
  EXPECT_DOUBLE_EQ(text().advance("\xff", 512), 2100 / 4);
  EXPECT_DOUBLE_EQ(text().advance("", 30), 0.0);
}

// At 24 px each glyph's advance is its width scaled, to within the hinting's rounding to a
// whole pixel; no kerning, so advances add up; sizes do not share cached glyphs.
TEST(TextAdvance, ScaledWidthsAddUpAndDependOnTheSize) {
  const std::string hello = "Hello World";  // H e l l o ␣ W o r l d
  const double units = 1540 + 1260 + 569 + 569 + 1253 + 651 + 2025 + 1253 + 842 + 569 + 1300;
  const double at12 = text().advance(hello, 12);
  const double at24 = text().advance(hello, 24);
  EXPECT_NEAR(at24, 24.0 * units / 2048.0, 0.5 * 11);
  EXPECT_NEAR(at12, 12.0 * units / 2048.0, 0.5 * 11);
  EXPECT_DOUBLE_EQ(text().advance(hello, 12), at12);
  EXPECT_DOUBLE_EQ(text().advance("Hello", 24) + text().advance(" World", 24), at24);
}

// The pen starts at round(x) and the baseline is round(y): moving a label by whole pixels
// moves its pixels by as much, and by less than half a pixel not at all.
TEST(TextDraw, PlacementShiftsWithThePen) {
  const ImageRgba8 white = filled(160, 60, 255, 255, 255, 255);
  const Color ink{0, 0, 0, 1};
  const ImageRgba8 base = drawn(Label{20, 40, "Hig", 24, ink}, white);
  ASSERT_GT(changed_pixels(base, white), 100);
  const ImageRgba8 moved = drawn(Label{30, 47, "Hig", 24, ink}, white);
  int compared = 0;
  for (int y = 0; y + 7 < 60; ++y) {
    for (int x = 0; x + 10 < 160; ++x) {
      ASSERT_EQ(base.at(x, y), moved.at(x + 10, y + 7)) << x << ", " << y;
      ++compared;
    }
  }
  EXPECT_GT(compared, 0);
  EXPECT_TRUE(drawn(Label{20.4, 40.4, "Hig", 24, ink}, white).pixels == base.pixels);
  EXPECT_TRUE(drawn(Label{19.6, 39.6, "Hig", 24, ink}, white).pixels == base.pixels);
  EXPECT_FALSE(drawn(Label{20.6, 40, "Hig", 24, ink}, white).pixels == base.pixels);
  // Cut at the image's left edge: what is left is the same pixels.
  const ImageRgba8 cut = drawn(Label{-2, 40, "Hig", 24, ink}, white);
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x + 22 < 160; ++x) ASSERT_EQ(cut.at(x, y), base.at(x + 22, y));
  // Wholly outside: nothing.
  EXPECT_EQ(changed_pixels(drawn(Label{500, 40, "Hig", 24, ink}, white), white), 0);
  EXPECT_EQ(changed_pixels(drawn(Label{20, -40, "Hig", 24, ink}, white), white), 0);
}

// One label's glyphs go where labels of one glyph each, each after the last one's advance,
// put them.
TEST(TextDraw, EachGlyphAtThePenAdvancedByTheOnesBefore) {
  const ImageRgba8 white = filled(200, 50, 255, 255, 255, 255);
  const Color ink{0.1f, 0.2f, 0.7f, 1};
  const double size = 21.0;
  const ImageRgba8 whole = drawn(Label{7, 35, "AVo\xce\xb8", size, ink}, white);
  ImageRgba8 parts = white;
  double x = 7;
  for (const std::string glyph : {"A", "V", "o", "\xce\xb8"}) {
    text().draw(Label{x, 35, glyph, size, ink}, parts);
    x += text().advance(glyph, size);
  }
  EXPECT_TRUE(parts.pixels == whole.pixels);
  EXPECT_DOUBLE_EQ(x - 7, text().advance("AVo\xce\xb8", size));
}

// On a transparent image the alpha is the coverage times the colour's alpha and the colour
// is the label's; over an opaque grey each pixel is the "over" of that coverage,
// a c + (1 - a) C, and stays opaque.
TEST(TextDraw, BlendsOverByCoverage) {
  const Label red{6, 30, "Blend", 26, Color{1, 0, 0, 1}};
  const ImageRgba8 clear = filled(120, 40, 0, 0, 0, 0);
  const ImageRgba8 coverage = drawn(red, clear);
  const ImageRgba8 grey = filled(120, 40, 100, 100, 100, 255);
  const ImageRgba8 over = drawn(red, grey);
  Label half = red;
  half.color.a = 0.5f;
  const ImageRgba8 half_coverage = drawn(half, clear);
  int partial = 0, covered = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 120; ++x) {
      const auto c = coverage.at(x, y);
      const auto o = over.at(x, y);
      const auto h = half_coverage.at(x, y);
      if (c[3] == 0) {
        EXPECT_EQ(o, grey.at(x, y));
        EXPECT_EQ(h[3], 0);
        continue;
      }
      ++covered;
      partial += c[3] < 255;
      EXPECT_EQ(c[0], 255);
      EXPECT_EQ(c[1], 0);
      EXPECT_EQ(c[2], 0);
      const double a = c[3] / 255.0;
      EXPECT_NEAR(o[0], 255.0 * a + 100.0 * (1.0 - a), 0.6) << x << ", " << y;
      EXPECT_NEAR(o[1], 100.0 * (1.0 - a), 0.6) << x << ", " << y;
      EXPECT_EQ(o[3], 255);
      EXPECT_NEAR(h[3], 0.5 * c[3], 0.6) << x << ", " << y;
    }
  }
  EXPECT_GT(covered, 150);
  EXPECT_GT(partial, 30);  // antialiased edges
  // A colour of alpha 0 leaves the image as it was.
  Label none = red;
  none.color.a = 0;
  EXPECT_EQ(changed_pixels(drawn(none, grey), grey), 0);
}

TEST(TextRasterizer, RejectsBadSizesPositionsAndFonts) {
  ImageRgba8 im = filled(10, 10, 0, 0, 0, 0);
  for (const double size : {0.0, -3.0, 4097.0, double{NAN}}) {
    EXPECT_THROW(text().draw(Label{1, 5, "x", size, Color{}}, im), std::invalid_argument) << size;
    EXPECT_THROW(text().advance("x", size), std::invalid_argument) << size;
  }
  EXPECT_THROW(text().draw(Label{NAN, 5, "x", 10, Color{}}, im), std::invalid_argument);
  EXPECT_THROW(text().draw(Label{1, 2e6, "x", 10, Color{}}, im), std::invalid_argument);

  try {
    TextRasterizer missing("/nonexistent/NoSuchFace.ttf");
    ADD_FAILURE() << "a missing font was accepted";
  } catch (const EnvironmentError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/NoSuchFace.ttf"), std::string::npos);
  }
  const std::filesystem::path junk =
      std::filesystem::temp_directory_path() / "fingergait_text_test_not_a_font.ttf";
  std::ofstream(junk) << "this is not a font";
  try {
    TextRasterizer bad(junk.string());
    ADD_FAILURE() << "a file that is no font was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("FT_New_Face"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(junk.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(junk);
}

TEST(TextRasterizer, AMovedRasterizerKeepsItsFace) {
  TextRasterizer a(font());
  const double w = a.advance("moved", 18);
  TextRasterizer b = std::move(a);
  EXPECT_DOUBLE_EQ(b.advance("moved", 18), w);
  TextRasterizer c(font());
  c = std::move(b);
  EXPECT_DOUBLE_EQ(c.advance("moved", 18), w);
  EXPECT_DOUBLE_EQ(w, text().advance("moved", 18));
}

}  // namespace
}  // namespace fingergait::render::internal
