// Labels through FreeType (private to fingergait::render): one font face, glyphs rendered
// to 8-bit coverage and cached, blended into an RGBA8 image on the CPU.
//
// Placement. The pen starts at the label's (x, y), the left end of the baseline, in pixels
// from the image's top-left; the baseline is the row boundary nearest y. Each glyph's bitmap
// goes at (round(pen_x) + bitmap_left, baseline - bitmap_top) and the pen moves by the glyph's
// advance (26.6 fixed point, no kerning). The em size is label.size pixels.
//
// Blending. Straight-alpha "over": with a = colour.a * coverage / 255,
//   A' = a + A (1 - a),   C' = (c a + C A (1 - a)) / A'   (C' = C where A' = 0).
#pragma once

#include <memory>
#include <string>

#include "fingergait/render/image.h"
#include "fingergait/render/scene.h"

namespace fingergait::render::internal {

// UTF-8 to code points; a malformed sequence becomes U+FFFD.
std::u32string decode_utf8(const std::string& text);

class TextRasterizer {
 public:
  // Loads the face at font_path (FT_Init_FreeType, FT_New_Face). Throws std::runtime_error
  // naming the path when the file is missing or FreeType rejects it.
  explicit TextRasterizer(const std::string& font_path);
  ~TextRasterizer();
  TextRasterizer(TextRasterizer&&) noexcept;
  TextRasterizer& operator=(TextRasterizer&&) noexcept;

  // Blends the label into image. Throws std::invalid_argument for a non-finite position or
  // a size outside (0, 4096], std::runtime_error for a FreeType error.
  void draw(const Label& label, ImageRgba8& image);

  // The pen advance of text at this size, in pixels (the label's width up to its last
  // glyph's side bearing).
  double advance(const std::string& text, double size);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fingergait::render::internal
