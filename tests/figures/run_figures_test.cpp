// Tests a run directory's figures (figures/run_figures.h) on the 120° example: rows whose
// slide the scenario does not have refused before anything is written, nothing drawn when
// nothing is asked for, and, through one renderer thread (one GL context), the frames and
// Fig. 7 written as PNGs that decode (libpng) to the asked size, with one gait jump for each
// time a finger is placed again somewhere else.
#include "fingergait/figures/run_figures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "fingergait/core/error.h"
#include "fingergait/render/renderer_thread.h"
#include "support/example_run.h"
#include "support/read_png.h"

namespace fingergait::figures {
namespace {

namespace fs = std::filesystem;
using test_support::example_run;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("fingergait_run_figures_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::size_t files_in(const fs::path& d) {
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(d)) n += e.is_regular_file();
  return n;
}

TEST(RunFigures, RowsWithAnotherSlideAreRefusedBeforeAnythingIsWritten) {
  const auto& ex = example_run();
  std::vector<sim::TrajectoryRow> rows = ex.result.trajectory.rows;
  rows.back().kind = sim::PhaseKind::slide;  // the example has no slide
  const fs::path dir = fresh_dir("refused");
  EXPECT_THROW(write_run_figures(ex.scenario, rows, dir, RunFigures{}), InputError);
  EXPECT_EQ(files_in(dir), 0u);
  fs::remove_all(dir);
}

TEST(RunFigures, NothingAskedNothingDrawn) {
  const auto& ex = example_run();
  const fs::path dir = fresh_dir("nothing");
  RunFigures none;
  none.frames = none.sheet = none.cspace = false;
  const RunFiguresWritten w = write_run_figures(ex.scenario, ex.result.trajectory.rows, dir, none);
  EXPECT_EQ(w.exported.frames, 0);
  EXPECT_FALSE(w.cspace);
  EXPECT_EQ(w.gait_jumps, 0u);
  EXPECT_EQ(files_in(dir), 0u);
  // Fig. 7 needs rows: with none it is not drawn either.
  none.cspace = true;
  EXPECT_FALSE(write_run_figures(ex.scenario, {}, dir, none).cspace);
  EXPECT_EQ(files_in(dir), 0u);
  fs::remove_all(dir);
}

// Two frames (no sheet) and Fig. 7, all through the caller's renderer thread at 960 x 720.
TEST(RunFigures, FramesAndCspaceThroughTheCallersRenderer) {
  const auto& ex = example_run();
  const std::vector<sim::TrajectoryRow>& rows = ex.result.trajectory.rows;
  render::RendererOptions ro;
  render::RendererThread renderer(ro);
  RunFigures f;
  f.count = 2;
  f.sheet = false;
  f.renderer = &renderer;
  const fs::path dir = fresh_dir("drawn");
  const RunFiguresWritten w = write_run_figures(ex.scenario, rows, dir, f);
  EXPECT_EQ(w.exported.frames, 2);
  EXPECT_TRUE(w.cspace);
  EXPECT_EQ(files_in(dir), 3u);
  for (const fs::path& png :
       {dir / "frames" / "frame_0001.png", dir / "frames" / "frame_0002.png", dir / "cspace.png"}) {
    const render::ImageRgba8 image = test_support::read_png(png);
    EXPECT_EQ(image.width, 960) << png;
    EXPECT_EQ(image.height, 720) << png;
  }
  // A gait jump (cspace_figure.h) each time a finger that has touched is placed again (not
  // touching in one row, touching in the next) at another u than the one it was lifted at;
  // a finger's first contact is none, nor is a finger put back where it left.
  std::size_t placements = 0;
  std::vector<double> held(rows[0].contacts.size(), NAN);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t i = 0; i < rows[r].contacts.size(); ++i) {
      const sim::Contact& c = rows[r].contacts[i];
      if (!c.touching) continue;
      const double step = std::remainder(c.u - held[i], kTwoPi);  // NaN before a first contact
      placements += r > 0 && !rows[r - 1].contacts[i].touching && std::abs(step) > 1e-9;
      held[i] = c.u;
    }
  }
  EXPECT_GT(placements, 0u);
  EXPECT_EQ(w.gait_jumps, placements);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fingergait::figures
