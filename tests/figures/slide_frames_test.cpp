// Tests the frames of a slide end to end, through the built program: `fingergait run
// scenarios/ellipse_slide.yaml` draws the sliding finger in kFingerSliding in the frames of its
// slide and in no other frame, `fingergait render` redraws them so from the recorded run, and
// a recorded trajectory.csv whose slide row the scenario.yaml does not have is refused (exit 2,
// one line).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fingergait/figures/frame_scene.h"
#include "fingergait/figures/frames.h"
#include "fingergait/record/compare.h"
#include "fingergait/render/image.h"
#include "support/read_png.h"
#include "support/subprocess.h"
#include "support/test_paths.h"

namespace fingergait::figures {
namespace {

using render::ImageRgba8;

namespace fs = std::filesystem;
using test_support::run_process;

const fs::path kScenario = fs::path(FINGERGAIT_SOURCE_DIR) / "scenarios/ellipse_slide.yaml";

// The pixels of the slider's colour, within 3 levels a channel. Its red is 0, which no
// other colour of a frame, nor a blend of them, comes near but black text, whose green and
// blue are 0 too.
long slider_pixels(const ImageRgba8& image) {
  const auto level = [](float c) { return static_cast<int>(std::lround(255.0f * c)); };
  const int r = level(kFingerSliding.r), g = level(kFingerSliding.g), b = level(kFingerSliding.b);
  long n = 0;
  for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4)
    if (std::abs(image.pixels[i] - r) <= 3 && std::abs(image.pixels[i + 1] - g) <= 3 &&
        std::abs(image.pixels[i + 2] - b) <= 3)
      ++n;
  return n;
}

// Checks the `count` frames of DIR/frames against the kinds of the rows they show
// (frame_states of DIR/trajectory.csv): the slider's colour in every slide frame, in no other.
void check_frames(const fs::path& dir, int count) {
  const std::vector<sim::TrajectoryRow> rows =
      record::trajectory_rows(record::read_trajectory_csv(dir / "trajectory.csv"));
  const std::vector<FrameState> states = frame_states(rows, count);
  int slides = 0, others = 0;
  for (const FrameState& s : states) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", s.frame);
    const ImageRgba8 image = test_support::read_png(dir / "frames" / name);
    ASSERT_GT(image.width, 0) << name;
    const long n = slider_pixels(image);
    if (s.row.kind == sim::PhaseKind::slide) {
      ++slides;
      EXPECT_GT(n, 100) << name << " (t = " << s.row.t << ", a slide frame)";
    } else {
      ++others;
      EXPECT_EQ(n, 0) << name << " (t = " << s.row.t << ", a " << sim::to_string(s.row.kind)
                      << " frame)";
    }
  }
  EXPECT_GE(slides, 2);
  EXPECT_GE(others, 2);
}

TEST(SlideFrames, RunAndRenderDrawTheSliderInTheSlideFramesOnly) {
  const fs::path scratch = test_support::scratch_directory("slide_frames");
  const fs::path out = scratch / "run";
  const auto run =
      run_process(FINGERGAIT_EXE,
                  {"run", kScenario.string(), "--out", out.string(), "--size", "320x240"}, scratch);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  check_frames(out, 40);

  const auto render = run_process(
      FINGERGAIT_EXE, {"render", out.string(), "--size", "320x240", "--frames", "15"}, scratch);
  ASSERT_EQ(render.exit_code, 0) << render.err;
  check_frames(out, 15);
  fs::remove_all(scratch);
}

TEST(SlideFrames, RenderRefusesASlideRowTheScenarioDoesNotHave) {
  const fs::path scratch = test_support::scratch_directory("slide_frames_bad");
  const fs::path out = scratch / "run";
  const auto run = run_process(
      FINGERGAIT_EXE, {"run", kScenario.string(), "--out", out.string(), "--no-frames"}, scratch);
  ASSERT_EQ(run.exit_code, 0) << run.err;

  // The first row (phase 0, a roll) turned into a slide row: kind slide and a holding force.
  const fs::path csv = out / "trajectory.csv";
  std::string text = test_support::read_file(csv);
  const std::size_t line = text.find('\n') + 1;
  const std::size_t end = text.find('\n', line);
  const std::size_t kind = text.find(",roll,", line);
  ASSERT_LT(kind, end);
  // holding_force: the cell after as many commas as there are columns before it.
  const std::string header = text.substr(0, line);
  std::size_t comma = 0;
  for (std::size_t at = 0; at < header.find("holding_force"); ++at) comma += header[at] == ',';
  std::size_t cell = line;
  for (std::size_t k = 0; k < comma; ++k) cell = text.find(',', cell) + 1;
  text.insert(cell, "1");
  text.replace(kind, 6, ",slide,");
  std::ofstream(csv, std::ios::binary) << text;

  const auto render = run_process(FINGERGAIT_EXE, {"render", out.string()}, scratch);
  EXPECT_EQ(render.exit_code, 2) << render.err;
  EXPECT_NE(render.err.find("trajectory.csv: the row at t = 0 is a slide row of phase 0, which "
                            "the scenario has as a roll (its trajectory and scenario disagree)"),
            std::string::npos)
      << render.err;
  EXPECT_EQ(test_support::count_lines(render.err), 1) << render.err;
  EXPECT_FALSE(fs::exists(out / "frames"));
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace fingergait::figures
