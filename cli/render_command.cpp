// fingergait render: draw the frames, the contact sheet and the C-space figure of an existing
// run again, from RUNDIR/scenario.yaml (the model and the phases) and RUNDIR/trajectory.csv,
// without simulating; --only picks among them. Also the frame export that `fingergait run` shares
// (commands.h).
#include <fcntl.h>
#include <malloc.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "commands.h"
#include "fingergait/core/curve.h"
#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/core/output_dir.h"
#include "fingergait/figures/frames.h"
#include "fingergait/figures/run_figures.h"
#include "fingergait/record/compare.h"
#include "fingergait/record/run_record.h"
#include "fingergait/render/gl_context.h"
#include "fingergait/render/png_writer.h"
#include "fingergait/sim/model.h"
#include "fingergait/sim/scenario.h"
#include "interrupt.h"
#include "progress.h"

namespace fingergait::cli {

FrameSize parse_frame_size(const std::string& text) {
  const auto bad = [&] {
    return InputError(
        "--size: expected WxH with 1 <= W, H <= " + std::to_string(figures::kMaxFrameSide) +
        " (e.g. 960x720), got '" + text + "'");
  };
  const std::size_t x = text.find('x');
  if (x == std::string::npos) throw bad();
  const auto side = [&](std::string_view s) {
    int v = 0;
    if (s.empty() || s.front() < '0' || s.front() > '9') throw bad();
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || v < 1 || v > figures::kMaxFrameSide)
      throw bad();
    return v;
  };
  const std::string_view all(text);
  return FrameSize{side(all.substr(0, x)), side(all.substr(x + 1))};
}

void write_figures(const sim::Scenario& scenario, const std::vector<sim::TrajectoryRow>& rows,
                   const std::string& dir, const std::string& shown,
                   const figures::RunFigures& figures) {
  std::optional<ProgressBar> bar;
  if (figures.frames || figures.sheet) bar.emplace("frames");
  figures::RunFiguresWritten result;
  try {
    result =
        figures::write_run_figures(scenario, rows, dir, figures, [&](double f) { bar->update(f); });
  } catch (const render::PngError& e) {
    throw InputError(e.what());
  }
  bar.reset();
  const auto dims = [](int w, int h) { return std::to_string(w) + "x" + std::to_string(h); };
  if (figures.frames || figures.sheet) {
    char last[32];
    std::snprintf(last, sizeof last, "frame_%04d.png", figures.count);
    const figures::ExportResult& ex = result.exported;
    std::string what;
    if (figures.frames)
      what = ex.frames == 1 ? "1 frame " + shown + "/frames/frame_0001.png"
                            : std::to_string(ex.frames) + " frames " + shown +
                                  "/frames/frame_0001.png … " + last;
    if (figures.frames) what += " (" + dims(figures.width, figures.height) + ")";
    if (figures.sheet)
      what += (figures.frames ? " and " : shown + "/") + "contact_sheet.png (" +
              dims(ex.sheet_width, ex.sheet_height) + ")";
    std::printf("wrote %s in %.3f s, %d thread%s\n", what.c_str(), result.export_wall_s, ex.threads,
                ex.threads == 1 ? "" : "s");
  }
  if (result.cspace)
    std::printf("wrote %s (Fig. 7: the contacts in C3, %zu gait jumps) in %.3f s\n",
                (std::filesystem::path(shown) / "cspace.png").c_str(), result.gait_jumps,
                result.cspace_wall_s);
}

// --video (run and render): DIR/motion.mp4 and DIR/motion.gif from DIR/frames through
// ffmpeg, 10 frames a second. ffmpeg is looked up on PATH and run without a shell
// (posix_spawnp with an argv); each file is written under a temporary name and renamed.
// mp4: libx264, else mpeg4, yuv420p (sides rounded down to even); gif: palettegen and
// paletteuse. The video is an extra: the command's outcome does not depend on it, so what
// kept it from being written (no ffmpeg, ffmpeg's own last message) is a line on standard
// output beside the other "wrote" lines, and standard error stays the run's.
// Declared where it is used (run_command.cpp) and defined here, next to write_figures.
namespace {

bool ffmpeg_on_path() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string_view rest(path);
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string_view entry = rest.substr(0, colon);
    const std::filesystem::path file =
        std::filesystem::path(entry.empty() ? "." : std::string(entry)) / "ffmpeg";
    std::error_code ec;
    if (std::filesystem::is_regular_file(file, ec) && ::access(file.c_str(), X_OK) == 0)
      return true;
    if (colon == std::string_view::npos) return false;
    rest.remove_prefix(colon + 1);
  }
}

// Runs ffmpeg with these arguments (after "ffmpeg"), standard input and output on
// /dev/null and its messages into `messages`; true when it exits 0.
bool run_ffmpeg(const std::vector<std::string>& args, const std::filesystem::path& messages) {
  std::vector<std::string> all{"ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error", "-y"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, messages.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0600);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return false;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return false;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// The last line of ffmpeg's messages, its control characters escaped ("" when none).
std::string last_message(const std::filesystem::path& messages) {
  std::string text;
  if (read_bounded(messages, 1 << 16, text) != ReadStatus::ok) return "";
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return escape_control(text.substr(text.rfind('\n') + 1), false);
}

// A path as ffmpeg's image-sequence input reads it: '%' starts its frame-number pattern.
std::string sequence_pattern(const std::filesystem::path& dir, const std::string& name) {
  std::string out;
  for (const char c : dir.string()) out += c == '%' ? std::string("%%") : std::string(1, c);
  return out + "/" + name;
}

}  // namespace

void write_video(const std::string& dir, const std::string& shown) {
  if (!ffmpeg_on_path()) {
    std::printf("--video: ffmpeg is not installed; wrote the frames only\n");
    return;
  }
  const std::filesystem::path d(dir);
  const std::string input = sequence_pattern(d / "frames", "frame_%04d.png");
  const std::string tag = std::to_string(::getpid());
  const std::filesystem::path messages = d / (".ffmpeg.log.tmp-" + tag);
  std::vector<std::string> failed;
  std::string why;
  const auto make = [&](const std::string& name,
                        const std::vector<std::vector<std::string>>& tries) {
    const std::filesystem::path tmp = d / ("." + name + ".tmp-" + tag);
    for (const std::vector<std::string>& extra : tries) {
      std::vector<std::string> args{"-framerate", "10", "-i", input};
      args.insert(args.end(), extra.begin(), extra.end());
      args.push_back(tmp.string());
      if (run_ffmpeg(args, messages)) {
        std::error_code ec;
        std::filesystem::rename(tmp, d / name, ec);
        if (!ec) return true;
      }
      if (const std::string last = last_message(messages); !last.empty()) why = last;
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
    }
    failed.push_back((std::filesystem::path(shown) / name).string());
    return false;
  };
  const std::vector<std::string> even{
      "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-pix_fmt", "yuv420p", "-f", "mp4"};
  std::vector<std::string> x264{"-c:v", "libx264"}, mpeg4{"-c:v", "mpeg4", "-q:v", "3"};
  x264.insert(x264.end(), even.begin(), even.end());
  mpeg4.insert(mpeg4.end(), even.begin(), even.end());
  const bool mp4 = make("motion.mp4", {x264, mpeg4});
  const std::vector<std::string> palette{
      "-filter_complex", "[0:v]split[a][b];[a]palettegen[p];[b][p]paletteuse", "-f", "gif"};
  const std::vector<std::string> plain{"-f", "gif"};
  const bool gif = make("motion.gif", {palette, plain});
  std::error_code ignored;
  std::filesystem::remove(messages, ignored);
  if (mp4 || gif)
    std::printf("wrote%s%s through ffmpeg\n", mp4 ? (" " + shown + "/motion.mp4").c_str() : "",
                gif ? (" " + shown + "/motion.gif").c_str() : "");
  if (!failed.empty())
    std::printf("--video: ffmpeg could not write %s%s%s%s\n", failed[0].c_str(),
                failed.size() > 1 ? (" nor " + failed[1]).c_str() : "", why.empty() ? "" : ": ",
                why.c_str());
}

namespace {

// llvmpipe zero-fills the buffers of a context (960x720 at 4x MSAA: 14 MB) and this machine's
// page faults cost 5-10 us each, 20-40 ms on the drawing thread before the first frame at
// 4 KB pages. Transparent huge pages are only for memory that asks (madvise mode, Debian's
// default), and glibc asks only when GLIBC_TUNABLES says so at start-up. So `bytes` of the heap
// are claimed once, marked MADV_HUGEPAGE and freed back to malloc, with blocks of up to 32 MB
// served from the heap and the heap not trimmed: the context's buffers, made on this thread,
// come from that memory (2 MB faults). Only the calling thread's allocations use the main
// heap (other threads have arenas of their own), so `render` draws on its calling thread.
// Nothing depends on it: without huge pages, or with the memory elsewhere, the same happens
// in 4 KB pages.
void huge_heap(std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  void* p = std::malloc(bytes);
  if (p == nullptr) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  std::free(p);
}

struct RenderOptions {
  std::string rundir;
  std::string size = "960x720";
  std::optional<int> frames;
  bool video = false;
  std::string gl;                 // --gl osmesa|egl; empty: automatic
  std::vector<std::string> only;  // --only frames|sheet|cspace (repeatable); empty: all
};

int run_render(const RenderOptions& opt) {
  if (!opt.gl.empty()) render::set_default_gl_backend(*render::parse_gl_backend(opt.gl));  // --gl
  const FrameSize size = parse_frame_size(opt.size);
  if (opt.frames && (*opt.frames < 1 || *opt.frames > 10000))
    throw InputError("--frames: expected 1 … 10000, got " + std::to_string(*opt.frames));
  const std::filesystem::path dir(opt.rundir);
  if (!std::filesystem::is_directory(dir))
    throw InputError("RUNDIR '" + opt.rundir + "' is not a directory");

  // What to draw: --only's figures, else all three.
  const auto wanted = [&](const char* what) {
    return opt.only.empty() || std::find(opt.only.begin(), opt.only.end(), what) != opt.only.end();
  };
  figures::RunFigures figures;
  figures.width = size.width;
  figures.height = size.height;
  figures.frames = wanted("frames");
  figures.sheet = wanted("sheet");
  figures.cspace = wanted("cspace");
  if (opt.video && !figures.frames) throw InputError("--video needs the frames: add --only frames");

  // llvmpipe loads on another thread while the run is read: the renderer's first context
  // finds it loaded (or waits for it), 0.03 s of the load hidden.
  if (figures.frames || figures.sheet || figures.cspace) huge_heap(std::size_t{30} << 20);
  std::optional<std::jthread> preload;
  if (figures.frames || figures.sheet || figures.cspace)
    preload.emplace([] { render::preload_gl(); });

  // The model and phases from scenario.yaml (the resolved scenario the run wrote), the rows from
  // trajectory.csv; the two must agree (run_figures.h).
  const record::RecordedRun recorded = record::read_run_record(dir);
  figures.count = opt.frames.value_or(recorded.scenario.frames);

  // Drawn beside RUNDIR and moved in at the end (output_dir.h): an interrupted or failed
  // render leaves the run's old frames as they were.
  OutputDir out(dir, "RUNDIR");
  const std::string staging = out.staging().string();
  const StopSignals signals;  // a signal abandons the redraw (interrupt.h)
  write_figures(recorded.scenario, recorded.rows, staging, opt.rundir, figures);
  if (opt.video && figures.frames) write_video(staging, opt.rundir);
  if (abandoned_on_signal(opt.rundir)) return kInterruptedExitCode;
  out.commit();
  return 0;
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto opt = std::make_shared<RenderOptions>();
  CLI::App* r = app.add_subcommand("render",
                                   "Draw the frames, contact sheet and C-space figure of a run "
                                   "again from RUNDIR/scenario.yaml and trajectory.csv");
  r->add_option("rundir", opt->rundir, "Directory of a run (fingergait run --out)")->required();
  r->add_option("--size", opt->size, "Frame size WxH (default 960x720)");
  r->add_option("--frames", opt->frames, "Number of frames (default: the run's, else 40)");
  r->add_flag("--video", opt->video, "Also write motion.mp4 and motion.gif through ffmpeg");
  r->add_option("--only", opt->only,
                "Draw only this figure: frames, sheet or cspace (repeatable; default: all)")
      ->check(CLI::IsMember({"frames", "sheet", "cspace"}));
  r->add_option("--gl", opt->gl, "OpenGL backend: osmesa (default) or egl (surfaceless)")
      ->check(CLI::IsMember({"osmesa", "egl"}));
  return [r, opt] { return r->parsed() ? run_render(*opt) : -1; };
}

}  // namespace fingergait::cli
