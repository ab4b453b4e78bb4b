// Tests the export's encoder pool (figures/src/frame_encoders.h) where frames_test does not:
// its buffers sized off the drawing thread and reused (encoders + 2 of them), PNG jobs
// whose files decode (libpng, tests/support/read_png.h) to the pixels each frame was drawn
// with, and the jobs not started dropped when the pool is destroyed.
#include "frame_encoders.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "fingergait/render/png_writer.h"
#include "support/read_png.h"

namespace fingergait::figures::internal {
namespace {

using render::ImageRgba8;

// With encoders and an image size, acquire hands out buffers already that size and
// zero-filled; over many frames exactly encoders + 2 distinct buffers go round. With no
// encoder the size is not applied and one buffer serves every frame.
TEST(FrameEncoders, BuffersSizedAheadAndReused) {
  for (const int encoders : {0, 1, 3}) {
    std::set<const ImageRgba8*> seen;
    bool sized = true;
    std::mutex m;
    {
      FrameEncoders pool(
          encoders,
          [&](int, const ImageRgba8&) {
            std::this_thread::sleep_for(std::chrono::microseconds(300));
          },
          4096);
      for (int k = 0; k < 40; ++k) {
        ImageRgba8& image = pool.acquire();
        {
          const std::lock_guard lock(m);
          if (!seen.count(&image)) {
            sized &= encoders == 0 ? image.pixels.empty()
                                   : image.pixels.size() == 4096 &&
                                         std::all_of(image.pixels.begin(), image.pixels.end(),
                                                     [](std::uint8_t b) { return b == 0; });
          }
          seen.insert(&image);
        }
        image.pixels.assign(image.pixels.size(), 7);  // dirty it for its next frame
        pool.submit(k, image);
      }
      pool.finish();
    }
    EXPECT_TRUE(sized) << encoders << " encoders";
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(encoders > 0 ? encoders + 2 : 1)) << encoders;
  }
}

// Each frame drawn as its own pattern and written by a job as a PNG: every file decodes to
// the pattern of its frame, whichever encoder wrote it and whatever the buffer drew next.
TEST(FrameEncoders, PngJobsDecodeToEachFramesPixels) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("fingergait_frame_encoders_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto name = [&](int frame) { return dir / ("f" + std::to_string(frame) + ".png"); };
  const auto pattern = [](int frame, int x, int y, int c) {
    return static_cast<std::uint8_t>(c == 3 ? 255 - frame
                                            : (frame * 31 + x * 7 + y * 13 + c * 50) % 256);
  };
  constexpr int kW = 12, kH = 5, kFrames = 10;
  {
    FrameEncoders pool(
        2, [&](int frame, const ImageRgba8& image) { render::write_png(name(frame), image); });
    for (int f = 0; f < kFrames; ++f) {
      ImageRgba8& image = pool.acquire();
      image.width = kW;
      image.height = kH;
      image.pixels.resize(4 * kW * kH);
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
          for (int c = 0; c < 4; ++c) image.pixels[4 * (y * kW + x) + c] = pattern(f, x, y, c);
      pool.submit(f, image);
    }
    pool.finish();
  }
  for (int f = 0; f < kFrames; ++f) {
    const ImageRgba8 back = test_support::read_png(name(f));
    ASSERT_EQ(back.width, kW) << f;
    ASSERT_EQ(back.height, kH) << f;
    int wrong = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x)
        for (int c = 0; c < 4; ++c)
          wrong += back.at(x, y)[static_cast<std::size_t>(c)] != pattern(f, x, y, c);
    EXPECT_EQ(wrong, 0) << "frame " << f;
  }
  std::filesystem::remove_all(dir);
}

// Destroyed without finish while one encoder is busy with a slow job: the jobs still queued
// are dropped, not run.
TEST(FrameEncoders, DestroyingThePoolDropsJobsNotStarted) {
  std::atomic<int> ran{0};
  {
    FrameEncoders pool(1, [&](int, const ImageRgba8&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      ++ran;
    });
    for (int k = 0; k < 3; ++k) pool.submit(k, pool.acquire());  // the 3 buffers
  }
  EXPECT_LT(ran.load(), 3);
}

}  // namespace
}  // namespace fingergait::figures::internal
