// Golden images: small frames of the 120° example at three fixed times and of a
// scene the renderer was never tuned on (scenarios/superellipse_four_fingers.yaml: another
// shape, four fingers), drawn as the frame export draws them and compared with the PNGs in
// tests/figures/golden/ with a tolerance, never byte equality: at most 0.5% of the pixels
// may differ by more than 16 levels in some channel, and the mean absolute difference over
// all channels must be at most 1 level. A failure names the frame, the counts, the box of
// the differing pixels and the first few of them, and leaves NAME.actual.png and
// NAME.diff.png in the test's working directory.
//
// Re-blessing (tests/golden/README.md): FINGERGAIT_BLESS_IMAGES=1 makes the test write
// the goldens instead of comparing.
//
// Also: `fingergait run … --video` and `fingergait render … --video` without ffmpeg on PATH
// (exit 0 and one clear line), with a stand-in ffmpeg script (the argv it is given, and
// motion.mp4 / motion.gif renamed into place), and with the real ffmpeg (scripts/
// install_deps.sh installs it): both videos decoded again frame by frame match the PNGs.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "fingergait/figures/frame_scene.h"
#include "fingergait/figures/frames.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/render/png_writer.h"
#include "fingergait/render/renderer.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"
#include "support/read_png.h"
#include "support/test_paths.h"

namespace fingergait::figures {
namespace {

using render::ImageRgba8;
using render::PngOptions;
using render::Renderer;
using render::RendererOptions;
using render::View;
using render::write_png;

namespace fs = std::filesystem;

const fs::path kSource = fs::path(FINGERGAIT_SOURCE_DIR) / "tests/figures";
const fs::path kGoldenDir = kSource / "golden";
const fs::path kScenarioDir = (kSource / "../../scenarios").lexically_normal();
constexpr int kWidth = 320, kHeight = 240;

bool blessing() {
  const char* v = std::getenv("FINGERGAIT_BLESS_IMAGES");
  return v != nullptr && std::string(v) == "1";
}

struct Difference {
  bool same_size = false;
  long big = 0;                          // pixels with some channel differing by more than 16
  double mean_abs = 0.0;                 // over all channels
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // box of the big differences
  std::vector<std::string> first;        // the first few, "(x, y) a vs b"
  ImageRgba8 diff;                       // white, big differences in red
};

Difference compare(const ImageRgba8& actual, const ImageRgba8& golden) {
  Difference d;
  d.same_size = actual.width == golden.width && actual.height == golden.height &&
                actual.pixels.size() == golden.pixels.size();
  if (!d.same_size) return d;
  d.diff = {actual.width, actual.height, std::vector<std::uint8_t>(actual.pixels.size(), 255)};
  d.x0 = actual.width;
  d.y0 = actual.height;
  long sum = 0;
  for (int y = 0; y < actual.height; ++y)
    for (int x = 0; x < actual.width; ++x) {
      const auto a = actual.at(x, y), g = golden.at(x, y);
      int worst = 0;
      for (int c = 0; c < 4; ++c) {
        const int delta = std::abs(int(a[c]) - int(g[c]));
        sum += delta;
        worst = std::max(worst, delta);
      }
      if (worst <= 16) continue;
      ++d.big;
      d.x0 = std::min(d.x0, x), d.y0 = std::min(d.y0, y);
      d.x1 = std::max(d.x1, x), d.y1 = std::max(d.y1, y);
      const std::size_t i = 4 * (std::size_t(y) * std::size_t(actual.width) + std::size_t(x));
      d.diff.pixels[i + 1] = d.diff.pixels[i + 2] = 0;
      if (d.first.size() < 8) {
        std::ostringstream s;
        s << "(" << x << ", " << y << ") rgba " << int(a[0]) << "," << int(a[1]) << "," << int(a[2])
          << "," << int(a[3]) << " vs golden " << int(g[0]) << "," << int(g[1]) << "," << int(g[2])
          << "," << int(g[3]);
        d.first.push_back(s.str());
      }
    }
  d.mean_abs = double(sum) / double(actual.pixels.size());
  return d;
}

bool within_tolerance(const Difference& d, long pixels) {
  return d.same_size && double(d.big) <= 0.005 * double(pixels) && d.mean_abs <= 1.0;
}

// Checks `actual` against golden/NAME.png (or writes it when blessing).
void check_golden(const std::string& name, const ImageRgba8& actual) {
  const fs::path golden_path = kGoldenDir / (name + ".png");
  if (blessing()) {
    fs::create_directories(kGoldenDir);
    write_png(golden_path, actual, PngOptions{.compression_level = 9});
    std::printf("blessed %s\n", golden_path.c_str());
    return;
  }
  ASSERT_TRUE(fs::exists(golden_path))
      << golden_path << " is missing; bless it with FINGERGAIT_BLESS_IMAGES=1";
  const ImageRgba8 golden = test_support::read_png(golden_path);
  const Difference d = compare(actual, golden);
  const long pixels = long(actual.width) * actual.height;
  if (within_tolerance(d, pixels)) return;
  write_png(name + ".actual.png", actual);
  if (d.same_size) write_png(name + ".diff.png", d.diff);
  std::ostringstream msg;
  msg << name << ": differs from " << golden_path;
  if (!d.same_size) {
    msg << ": size " << actual.width << "x" << actual.height << " vs golden " << golden.width << "x"
        << golden.height;
  } else {
    msg << ": " << d.big << " of " << pixels << " pixels ("
        << 100.0 * double(d.big) / double(pixels)
        << "%, at most 0.5%) differ by more than 16 levels, mean absolute difference " << d.mean_abs
        << " (at most 1) levels";
    if (d.big > 0)
      msg << "; they lie in x " << d.x0 << " … " << d.x1 << ", y " << d.y0 << " … " << d.y1
          << "; the first:";
    for (const std::string& f : d.first) msg << "\n  " << f;
    msg << "\n(wrote " << fs::absolute(name + ".actual.png") << " and .diff.png)";
  }
  ADD_FAILURE() << msg.str();
}

struct SimRun {
  sim::Scenario scenario;
  sim::RunResult result;
};
SimRun run(const std::string& name) {
  SimRun r{record::load_scenario((kScenarioDir / (name + ".yaml")).string()), {}};
  r.result = sim::run_scenario(r.scenario);
  return r;
}

// Draws frames `which` (numbered from 1) of `count` of a run, as export_frames draws them,
// and checks each against golden/NAME_fNN.png.
void check_frames(const std::string& name, int count, const std::vector<int>& which) {
  const SimRun r = run(name);
  ASSERT_FALSE(r.result.failure) << name << ": " << r.result.failure->what();
  const std::vector<sim::TrajectoryRow>& rows = r.result.trajectory.rows;
  const std::vector<FrameState> states = frame_states(rows, count);
  const View view = fit_view(r.scenario.model, rows);
  Renderer renderer(RendererOptions{.width = kWidth, .height = kHeight});
  for (const int k : which) {
    const FrameState& s = states.at(std::size_t(k - 1));
    const ImageRgba8 image = renderer.draw(
        frame_scene(r.scenario.model, s.row,
                    FrameLabel{.frame = s.frame, .pixel_scale = kHeight / 720.0}, view));
    char tag[16];
    std::snprintf(tag, sizeof tag, "_f%02d", k);
    check_golden(name + tag, image);
  }
}

TEST(GoldenImage, ExampleAtThreeTimes) { check_frames("ellipse_rotate_120", 40, {1, 20, 40}); }

TEST(GoldenImage, SuperellipseWithFourFingers) {
  check_frames("superellipse_four_fingers", 12, {1, 6, 12});
}

// The tolerance itself: a few changed pixels and a faint change everywhere pass, the
// same frame shifted by a few pixels does not.
TEST(GoldenImage, ToleranceAcceptsNoiseAndRejectsAShift) {
  const SimRun r = run("superellipse_four_fingers");
  const std::vector<sim::TrajectoryRow>& rows = r.result.trajectory.rows;
  Renderer renderer(RendererOptions{.width = kWidth, .height = kHeight});
  const ImageRgba8 image =
      renderer.draw(frame_scene(r.scenario.model, rows.front(), FrameLabel{1, kHeight / 720.0},
                                fit_view(r.scenario.model, rows)));
  const long pixels = long(kWidth) * kHeight;

  ImageRgba8 noisy = image;
  for (std::size_t i = 0; i < noisy.pixels.size(); i += 4 * 997) noisy.pixels[i] ^= 0xff;
  for (std::size_t i = 1; i < noisy.pixels.size(); i += 7)
    noisy.pixels[i] = std::uint8_t(noisy.pixels[i] > 0 ? noisy.pixels[i] - 1 : 1);
  const Difference dn = compare(noisy, image);
  EXPECT_GT(dn.big, 0);
  EXPECT_TRUE(within_tolerance(dn, pixels)) << dn.big << " " << dn.mean_abs;

  ImageRgba8 shifted = image;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const int sx = std::max(0, x - 4);
      for (int c = 0; c < 4; ++c)
        shifted.pixels[4 * (std::size_t(y) * kWidth + std::size_t(x)) + std::size_t(c)] =
            image.at(sx, y)[std::size_t(c)];
    }
  EXPECT_FALSE(within_tolerance(compare(shifted, image), pixels));
}

// ---- --video -------------------------------------------------------------------------

struct Exit {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs the program all[0] (a path) with arguments all[1…] and PATH=path (the only variable).
Exit spawn(std::vector<std::string> all, const fs::path& path, const fs::path& tmp) {
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  // PATH alone, and the sanitizers' options of a sanitized build (with its llvmpipe thread
  // count, tests/CMakeLists.txt).
  std::vector<std::string> env{"PATH=" + path.string()};
  for (const char* name : {"LSAN_OPTIONS", "ASAN_OPTIONS", "UBSAN_OPTIONS", "LP_NUM_THREADS"})
    if (const char* v = std::getenv(name)) env.push_back(std::string(name) + "=" + v);
  std::vector<char*> envp;
  for (std::string& v : env) envp.push_back(v.data());
  envp.push_back(nullptr);
  const fs::path out = tmp / "stdout.txt", err = tmp / "stderr.txt";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  Exit e;
  if (rc != 0) return e;
  int status = 0;
  waitpid(pid, &status, 0);
  e.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  e.out = slurp(out);
  e.err = slurp(err);
  return e;
}

// Runs the built fingergait with these arguments and PATH=path.
Exit fingergait(const std::vector<std::string>& args, const fs::path& path, const fs::path& tmp) {
  std::vector<std::string> all{FINGERGAIT_EXE};
  all.insert(all.end(), args.begin(), args.end());
  return spawn(std::move(all), path, tmp);
}

// The program NAME on this process's PATH; empty when there is none.
fs::path on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("fingergait_video_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// On standard output with the other "wrote" lines: the video is an extra, and standard
// error stays the run's (one line, where the run fails).
const std::string kMissing = "--video: ffmpeg is not installed; wrote the frames only";

TEST(Video, WithoutFfmpegSaysSoAndWritesTheFrames) {
  const fs::path tmp = fresh_dir("missing");
  const fs::path empty = tmp / "empty-path";
  fs::create_directories(empty);
  const fs::path out = tmp / "run";
  const std::string scenario = (kScenarioDir / "superellipse_four_fingers.yaml").string();
  const Exit e = fingergait(
      {"run", scenario, "--out", out.string(), "--size", "160x120", "--video"}, empty, tmp);
  EXPECT_EQ(e.code, 0) << e.err;
  EXPECT_NE(e.out.find(kMissing + "\n"), std::string::npos) << e.out;
  EXPECT_EQ(e.err, "");
  EXPECT_TRUE(fs::exists(out / "frames" / "frame_0001.png"));
  EXPECT_TRUE(fs::exists(out / "contact_sheet.png"));
  EXPECT_FALSE(fs::exists(out / "motion.mp4"));
  EXPECT_FALSE(fs::exists(out / "motion.gif"));

  const Exit re = fingergait(
      {"render", out.string(), "--size", "80x60", "--frames", "3", "--video"}, empty, tmp);
  EXPECT_EQ(re.code, 0) << re.err;
  EXPECT_NE(re.out.find(kMissing + "\n"), std::string::npos) << re.out;
  EXPECT_EQ(re.err, "");
  EXPECT_FALSE(fs::exists(out / "motion.mp4"));

  // Without --video, no word about ffmpeg.
  const Exit plain =
      fingergait({"render", out.string(), "--size", "80x60", "--frames", "2"}, empty, tmp);
  EXPECT_EQ(plain.code, 0) << plain.err;
  EXPECT_EQ(plain.err.find("ffmpeg"), std::string::npos) << plain.err;
  EXPECT_EQ(plain.out.find("ffmpeg"), std::string::npos) << plain.out;
  fs::remove_all(tmp);
}

// A stand-in ffmpeg (a shell script of builtins only) that logs its arguments, refuses
// libx264 (so the mpeg4 fallback is taken) and writes its last argument.
TEST(Video, WithFfmpegWritesBothFilesThroughTemporaryNames) {
  if (!fs::exists("/bin/sh")) GTEST_SKIP() << "no /bin/sh for the stand-in ffmpeg";
  const fs::path tmp = fresh_dir("fake");
  const fs::path bin = tmp / "bin";
  fs::create_directories(bin);
  const fs::path log = tmp / "ffmpeg.log";
  {
    std::ofstream f(bin / "ffmpeg");
    f << "#!/bin/sh\n"
      << "echo \"$*\" >> '" << log.string() << "'\n"
      << "for a in \"$@\"; do last=$a; case $a in libx264) exit 1;; esac; done\n"
      << "echo video > \"$last\"\n";
  }
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const fs::path out = tmp / "run";
  const std::string scenario = (kScenarioDir / "superellipse_four_fingers.yaml").string();
  const Exit e = fingergait(
      {"run", scenario, "--out", out.string(), "--size", "160x120", "--video"}, bin, tmp);
  EXPECT_EQ(e.code, 0) << e.err;
  EXPECT_EQ(e.err.find("not installed"), std::string::npos) << e.err;
  EXPECT_EQ(slurp(out / "motion.mp4"), "video\n");
  EXPECT_EQ(slurp(out / "motion.gif"), "video\n");
  const std::string calls = slurp(log);
  // ffmpeg reads the frames in the staging directory beside --out (cli/output_dir.h).
  EXPECT_NE(calls.find("-framerate 10 -i " + (tmp / ".run.tmp-").string()), std::string::npos)
      << calls;
  EXPECT_NE(calls.find("/frames/frame_%04d.png "), std::string::npos) << calls;
  EXPECT_NE(calls.find("-c:v libx264"), std::string::npos) << calls;
  EXPECT_NE(calls.find("-c:v mpeg4"), std::string::npos) << calls;
  EXPECT_NE(calls.find("-pix_fmt yuv420p"), std::string::npos) << calls;
  EXPECT_NE(calls.find("palettegen"), std::string::npos) << calls;
  EXPECT_NE(calls.find("/.motion.mp4.tmp-"), std::string::npos) << calls;
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  EXPECT_NE(e.out.find("motion.mp4"), std::string::npos) << e.out;
  fs::remove_all(tmp);
}

// The real ffmpeg: motion.mp4 (H.264 or MPEG-4) and motion.gif hold every frame, in order,
// at the frame size: each is decoded again into PNGs with ffmpeg, counted with ffprobe, and
// compared with frames/frame_NNNN.png (lossy coding: a mean difference of a few levels).
TEST(Video, RealFfmpegEncodesEveryFrameInOrder) {
  const fs::path ffmpeg = on_path("ffmpeg"), ffprobe = on_path("ffprobe");
  if (ffmpeg.empty() || ffprobe.empty())
    GTEST_SKIP() << "ffmpeg/ffprobe not on PATH (scripts/install_deps.sh installs them)";
  const fs::path tmp = fresh_dir("real");
  const fs::path out = tmp / "run";
  const std::string scenario = (kScenarioDir / "superellipse_four_fingers.yaml").string();
  const fs::path bin = ffmpeg.parent_path();
  const Exit e = fingergait(
      {"run", scenario, "--out", out.string(), "--size", "320x240", "--video"}, bin, tmp);
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_NE(e.out.find("motion.mp4"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("motion.gif"), std::string::npos) << e.out;
  int frames = 0;
  while (fs::exists(out / "frames" /
                    ("frame_" + std::string(4 - std::to_string(frames + 1).size(), '0') +
                     std::to_string(frames + 1) + ".png")))
    ++frames;
  ASSERT_GT(frames, 1);

  for (const std::string video : {"motion.mp4", "motion.gif"}) {
    SCOPED_TRACE(video);
    const Exit probe = spawn({ffprobe.string(), "-v", "error", "-count_frames", "-select_streams",
                              "v:0", "-show_entries", "stream=width,height,nb_read_frames", "-of",
                              "csv=p=0", (out / video).string()},
                             bin, tmp);
    ASSERT_EQ(probe.code, 0) << probe.err;
    EXPECT_EQ(probe.out, "320,240," + std::to_string(frames) + "\n");

    const fs::path decoded = tmp / ("decoded_" + video);
    fs::create_directories(decoded);
    const Exit dec = spawn({ffmpeg.string(), "-nostdin", "-v", "error", "-i",
                            (out / video).string(), (decoded / "%04d.png").string()},
                           bin, tmp);
    ASSERT_EQ(dec.code, 0) << dec.err;
    for (int k = 1; k <= frames; ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "%04d.png", k);
      const ImageRgba8 got = test_support::read_png(decoded / name);
      const ImageRgba8 want =
          test_support::read_png(out / "frames" / ("frame_" + std::string(name)));
      const Difference d = compare(got, want);
      ASSERT_TRUE(d.same_size) << name;
      EXPECT_LT(d.mean_abs, 4.0) << "frame " << k;
      // A neighbouring frame is further away: the order is kept.
      if (k < frames) {
        char next[32];
        std::snprintf(next, sizeof next, "frame_%04d.png", k + 1);
        EXPECT_LT(d.mean_abs, compare(got, test_support::read_png(out / "frames" / next)).mean_abs)
            << "frame " << k;
      }
    }
  }
  fs::remove_all(tmp);
}

}  // namespace
}  // namespace fingergait::figures
