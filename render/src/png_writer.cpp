#include "fingergait/render/png_writer.h"

#include <png.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <system_error>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"

namespace fingergait::render {

namespace {

// Plain data filled by the libpng callbacks; read after a longjmp.
struct PngMessages {
  char error[256] = {};
  char warning[256] = {};
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* m = static_cast<PngMessages*>(png_get_error_ptr(png));
  std::snprintf(m->error, sizeof m->error, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp png, png_const_charp message) {
  auto* m = static_cast<PngMessages*>(png_get_error_ptr(png));
  if (m->warning[0] == '\0') std::snprintf(m->warning, sizeof m->warning, "%s", message);
}

// png_create_write_struct / png_create_info_struct, freed by png_destroy_write_struct.
class PngWriteStruct {
 public:
  explicit PngWriteStruct(PngMessages* messages)
      : png_(png_create_write_struct(PNG_LIBPNG_VER_STRING, messages, on_error, on_warning)) {
    if (png_ == nullptr) throw EnvironmentError("png_create_write_struct returned NULL");
    info_ = png_create_info_struct(png_);
    if (info_ == nullptr) {
      png_destroy_write_struct(&png_, nullptr);
      throw EnvironmentError("png_create_info_struct returned NULL");
    }
  }
  ~PngWriteStruct() { png_destroy_write_struct(&png_, &info_); }
  PngWriteStruct(const PngWriteStruct&) = delete;
  PngWriteStruct& operator=(const PngWriteStruct&) = delete;
  png_structp png() const { return png_; }
  png_infop info() const { return info_; }

 private:
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
};

// fopen / fclose; close() reports the result, the destructor closes silently.
class File {
 public:
  File(const std::filesystem::path& path, const char* mode) : f_(std::fopen(path.c_str(), mode)) {}
  ~File() {
    if (f_ != nullptr) std::fclose(f_);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  std::FILE* get() const { return f_; }
  // True when everything written reached the file.
  bool close() {
    const bool clean = std::ferror(f_) == 0;
    const bool closed = std::fclose(f_) == 0;  // closed even after an error
    f_ = nullptr;
    return clean && closed;
  }

 private:
  std::FILE* f_ = nullptr;
};

// Removes the temporary file unless released.
class TempFileGuard {
 public:
  explicit TempFileGuard(std::filesystem::path path) : path_(std::move(path)) {}
  ~TempFileGuard() {
    if (!path_.empty()) {
      std::error_code ignored;
      std::filesystem::remove(path_, ignored);
    }
  }
  TempFileGuard(const TempFileGuard&) = delete;
  TempFileGuard& operator=(const TempFileGuard&) = delete;
  void release() { path_.clear(); }

 private:
  std::filesystem::path path_;
};

// The setjmp region: only pointers and ints live here, so a longjmp out of libpng skips no
// destructor. Returns false when libpng reported an error.
// An opaque image is written as RGB: libpng drops the alpha byte of every pixel
// (png_set_filler on write), so a quarter less goes through zlib.
bool encode(png_structp png, png_infop info, std::FILE* file, png_uint_32 width, png_uint_32 height,
            png_bytepp rows, int level, bool fast_filter, bool opaque) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_compression_level(png, level);
  if (fast_filter) png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(png, info, width, height, 8, opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (opaque) png_set_filler(png, 0, PNG_FILLER_AFTER);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

bool opaque(const ImageRgba8& image) {
  // Eight bytes at a time, four accumulators: every alpha byte 255 when the AND of all
  // words has 0xff in each pixel's alpha byte.
  const std::uint8_t* p = image.pixels.data();
  const std::size_t n = image.pixels.size();
  std::uint64_t acc[4] = {~0ull, ~0ull, ~0ull, ~0ull};
  std::size_t i = 0;
  for (; i + 32 <= n; i += 32)
    for (int k = 0; k < 4; ++k) {
      std::uint64_t w;
      std::memcpy(&w, p + i + 8 * k, 8);
      acc[k] &= w;
    }
  const std::uint64_t all64 = acc[0] & acc[1] & acc[2] & acc[3];
  std::uint8_t all = static_cast<std::uint8_t>((all64 >> 24) & (all64 >> 56));  // bytes 3 and 7
  for (; i < n; i += 4) all &= p[i + 3];
  return all == 255;
}

// ---- PNGs of unfiltered rows, written without libpng ----------------------------------------
//
// With no row filter, libpng's work per row is a copy (and, for RGB, the alpha bytes dropped)
// before zlib; and zlib's adler32 is a byte-at-a-time loop. This writes the same file, byte
// for byte: the signature, IHDR, the zlib stream (the header libpng's deflateInit2 gives at
// window 15, a raw deflate stream from zlib with libpng's parameters — level, 8, the default
// strategy — and the adler32 of the filtered rows) in IDAT chunks of libpng's 8192 bytes,
// and IEND. Only for images whose filtered data exceed 16384 bytes: below that libpng shrinks
// the window (png_deflate_claim), and libpng writes them.

// adler32 of `n` bytes continuing from `adler`: the sums of 5552-byte blocks (the longest
// for which s2 fits 32 bits) in 16-byte steps with s2's weights, reduced mod 65521 per block.
std::uint32_t adler32_fast(std::uint32_t adler, const std::uint8_t* p, std::size_t n) {
  constexpr std::uint32_t kMod = 65521;
  constexpr std::size_t kBlock = 5552 / 16 * 16;  // 5536
  std::uint32_t s1 = adler & 0xffff, s2 = adler >> 16;
  while (n > 0) {
    const std::size_t len = std::min(n, kBlock);
    std::size_t i = 0;
    // 16 bytes a step: s2 += 16 s1 + sum (16 - j) b_j; s1 += sum b_j.
    std::uint32_t a[16] = {}, sum_s1 = 0;
    const std::size_t steps = len / 16;
    for (std::size_t k = 0; k < steps; ++k, i += 16) {
      sum_s1 += s1;  // s1 before the step, weighted 16 below
      for (int j = 0; j < 16; ++j) a[j] += p[i + j];
      std::uint32_t step = 0;
      for (int j = 0; j < 16; ++j) step += p[i + j];
      s1 += step;
    }
    // a[j]: the sum of byte j over the steps; each weighs 16 - j at its own step and 16 a
    // step afterwards, which the running s1 (sum_s1) carries: s2 += 16 sum_s1 + ...
    std::uint64_t t2 = s2 + 16ull * sum_s1;
    for (int j = 0; j < 16; ++j) t2 += static_cast<std::uint64_t>(16 - j) * a[j];
    s2 = static_cast<std::uint32_t>(t2 % kMod);
    for (; i < len; ++i) {
      s1 += p[i];
      s2 += s1;
    }
    s1 %= kMod;
    s2 %= kMod;
    p += len;
    n -= len;
  }
  return (s2 << 16) | s1;
}

class PngStreamWriter {
 public:
  explicit PngStreamWriter(std::FILE* f) : f_(f) {}
  bool ok() const { return ok_; }

  void chunk(const char* type, const std::uint8_t* data, std::size_t n) {
    std::uint8_t head[8];
    put32(head, static_cast<std::uint32_t>(n));
    std::memcpy(head + 4, type, 4);
    uLong crc = crc32(0L, head + 4, 4);
    if (n > 0) crc = crc32(crc, data, static_cast<uInt>(n));
    std::uint8_t tail[4];
    put32(tail, static_cast<std::uint32_t>(crc));
    write(head, 8);
    if (n > 0) write(data, n);
    write(tail, 4);
  }

  // The zlib stream's bytes, in IDAT chunks of kIdat bytes as they fill; flush_idat writes
  // the last, shorter one.
  void idat(const std::uint8_t* data, std::size_t n) {
    while (n > 0) {
      const std::size_t take = std::min(n, kIdat - fill_);
      std::memcpy(buffer_.data() + fill_, data, take);
      fill_ += take;
      data += take;
      n -= take;
      if (fill_ == kIdat) flush_idat();
    }
  }
  void flush_idat() {
    if (fill_ > 0) chunk("IDAT", buffer_.data(), fill_);
    fill_ = 0;
  }

  static void put32(std::uint8_t* p, std::uint32_t v) {
    p[0] = static_cast<std::uint8_t>(v >> 24);
    p[1] = static_cast<std::uint8_t>(v >> 16);
    p[2] = static_cast<std::uint8_t>(v >> 8);
    p[3] = static_cast<std::uint8_t>(v);
  }

  void write(const void* p, std::size_t n) {
    if (ok_ && std::fwrite(p, 1, n, f_) != n) ok_ = false;
  }

 private:
  static constexpr std::size_t kIdat = 8192;  // libpng's PNG_ZBUF_SIZE
  std::FILE* f_;
  bool ok_ = true;
  std::array<std::uint8_t, kIdat> buffer_{};
  std::size_t fill_ = 0;
};

// zlib's deflate state, ended on every path.
struct Deflater {
  z_stream zs{};
  bool open = false;
  ~Deflater() {
    if (open) deflateEnd(&zs);
  }
};

// Writes the PNG (see above); false with `error` set when zlib or the file fails.
bool encode_unfiltered(std::FILE* file, const ImageRgba8& image, int level, bool rgb,
                       std::string& error) {
  const auto width = static_cast<std::size_t>(image.width);
  const auto height = static_cast<std::size_t>(image.height);
  const std::size_t channels = rgb ? 3 : 4;
  const std::size_t row = 1 + channels * width;  // the filter byte (0, none) and the pixels

  PngStreamWriter out(file);
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  out.write(kSignature, 8);
  std::uint8_t ihdr[13];
  PngStreamWriter::put32(ihdr, static_cast<std::uint32_t>(width));
  PngStreamWriter::put32(ihdr + 4, static_cast<std::uint32_t>(height));
  ihdr[8] = 8;                                                    // bit depth
  ihdr[9] = rgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGB_ALPHA;  // 2 or 6
  ihdr[10] = ihdr[11] = ihdr[12] = 0;  // deflate, adaptive filtering (type 0), no interlace
  out.chunk("IHDR", ihdr, sizeof ihdr);

  Deflater d;
  if (deflateInit2(&d.zs, level, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    error = "zlib: deflateInit2 failed";
    return false;
  }
  d.open = true;
  // The zlib header deflateInit2 writes for window 15 (32 KB): CMF 0x78, FLG with the level's
  // class in bits 6-7 and the check bits.
  const unsigned level_class = level < 2 ? 0 : level < 6 ? 1 : level == 6 ? 2 : 3;
  unsigned header = (0x78u << 8) | (level_class << 6);
  header += 31 - header % 31;
  const std::uint8_t zhead[2] = {static_cast<std::uint8_t>(header >> 8),
                                 static_cast<std::uint8_t>(header)};
  out.idat(zhead, 2);

  // The filtered rows, a block of them at a time: packed, summed, deflated.
  constexpr std::size_t kRows = 16;
  std::vector<std::uint8_t> rows(kRows * row + 4);  // + 4: the last pixel's 4-byte store
  std::vector<std::uint8_t> compressed(deflateBound(&d.zs, kRows * row) + 64);
  std::uint32_t adler = 1;
  for (std::size_t y0 = 0; y0 < height; y0 += kRows) {
    const std::size_t n = std::min(kRows, height - y0);
    for (std::size_t r = 0; r < n; ++r) {
      std::uint8_t* dst = rows.data() + r * row;
      const std::uint8_t* src = image.pixels.data() + (y0 + r) * 4 * width;
      *dst++ = 0;
      if (rgb) {
        // Four bytes stored per pixel, three kept: the next pixel overwrites the alpha.
        for (std::size_t x = 0; x < width; ++x) std::memcpy(dst + 3 * x, src + 4 * x, 4);
      } else {
        std::memcpy(dst, src, 4 * width);
      }
    }
    const std::size_t bytes = n * row;
    adler = adler32_fast(adler, rows.data(), bytes);
    d.zs.next_in = rows.data();
    d.zs.avail_in = static_cast<uInt>(bytes);
    const int flush = y0 + n == height ? Z_FINISH : Z_NO_FLUSH;
    int rc = Z_OK;
    do {
      d.zs.next_out = compressed.data();
      d.zs.avail_out = static_cast<uInt>(compressed.size());
      rc = deflate(&d.zs, flush);
      if (rc == Z_STREAM_ERROR) {
        error = "zlib: deflate failed";
        return false;
      }
      out.idat(compressed.data(), compressed.size() - d.zs.avail_out);
    } while (d.zs.avail_out == 0 || (flush == Z_FINISH && rc != Z_STREAM_END));
  }
  std::uint8_t trailer[4];
  PngStreamWriter::put32(trailer, adler);
  out.idat(trailer, 4);
  out.flush_idat();
  out.chunk("IEND", nullptr, 0);
  if (!out.ok()) {
    error = "Write Error";
    return false;
  }
  return true;
}

std::filesystem::path temporary_name(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  std::string name = ".";
  name += path.filename().string();
  name += ".tmp-";
  name += std::to_string(static_cast<long>(::getpid()));
  name += "-";
  name += std::to_string(counter.fetch_add(1));
  return path.parent_path() / name;
}

}  // namespace

void write_png(const std::filesystem::path& path, const ImageRgba8& image,
               const PngOptions& options) {
  const std::string where = "write_png " + path.string() + ": ";

  // Validate the image and options.
  if (image.width < 1 || image.height < 1) throw PngError(where + "empty image");
  const std::size_t row = 4 * static_cast<std::size_t>(image.width);
  if (image.pixels.size() != row * static_cast<std::size_t>(image.height)) {
    throw PngError(where + "pixel buffer does not match " + std::to_string(image.width) + "x" +
                   std::to_string(image.height) + " RGBA8");
  }
  if (options.compression_level < 0 || options.compression_level > 9) {
    throw PngError(where + "compression level must be 0..9");
  }
  if (path.filename().empty()) throw PngError(where + "no file name");

  // Row pointers, top row first (libpng only reads through them).
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (std::size_t y = 0; y < rows.size(); ++y) {
    rows[y] = const_cast<png_bytep>(image.pixels.data() + y * row);
  }

  // Create the temporary file exclusively ("x"), next to the target.
  const std::filesystem::path tmp = temporary_name(path);
  errno = 0;
  File file(tmp, "wbx");
  if (file.get() == nullptr) {
    const int err = errno;
    std::string what = where + "cannot create " + tmp.string() + ": " + std::strerror(err);
    if (is_environment_errno(err)) throw EnvironmentError(what);
    throw PngError(what);
  }
  TempFileGuard guard(tmp);

  // Encode: unfiltered rows of more than 16384 bytes in all by encode_unfiltered, the rest
  // by libpng.
  const bool rgb = opaque(image);
  const std::size_t filtered = static_cast<std::size_t>(image.height) *
                               (1 + (rgb ? 3 : 4) * static_cast<std::size_t>(image.width));
  if (options.fast_filter && filtered > 16384) {
    std::string cause;
    errno = 0;
    if (!encode_unfiltered(file.get(), image, options.compression_level, rgb, cause)) {
      const int err = errno;
      if (std::ferror(file.get()) != 0)
        throw EnvironmentError(where + cause + ": " + (err != 0 ? std::strerror(err) : "?"));
      throw PngError(where + cause);
    }
  } else {
    PngMessages messages;
    {
      PngWriteStruct png(&messages);
      errno = 0;
      if (!encode(png.png(), png.info(), file.get(), static_cast<png_uint_32>(image.width),
                  static_cast<png_uint_32>(image.height), rows.data(), options.compression_level,
                  options.fast_filter, rgb)) {
        const int err = errno;
        std::string cause = std::string("libpng: ") + messages.error;
        if (messages.warning[0] != '\0') cause += std::string(" (") + messages.warning + ")";
        // libpng's own fwrite failed ("Write Error"): the medium, not the image.
        if (std::ferror(file.get()) != 0)
          throw EnvironmentError(where + cause + ": " + (err != 0 ? std::strerror(err) : "?"));
        throw PngError(where + cause);
      }
    }
  }
  if (!file.close()) {  // errno: of the failed write or of fclose
    const int err = errno;
    throw EnvironmentError(where + "writing " + tmp.string() + " failed" +
                           (err != 0 ? std::string(": ") + std::strerror(err) : std::string()));
  }

  // Move into place.
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::string what = where + "rename from " + tmp.string() + " failed: " + ec.message();
    if (const std::error_condition c = ec.default_error_condition();
        c.category() == std::generic_category() && is_environment_errno(c.value()))
      throw EnvironmentError(what);
    throw PngError(what);
  }
  guard.release();
}

}  // namespace fingergait::render
