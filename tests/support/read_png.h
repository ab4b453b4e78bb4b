// Reading a PNG back in tests: libpng's simplified API, a different code path from
// render/'s writer (png_writer.h), so a test of what was written does not read it through the
// code under test.
#pragma once

#include <filesystem>

#include "fingergait/render/image.h"

namespace fingergait::test_support {

// The image at `path` as RGBA8; on failure a GoogleTest failure naming the file and libpng's
// message, and an empty image.
render::ImageRgba8 read_png(const std::filesystem::path& path);

}  // namespace fingergait::test_support
