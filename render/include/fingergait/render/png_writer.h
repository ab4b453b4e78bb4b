// Writing RGBA8 images as PNG through libpng, atomically.
//
// Contract. write_png() encodes into a new file in the target's directory under a
// temporary name (".<name>.tmp-<pid>-<n>", created exclusively), closes it, and only then
// renames it onto `path` with std::filesystem::rename (atomic on POSIX file systems). On
// any failure the temporary file is removed and an existing file at `path` is left as it
// was, so an interrupted or failed write never leaves a truncated image. No fsync: this
// protects against a failed or killed process, not against power loss.
//
// libpng reports errors by longjmp; the setjmp region holds no C++ object with a
// destructor, and the png_struct/png_info pair and the FILE have RAII owners outside it.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "fingergait/core/error.h"
#include "fingergait/render/image.h"

namespace fingergait::render {

class PngError : public std::runtime_error {
 public:
  explicit PngError(const std::string& what) : std::runtime_error(what) {}
};

struct PngOptions {
  int compression_level = 6;  // zlib level, 0 (none, fastest) to 9 (smallest)
  // false: libpng's adaptive choice of a row filter for every row (smaller files);
  // true: no row filter, about twice as fast to encode (frame sequences).
  bool fast_filter = false;
};

// Writes image (8-bit RGBA, top row first, non-interlaced) to path: as an RGB PNG when every
// pixel is opaque (the same pixels, a quarter less to compress), else as RGBA. Throws PngError
// naming the path and the cause: an image whose pixel count does not match its size, a bad
// compression level, a directory that does not exist or is not writable, a libpng error
// (with its message) or a failed rename. Throws EnvironmentError (fingergait/core/error.h)
// naming the path and the cause when the medium fails rather than the path or the image: a
// write or close that fails (disk full, a file size limit, an I/O error), or a create or
// rename failing with an errno of is_environment_errno (fingergait/core/io.h).
void write_png(const std::filesystem::path& path, const ImageRgba8& image,
               const PngOptions& options = {});

}  // namespace fingergait::render
