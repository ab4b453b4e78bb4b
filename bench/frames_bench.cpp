// Frame export (issue 4's speed target: the whole 40-frame export of the 120° example in
// under 0.7 s on this machine's 2 cores, beyond the run without frames). The example is
// simulated once, outside the timed loops. Benchmarks, wall-clock:
//   BM_RendererSetup        a 960x720 Renderer made (GL context, framebuffers, shaders)
//   BM_FrameScene           one frame's Scene built (frame_scene), nothing drawn
//   BM_DrawFrame            one 960x720 frame drawn (Renderer::draw), no PNG, one thread
//   BM_WritePng             one drawn 960x720 frame encoded and written (zlib level 1)
//   BM_FramesPng/threads:T  export_frames of the 40 frames at 960x720 without the contact
//                           sheet, T drawing threads: frames per second including PNG
//                           encoding and the files' writes (items_per_second = frames/s)
//   BM_ExportExample        the whole export as `fingergait run` does it: 40 frames and the
//                           contact sheet, all hardware threads
// Files go to a fresh directory under the system's temporary directory, removed at the end.
// Results in bench/README.md.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "fingergait/figures/frame_scene.h"
#include "fingergait/figures/frames.h"
#include "fingergait/render/png_writer.h"
#include "fingergait/render/renderer.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"
#include "support/example_run.h"

namespace fingergait {
namespace {

namespace fs = std::filesystem;

using Example = test_support::ExampleRun;
const Example& example() { return test_support::example_run(); }

fs::path out_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("fingergait_frames_bench_" + std::to_string(::getpid())) / name;
  fs::create_directories(d);
  return d;
}

void BM_RendererSetup(benchmark::State& state) {
  for (auto _ : state) {
    render::Renderer renderer(render::RendererOptions{.width = 960, .height = 720});
    benchmark::DoNotOptimize(renderer.width());
  }
}
BENCHMARK(BM_RendererSetup)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FrameScene(benchmark::State& state) {
  const Example& ex = example();
  const auto& rows = ex.result.trajectory.rows;
  const std::vector<figures::FrameState> states = figures::frame_states(rows, 40);
  const render::View view = figures::fit_view(ex.scenario.model, rows);
  std::size_t k = 0;
  for (auto _ : state) {
    const figures::FrameState& s = states[k++ % states.size()];
    const render::Scene scene =
        figures::frame_scene(ex.scenario.model, s.row, figures::FrameLabel{s.frame, 1.0}, view);
    benchmark::DoNotOptimize(scene.items.data());
  }
}
BENCHMARK(BM_FrameScene)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_WritePng(benchmark::State& state) {
  const Example& ex = example();
  const auto& rows = ex.result.trajectory.rows;
  const std::vector<figures::FrameState> states = figures::frame_states(rows, 40);
  const render::View view = figures::fit_view(ex.scenario.model, rows);
  render::Renderer renderer(render::RendererOptions{.width = 960, .height = 720});
  const figures::FrameState& s = states[states.size() / 2];
  const render::ImageRgba8 image = renderer.draw(
      figures::frame_scene(ex.scenario.model, s.row, figures::FrameLabel{s.frame, 1.0}, view));
  const fs::path file = out_dir("write_png") / "frame.png";
  for (auto _ : state)
    render::write_png(file, image, render::PngOptions{.compression_level = 1, .fast_filter = true});
}
BENCHMARK(BM_WritePng)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DrawFrame(benchmark::State& state) {
  const Example& ex = example();
  const auto& rows = ex.result.trajectory.rows;
  const std::vector<figures::FrameState> states = figures::frame_states(rows, 40);
  const render::View view = figures::fit_view(ex.scenario.model, rows);
  render::Renderer renderer(render::RendererOptions{.width = 960, .height = 720});
  std::size_t k = 0;
  render::ImageRgba8 image;
  for (auto _ : state) {
    const figures::FrameState& s = states[k++ % states.size()];
    renderer.draw(
        figures::frame_scene(ex.scenario.model, s.row, figures::FrameLabel{s.frame, 1.0}, view),
        image);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_DrawFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FramesPng(benchmark::State& state) {
  const Example& ex = example();
  const fs::path dir = out_dir("png" + std::to_string(state.range(0)));
  figures::ExportOptions options;
  options.threads = static_cast<int>(state.range(0));
  options.contact_sheet = false;
  figures::ExportResult result;
  for (auto _ : state) {
    result = figures::export_frames(ex.scenario.model, ex.result.trajectory.rows, dir, options);
    benchmark::DoNotOptimize(result.frames);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * options.count);
  state.counters["threads_used"] = result.threads;
}
BENCHMARK(BM_FramesPng)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_ExportExample(benchmark::State& state) {
  const Example& ex = example();
  const fs::path dir = out_dir("export");
  figures::ExportOptions options;  // 40 frames, 960x720, contact sheet, all threads
  options.count = ex.scenario.frames;
  figures::ExportResult result;
  for (auto _ : state) {
    result = figures::export_frames(ex.scenario.model, ex.result.trajectory.rows, dir, options);
    benchmark::DoNotOptimize(result.frames);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * options.count);
  state.counters["threads_used"] = result.threads;
}
BENCHMARK(BM_ExportExample)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace fingergait

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  std::filesystem::remove_all(std::filesystem::temp_directory_path() /
                                  ("fingergait_frames_bench_" + std::to_string(::getpid())),
                              ec);
  return 0;
}
