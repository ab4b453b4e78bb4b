#include "text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "fingergait/core/error.h"

namespace fingergait::render::internal {

namespace {

constexpr double kMaxSize = 4096.0;

// Every FreeType return code goes through here.
void check_ft(FT_Error error, const char* call, const std::string& context) {
  if (error == 0) return;
  const char* message = FT_Error_String(error);
  throw std::runtime_error("FreeType: " + std::string(call) + " failed for " + context +
                           " with error " + std::to_string(error) +
                           (message != nullptr ? std::string(" (") + message + ")" : ""));
}

struct LibraryFree {
  void operator()(FT_Library library) const { FT_Done_FreeType(library); }
};
struct FaceFree {
  void operator()(FT_Face face) const { FT_Done_Face(face); }
};

// One rendered glyph: coverage rows top first, its offset from the pen and its advance.
struct Glyph {
  int left = 0;
  int top = 0;
  int width = 0;
  int rows = 0;
  FT_Pos advance = 0;  // 26.6 pixels
  std::vector<std::uint8_t> coverage;
};

std::uint8_t to_byte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

}  // namespace

std::u32string decode_utf8(const std::string& text) {
  std::u32string out;
  out.reserve(text.size());
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char b = s[i];
    // The sequence length and the lead byte's payload.
    int extra = 0;
    char32_t cp = 0;
    if (b < 0x80) {
      cp = b;
    } else if ((b & 0xE0) == 0xC0) {
      extra = 1;
      cp = b & 0x1F;
    } else if ((b & 0xF0) == 0xE0) {
      extra = 2;
      cp = b & 0x0F;
    } else if ((b & 0xF8) == 0xF0) {
      extra = 3;
      cp = b & 0x07;
    } else {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    // Continuation bytes; overlong forms, surrogates and values past U+10FFFF are malformed.
    // k counts the bytes read; a malformed sequence skips the bytes read so far.
    bool ok = true;
    int k = 1;
    for (; k <= extra; ++k) {
      if (i + static_cast<std::size_t>(k) >= n || (s[i + k] & 0xC0) != 0x80) {
        ok = false;
        break;
      }
      cp = (cp << 6) | (s[i + k] & 0x3F);
    }
    static constexpr char32_t kMin[] = {0, 0x80, 0x800, 0x10000};
    if (!ok || cp < kMin[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
      out.push_back(U'\uFFFD');
      i += static_cast<std::size_t>(k);
      continue;
    }
    out.push_back(cp);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

// The library is declared before the face so that the face is freed first.
struct TextRasterizer::Impl {
  std::string path;
  std::unique_ptr<FT_LibraryRec_, LibraryFree> library;
  std::unique_ptr<FT_FaceRec_, FaceFree> face;
  FT_F26Dot6 current_size = 0;
  std::map<std::pair<FT_F26Dot6, char32_t>, Glyph> cache;

  // The em size in 26.6 pixels, checked.
  static FT_F26Dot6 size_26_6(double size) {
    if (!std::isfinite(size) || !(size > 0.0) || size > kMaxSize) {
      throw std::invalid_argument("label size " + std::to_string(size) +
                                  " outside (0, 4096] pixels");
    }
    return std::max<FT_F26Dot6>(1, std::lround(size * 64.0));
  }

  const Glyph& glyph(FT_F26Dot6 size, char32_t cp) {
    const auto key = std::make_pair(size, cp);
    if (const auto it = cache.find(key); it != cache.end()) return it->second;

    // Render the glyph at this size (72 dpi: points are pixels).
    if (size != current_size) {
      check_ft(FT_Set_Char_Size(face.get(), 0, size, 72, 72), "FT_Set_Char_Size", path);
      current_size = size;
    }
    check_ft(FT_Load_Char(face.get(), cp, FT_LOAD_RENDER), "FT_Load_Char", path);
    const FT_GlyphSlot slot = face->glyph;
    const FT_Bitmap& bitmap = slot->bitmap;
    if (bitmap.rows > 0 && bitmap.width > 0 && bitmap.pixel_mode != FT_PIXEL_MODE_GRAY) {
      throw std::runtime_error("FreeType: " + path + " gave a glyph bitmap that is not 8-bit gray");
    }

    // Copy its coverage, top row first whatever the pitch's sign.
    Glyph g;
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.width = static_cast<int>(bitmap.width);
    g.rows = static_cast<int>(bitmap.rows);
    g.advance = slot->advance.x;
    g.coverage.resize(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.rows));
    const int stride = std::abs(bitmap.pitch);
    for (int r = 0; r < g.rows; ++r) {
      const int src_row = bitmap.pitch >= 0 ? r : g.rows - 1 - r;
      std::copy_n(bitmap.buffer + static_cast<std::ptrdiff_t>(src_row) * stride, g.width,
                  g.coverage.begin() + static_cast<std::ptrdiff_t>(r) * g.width);
    }
    return cache.emplace(key, std::move(g)).first->second;
  }
};

TextRasterizer::TextRasterizer(const std::string& font_path) : impl_(std::make_unique<Impl>()) {
  impl_->path = font_path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(font_path, ec)) {
    throw EnvironmentError("font " + font_path +
                           " not found (Debian package fonts-dejavu-core provides it)");
  }
  FT_Library library = nullptr;
  check_ft(FT_Init_FreeType(&library), "FT_Init_FreeType", font_path);
  impl_->library.reset(library);
  FT_Face face = nullptr;
  check_ft(FT_New_Face(library, font_path.c_str(), 0, &face), "FT_New_Face", font_path);
  impl_->face.reset(face);
  if (!FT_IS_SCALABLE(face)) throw std::runtime_error("font " + font_path + " is not scalable");
}

TextRasterizer::~TextRasterizer() = default;
TextRasterizer::TextRasterizer(TextRasterizer&&) noexcept = default;
TextRasterizer& TextRasterizer::operator=(TextRasterizer&&) noexcept = default;

double TextRasterizer::advance(const std::string& text, double size) {
  const FT_F26Dot6 s = Impl::size_26_6(size);
  FT_Pos pen = 0;
  for (const char32_t cp : decode_utf8(text)) pen += impl_->glyph(s, cp).advance;
  return static_cast<double>(pen) / 64.0;
}

void TextRasterizer::draw(const Label& label, ImageRgba8& image) {
  if (!std::isfinite(label.x) || !std::isfinite(label.y) || std::abs(label.x) > 1e6 ||
      std::abs(label.y) > 1e6) {
    throw std::invalid_argument("label position is not finite or beyond 1e6 pixels");
  }
  const FT_F26Dot6 size = Impl::size_26_6(label.size);
  const double ca = std::clamp(static_cast<double>(label.color.a), 0.0, 1.0);
  if (!(ca > 0.0)) return;
  const double cr = std::clamp(static_cast<double>(label.color.r), 0.0, 1.0);
  const double cg = std::clamp(static_cast<double>(label.color.g), 0.0, 1.0);
  const double cb = std::clamp(static_cast<double>(label.color.b), 0.0, 1.0);

  FT_Pos pen = std::lround(label.x * 64.0);
  const long baseline = std::lround(label.y);
  for (const char32_t cp : decode_utf8(label.text)) {
    const Glyph& g = impl_->glyph(size, cp);
    const long gx = ((pen + 32) >> 6) + g.left;
    const long gy = baseline - g.top;
    pen += g.advance;

    // Blend the glyph's covered pixels that fall inside the image.
    for (int r = 0; r < g.rows; ++r) {
      const long y = gy + r;
      if (y < 0 || y >= image.height) continue;
      for (int c = 0; c < g.width; ++c) {
        const long x = gx + c;
        if (x < 0 || x >= image.width) continue;
        const std::uint8_t cov = g.coverage[static_cast<std::size_t>(r) * g.width + c];
        if (cov == 0) continue;
        std::uint8_t* p = image.pixels.data() + 4 * (static_cast<std::size_t>(y) * image.width +
                                                     static_cast<std::size_t>(x));
        const double a = ca * cov / 255.0;
        const double da = p[3] / 255.0;
        const double out_a = a + da * (1.0 - a);
        const double keep = da * (1.0 - a);
        p[0] = to_byte((cr * a + p[0] / 255.0 * keep) / out_a);
        p[1] = to_byte((cg * a + p[1] / 255.0 * keep) / out_a);
        p[2] = to_byte((cb * a + p[2] / 255.0 * keep) / out_a);
        p[3] = to_byte(out_a);
      }
    }
  }
}

}  // namespace fingergait::render::internal
