#include "fingergait/render/png_writer.h"

#include <png.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csetjmp>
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
  const std::uint8_t* p = image.pixels.data();
  const std::size_t n = image.pixels.size();
  std::uint8_t all = 255;
  for (std::size_t i = 3; i < n; i += 4) all &= p[i];
  return all == 255;
}

std::filesystem::path temporary_name(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  std::string name = ".";
  name += temporary_stem(path.filename().string());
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
  if (!replaceable_by_file(path)) throw PngError(where + "not a regular file");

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

  // Encode.
  PngMessages messages;
  {
    PngWriteStruct png(&messages);
    errno = 0;
    if (!encode(png.png(), png.info(), file.get(), static_cast<png_uint_32>(image.width),
                static_cast<png_uint_32>(image.height), rows.data(), options.compression_level,
                options.fast_filter, opaque(image))) {
      const int err = errno;
      std::string cause = std::string("libpng: ") + messages.error;
      if (messages.warning[0] != '\0') cause += std::string(" (") + messages.warning + ")";
      // libpng's own fwrite failed ("Write Error"): the medium, not the image.
      if (std::ferror(file.get()) != 0)
        throw EnvironmentError(where + cause + ": " + (err != 0 ? std::strerror(err) : "?"));
      throw PngError(where + cause);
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
