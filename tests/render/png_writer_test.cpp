// Tests the atomic PNG writer: a round trip through libpng, and failures that leave no file
// (a path that cannot be written: PngError; a medium that is full: EnvironmentError).
#include "fingergait/render/png_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fingergait/core/error.h"
#include "support/file_size_limit.h"
#include "support/read_png.h"

namespace fingergait::render {
namespace {

namespace fs = std::filesystem;

// A fresh, empty directory per test, removed afterwards.
class PngWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fingergait_png_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<fs::path> files() const {
    return {fs::directory_iterator(dir_), fs::directory_iterator()};
  }
  fs::path dir_;
};

// A deterministic test pattern with varying alpha.
ImageRgba8 pattern(int w, int h) {
  ImageRgba8 image{w, h, std::vector<std::uint8_t>(4 * static_cast<std::size_t>(w * h))};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.pixels.data() + 4 * (y * w + x);
      p[0] = static_cast<std::uint8_t>(x * 255 / (w - 1));
      p[1] = static_cast<std::uint8_t>(y * 255 / (h - 1));
      p[2] = static_cast<std::uint8_t>((x * 7 + y * 13) % 256);
      p[3] = static_cast<std::uint8_t>(255 - (x + y) % 64);
    }
  }
  return image;
}

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(PngWriterTest, RoundTrip) {
  const ImageRgba8 image = pattern(37, 23);
  const fs::path path = dir_ / "pattern.png";
  write_png(path, image);
  const ImageRgba8 back = test_support::read_png(path);
  EXPECT_EQ(back.width, image.width);
  EXPECT_EQ(back.height, image.height);
  EXPECT_EQ(back.pixels, image.pixels);
  // Only the image is left: no temporary file.
  EXPECT_EQ(files(), std::vector<fs::path>{path});
  // Another compression level gives the same pixels.
  write_png(path, image, PngOptions{0});
  EXPECT_EQ(test_support::read_png(path).pixels, image.pixels);
  EXPECT_EQ(files().size(), 1u);
}

// An opaque image is written as RGB (colour type 2 in the IHDR chunk), one with any alpha
// below 255 as RGBA (type 6); both read back as the same RGBA pixels.
TEST_F(PngWriterTest, OpaqueImagesAreWrittenAsRgb) {
  ImageRgba8 opaque = pattern(37, 23);
  for (std::size_t i = 3; i < opaque.pixels.size(); i += 4) opaque.pixels[i] = 255;
  const ImageRgba8 translucent = pattern(37, 23);
  // The colour type is byte 25: the 8-byte signature, the chunk length and type, then
  // width (4), height (4), bit depth (1).
  const auto colour_type = [](const std::string& png) { return static_cast<int>(png.at(25)); };
  write_png(dir_ / "opaque.png", opaque);
  write_png(dir_ / "translucent.png", translucent);
  EXPECT_EQ(colour_type(contents(dir_ / "opaque.png")), 2);
  EXPECT_EQ(colour_type(contents(dir_ / "translucent.png")), 6);
  EXPECT_EQ(test_support::read_png(dir_ / "opaque.png").pixels, opaque.pixels);
  EXPECT_EQ(test_support::read_png(dir_ / "translucent.png").pixels, translucent.pixels);
}

TEST_F(PngWriterTest, UnwritableDirectoryThrowsAndLeavesNoFile) {
  const ImageRgba8 image = pattern(8, 8);
  // A directory that does not exist.
  const fs::path missing = dir_ / "no_such_dir" / "a.png";
  EXPECT_THROW(write_png(missing, image), PngError);
  EXPECT_FALSE(fs::exists(missing));
  EXPECT_FALSE(fs::exists(missing.parent_path()));
  // A "directory" that is a regular file (fails even for root, unlike a chmod).
  const fs::path plain = dir_ / "plain";
  std::ofstream(plain) << "x";
  EXPECT_THROW(write_png(plain / "b.png", image), PngError);
  EXPECT_EQ(files(), std::vector<fs::path>{plain});
}

// libpng fails during the write (a width over its default user limit of 1000000): the
// error arrives through longjmp as PngError with libpng's message, the temporary file is
// gone, and the image already at the path is untouched.
TEST_F(PngWriterTest, LibpngErrorLeavesTheOldFile) {
  const fs::path path = dir_ / "kept.png";
  write_png(path, pattern(8, 8));
  const std::string before = contents(path);
  const ImageRgba8 too_wide{1000001, 1, std::vector<std::uint8_t>(4 * 1000001, 0)};
  try {
    write_png(path, too_wide);
    FAIL() << "no exception";
  } catch (const PngError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("libpng"), std::string::npos) << what;
    EXPECT_NE(what.find("kept.png"), std::string::npos) << what;
  }
  EXPECT_EQ(contents(path), before);
  EXPECT_EQ(files(), std::vector<fs::path>{path});
}

// The medium takes no more (a file size limit; a full disk the same): EnvironmentError, not
// PngError, naming the path and the cause; the old image stays, no temporary is left.
TEST_F(PngWriterTest, FullMediumIsAnEnvironmentError) {
  const fs::path path = dir_ / "kept.png";
  write_png(path, pattern(8, 8));
  const std::string before = contents(path);
  {
    const test_support::FileSizeLimit limit(512);
    try {
      write_png(path, pattern(256, 256), PngOptions{0});
      FAIL() << "no exception";
    } catch (const PngError& e) {
      FAIL() << "PngError: " << e.what();
    } catch (const EnvironmentError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("kept.png"), std::string::npos) << what;
      EXPECT_NE(what.find("File too large"), std::string::npos) << what;
    }
  }
  EXPECT_EQ(contents(path), before);
  EXPECT_EQ(files(), std::vector<fs::path>{path});
}

TEST_F(PngWriterTest, RejectsBadImages) {
  const fs::path path = dir_ / "bad.png";
  EXPECT_THROW(write_png(path, ImageRgba8{}), PngError);
  EXPECT_THROW(write_png(path, ImageRgba8{4, 4, std::vector<std::uint8_t>(63)}), PngError);
  EXPECT_THROW(write_png(path, pattern(4, 4), PngOptions{10}), PngError);
  EXPECT_TRUE(files().empty());
}

}  // namespace
}  // namespace fingergait::render
