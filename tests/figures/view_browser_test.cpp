// view.html in a real browser: Debian's Chromium, headless (scripts/install_deps.sh installs
// it; without it this test fails). `fingergait run` writes the page of the 120° example and of
// the slide example; Chromium opens each at `#t=T&frame` (the scene alone, at the window's
// size) for five instants — the middle row of a roll, of a gait of each finger, of the slide
// — and the screenshot is compared with the frame the renderer draws of that row
// (frame_scene): the masks of the object's fill, of the fingers' bodies and of their tips
// (the bodies' colours within the tip circles), by colour, sampled to one size, agree with an
// intersection over union ≥ 0.9. Two more screenshots of the whole page, at two instants,
// differ. A copy of the page with a driving script appended (one more launch, --dump-dom)
// steps it with the arrow keys, plays it for 1.5 s of virtual time and sets #t=5.5, and the
// readout follows. In every launch the page logs nothing on the console (Chromium's
// --enable-logging=stderr prints each console message as a ":CONSOLE" line) and makes no
// network request: Chromium's net log (--log-net-log) holds no URL request that a document
// started (its "initiator" is an origin; Chromium's own background requests have "not an
// origin"), with the proxy pointing nowhere; and the page's text has no URL nor any attribute
// or call that loads one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fingergait/figures/frame_scene.h"
#include "fingergait/figures/view_page.h"
#include "fingergait/record/run_record.h"
#include "fingergait/render/renderer.h"
#include "fingergait/sim/hand.h"
#include "support/read_png.h"
#include "support/subprocess.h"
#include "support/test_paths.h"

namespace fingergait::figures {
namespace {

namespace fs = std::filesystem;
using render::ImageRgba8;
using test_support::run_process;

// The frame's size and the screenshot's: different, so that both are sampled to kCommon.
constexpr int kFrameW = 960, kFrameH = 720;
constexpr int kShotW = 800, kShotH = 600;
constexpr int kCommonW = 400, kCommonH = 300;

// Chromium on PATH, or empty.
std::string find_chromium() {
  const char* path = std::getenv("PATH");
  std::string rest = path != nullptr ? path : "";
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    const fs::path dir = rest.substr(0, colon);
    for (const char* name : {"chromium", "chromium-browser"}) {
      std::error_code ec;
      if (fs::is_regular_file(dir / name, ec)) return (dir / name).string();
    }
    if (colon == std::string::npos) break;
    rest = rest.substr(colon + 1);
  }
  return "";
}

// A launch: a screenshot into `png`, or with `png` empty the page's DOM after 5 s of
// virtual time (--dump-dom, its standard output).
struct Shot {
  std::string url;
  fs::path png;
  int width, height;
};

// Screenshots of `shots`, two Chromium processes at a time, each with its own profile, net
// log and log; checks each launch's log and net log. Returns each launch's standard output.
std::vector<std::string> take_screenshots(const std::string& chromium,
                                          const std::vector<Shot>& shots, const fs::path& scratch) {
  std::vector<std::string> outs;
  for (std::size_t first = 0; first < shots.size(); first += 2) {
    std::vector<test_support::StartedProcess> started;
    std::vector<fs::path> netlogs;
    for (std::size_t k = first; k < std::min(first + 2, shots.size()); ++k) {
      const Shot& s = shots[k];
      // A directory of its own: its standard output and error files (subprocess.h) too.
      const fs::path launch = scratch / ("launch_" + std::to_string(k));
      fs::create_directories(launch);
      const fs::path netlog = launch / "netlog.json";
      netlogs.push_back(netlog);
      std::vector<std::string> args{
          "--headless",
          "--no-sandbox",
          "--disable-gpu",
          "--hide-scrollbars",
          "--user-data-dir=" + (launch / "profile").string(),
          "--no-first-run",
          "--disable-background-networking",
          "--disable-component-update",
          "--disable-sync",
          "--disable-extensions",
          "--proxy-server=127.0.0.1:9",
          "--enable-logging=stderr",
          "--v=0",
          "--log-net-log=" + netlog.string(),
          "--window-size=" + std::to_string(s.width) + "," + std::to_string(s.height)};
      if (s.png.empty()) {
        args.insert(args.end(), {"--virtual-time-budget=5000", "--dump-dom"});
      } else {
        args.push_back("--screenshot=" + s.png.string());
      }
      args.push_back(s.url);
      started.push_back(test_support::start_process(chromium, args, launch));
    }
    for (std::size_t i = 0; i < started.size(); ++i) {
      const test_support::ProcessResult r = test_support::finish_process(started[i], 60.0);
      const Shot& s = shots[first + i];
      EXPECT_EQ(r.exit_code, 0) << s.url << "\n" << r.err;
      outs.push_back(r.out);
      // Every console message of the page, an error or not, is a failure.
      std::size_t at = 0;
      while ((at = r.err.find(":CONSOLE", at)) != std::string::npos) {
        const std::size_t end = r.err.find('\n', at);
        ADD_FAILURE() << s.url << " logged on the console: " << r.err.substr(at, end - at);
        at = end;
      }
      // No URL request started by a document.
      const std::string text = test_support::read_file(netlogs[i]);
      const nlohmann::json log = nlohmann::json::parse(text, nullptr, false);
      if (text.empty() || log.is_discarded()) {
        ADD_FAILURE() << netlogs[i] << " is empty or not JSON";
        continue;
      }
      const int start_job = log["constants"]["logEventTypes"]["URL_REQUEST_START_JOB"].get<int>();
      int requests = 0;
      for (const nlohmann::json& e : log["events"]) {
        if (e.value("type", -1) != start_job || !e.contains("params")) continue;
        ++requests;
        const nlohmann::json& p = e["params"];
        const std::string initiator = p.value("initiator", "not an origin");
        EXPECT_EQ(initiator, "not an origin")
            << s.url << " requested " << p.value("url", std::string("?"));
      }
      EXPECT_GE(log["events"].size(), 1u) << netlogs[i] << ": an empty net log";
      (void)requests;
    }
  }
  return outs;
}

bool near(const std::uint8_t* px, const render::Color& c, int tol) {
  const auto level = [](float v) { return static_cast<int>(std::lround(255.0f * v)); };
  return std::abs(px[0] - level(c.r)) <= tol && std::abs(px[1] - level(c.g)) <= tol &&
         std::abs(px[2] - level(c.b)) <= tol;
}

// The three masks of an image at its own size: 0 object fill, 1 a finger's body (idle,
// active or sliding), 2 a body pixel within a tip circle (the tip centres and radii mapped
// as the renderer maps them for this image's size); then scaled to kCommonW x kCommonH, a
// pixel in a mask when at least half of the image's pixels whose centres it covers are.
std::array<std::vector<bool>, 3> masks(const ImageRgba8& image, const std::vector<Vec2>& tips_W,
                                       const std::vector<double>& radii, const render::View& view) {
  const render::PixelMap map = render::pixel_map(view, image.width, image.height);
  std::array<std::vector<int>, 3> count;
  std::vector<int> total(static_cast<std::size_t>(kCommonW) * kCommonH, 0);
  for (auto& v : count) v.assign(total.size(), 0);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* px = &image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 4];
      const int cx = std::min(kCommonW - 1, (2 * x + 1) * kCommonW / (2 * image.width));
      const int cy = std::min(kCommonH - 1, (2 * y + 1) * kCommonH / (2 * image.height));
      const std::size_t k = static_cast<std::size_t>(cy) * kCommonW + cx;
      ++total[k];
      count[0][k] += near(px, kObjectFill, 10);
      const bool body =
          near(px, kFingerIdle, 10) || near(px, kFingerActive, 10) || near(px, kFingerSliding, 10);
      count[1][k] += body;
      if (body) {
        const Vec2 w = map.to_world(Vec2(x + 0.5, y + 0.5));
        for (std::size_t t = 0; t < tips_W.size(); ++t)
          if ((w - tips_W[t]).norm() <= radii[t]) {
            ++count[2][k];
            break;
          }
      }
    }
  std::array<std::vector<bool>, 3> m;
  for (int c = 0; c < 3; ++c) {
    m[static_cast<std::size_t>(c)].resize(total.size());
    for (std::size_t k = 0; k < total.size(); ++k)
      m[static_cast<std::size_t>(c)][k] =
          2 * count[static_cast<std::size_t>(c)][k] >= total[k] && total[k] > 0;
  }
  return m;
}

double iou(const std::vector<bool>& a, const std::vector<bool>& b) {
  long both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    both += a[i] && b[i];
    either += a[i] || b[i];
  }
  return either == 0 ? 1.0 : static_cast<double>(both) / either;
}

// The middle row of the first phase of `kind` (and finger, for a gait) whose time no other
// row shares, so that #t= names it alone.
std::size_t middle_row(const record::RecordedRun& run, sim::PhaseKind kind, int finger) {
  for (std::size_t p = 0; p < run.scenario.phases.size(); ++p) {
    const sim::Phase& phase = run.scenario.phases[p];
    if (sim::kind_of(phase) != kind) continue;
    if (kind == sim::PhaseKind::gait && std::get<sim::GaitPhase>(phase).finger != finger) continue;
    std::vector<std::size_t> in;
    for (std::size_t r = 0; r < run.rows.size(); ++r)
      if (run.rows[r].phase == static_cast<int>(p)) in.push_back(r);
    if (in.size() < 3) continue;
    for (std::size_t k = in.size() / 2; k + 1 < in.size(); ++k) {
      const std::size_t r = in[k];
      if (run.rows[r - 1].t < run.rows[r].t && run.rows[r].t < run.rows[r + 1].t) return r;
    }
  }
  ADD_FAILURE() << "no " << sim::to_string(kind) << " phase of finger " << finger + 1;
  return 0;
}

struct Instant {
  const record::RecordedRun* run;
  fs::path page;
  std::size_t row;
  std::string what;
};

TEST(ViewBrowser, ThePageDrawsWhatTheFramesDrawAndLoadsNothing) {
  const std::string chromium = find_chromium();
  ASSERT_FALSE(chromium.empty())
      << "chromium is not on PATH: scripts/install_deps.sh installs it (apt-get install "
         "chromium); this test needs a real browser";
  const fs::path scratch = test_support::scratch_directory("view_browser");
  const fs::path src(FINGERGAIT_SOURCE_DIR);
  std::vector<record::RecordedRun> runs;
  std::vector<fs::path> pages;
  for (const char* name : {"ellipse_rotate_120", "ellipse_slide"}) {
    const fs::path out = scratch / name;
    const auto r = run_process(FINGERGAIT_EXE,
                               {"run", (src / "scenarios" / (std::string(name) + ".yaml")).string(),
                                "--out", out.string(), "--no-frames"},
                               scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_TRUE(fs::is_regular_file(out / "view.html")) << r.out;
    runs.push_back(record::read_run_record(out));
    pages.push_back(out / "view.html");
    // The page loads nothing: no URL, no attribute or call that would fetch one.
    const std::string html = test_support::read_file(out / "view.html");
    EXPECT_LE(html.size(), 2'000'000u) << name;
    for (const char* word : {"://", "src=", "href=", "url(", "@import", "fetch(", "XMLHttpRequest",
                             "WebSocket", "EventSource", "sendBeacon", "import(", "Worker(",
                             "<link", "<iframe", "<img", "<object", "<embed"})
      EXPECT_EQ(html.find(word), std::string::npos) << name << "'s page holds '" << word << "'";
  }

  // Five instants: a roll, a gait of each finger, a slide.
  std::vector<Instant> instants;
  instants.push_back({&runs[0], pages[0], middle_row(runs[0], sim::PhaseKind::roll, -1), "roll"});
  for (int f = 0; f < 3; ++f)
    instants.push_back({&runs[0], pages[0], middle_row(runs[0], sim::PhaseKind::gait, f),
                        "gait of finger " + std::to_string(f + 1)});
  instants.push_back({&runs[1], pages[1], middle_row(runs[1], sim::PhaseKind::slide, -1), "slide"});

  std::vector<Shot> shots;
  char t[64];
  for (std::size_t k = 0; k < instants.size(); ++k) {
    std::snprintf(t, sizeof t, "%.17g", instants[k].run->rows[instants[k].row].t);
    shots.push_back({"file://" + instants[k].page.string() + "#t=" + t + "&frame",
                     scratch / ("frame_" + std::to_string(k) + ".png"), kShotW, kShotH});
  }
  // The whole page at two instants.
  shots.push_back({"file://" + pages[0].string() + "#t=1", scratch / "page_a.png", 1280, 1000});
  shots.push_back(
      {"file://" + pages[0].string() + "#row=2000", scratch / "page_b.png", 1280, 1000});
  // Its controls, driven by a script appended to a copy of the page: → → ← from row 10, play
  // for 1.5 s of virtual time at speed 1, pause, then #t=5.5; the readout's first line after
  // each, written into the DOM that --dump-dom prints.
  std::string driven = test_support::read_file(pages[0]);
  const std::size_t body = driven.rfind("</body>");
  ASSERT_NE(body, std::string::npos);
  driven.insert(body, R"(<script>
window.addEventListener("load", function () {
  const key = function (k) { document.dispatchEvent(new KeyboardEvent("keydown", { key: k })); };
  const line = function () { return document.getElementById("readout").textContent.split("\n")[0]; };
  key("ArrowRight"); key("ArrowRight"); key("ArrowLeft");
  const stepped = line();
  key(" ");
  setTimeout(function () {
    key(" ");
    const played = line();
    location.hash = "#t=5.5";
    setTimeout(function () {
      document.body.setAttribute("data-driven", stepped + "|" + played + "|" + line());
    }, 100);
  }, 1500);
});
</script>)");
  const fs::path driven_page = pages[0].parent_path() / "driven.html";
  {
    std::ofstream f(driven_page, std::ios::binary);
    f << driven;
  }
  shots.push_back({"file://" + driven_page.string() + "#row=10", "", 1280, 1000});
  const std::vector<std::string> outs = take_screenshots(chromium, shots, scratch);
  ASSERT_EQ(outs.size(), shots.size());
  {
    const std::string& dom = outs.back();
    const std::string attr = "data-driven=\"";
    const std::size_t at = dom.find(attr);
    ASSERT_NE(at, std::string::npos) << "the driven page did not finish: " << dom.substr(0, 300);
    const std::size_t from0 = at + attr.size();
    const std::string result = dom.substr(from0, dom.find('"', from0) - from0);
    std::vector<std::string> parts;
    std::size_t from = 0;
    for (std::size_t bar = result.find('|'); bar != std::string::npos;
         bar = result.find('|', from)) {
      parts.push_back(result.substr(from, bar - from));
      from = bar + 1;
    }
    parts.push_back(result.substr(from));
    ASSERT_EQ(parts.size(), 3u) << result;
    std::printf("driven: %s\n", result.c_str());
    const auto row_of = [](const std::string& l) {
      const std::size_t r = l.find("row ");
      return r == std::string::npos ? -1 : std::atoi(l.c_str() + r + 4);
    };
    const auto t_of = [](const std::string& l) { return std::atof(l.c_str() + 1); };
    EXPECT_EQ(row_of(parts[0]), 11) << parts[0];  // 10, → 11, → 12, ← 11
    // Played for 1.5 s of the run's time (within what a timer's ticks allow).
    EXPECT_GT(t_of(parts[1]), t_of(parts[0]) + 1.0) << parts[1];
    EXPECT_LT(t_of(parts[1]), t_of(parts[0]) + 2.0) << parts[1];
    const int at55 = row_of(parts[2]);
    ASSERT_GT(at55, 0) << parts[2];
    EXPECT_LE(runs[0].rows[static_cast<std::size_t>(at55)].t, 5.5);
    EXPECT_GT(runs[0].rows[static_cast<std::size_t>(at55) + 1].t, 5.5);
  }

  render::Renderer renderer(render::RendererOptions{.width = kFrameW, .height = kFrameH});
  std::vector<ImageRgba8> shot_images;
  for (std::size_t k = 0; k < instants.size(); ++k) {
    const Instant& in = instants[k];
    const sim::Model& model = in.run->scenario.model;
    const sim::TrajectoryRow& row = in.run->rows[in.row];
    const render::View view = fit_view(model, in.run->rows);
    const ImageRgba8 frame = renderer.draw(
        frame_scene(model, row, FrameLabel{}, view, row_slide(row, in.run->scenario.phases)));
    const ImageRgba8 shot = test_support::read_png(shots[k].png);
    ASSERT_EQ(shot.width, kShotW) << shots[k].url;
    ASSERT_EQ(shot.height, kShotH) << shots[k].url;
    std::vector<Vec2> tips;
    std::vector<double> radii;
    for (std::size_t i = 0; i < model.fingers.size(); ++i) {
      tips.push_back(sim::forward_kinematics(model.fingers[i], row.q[i]).tip_centre());
      radii.push_back(model.fingers[i].tip_radius);
    }
    const auto a = masks(frame, tips, radii, view);
    const auto b = masks(shot, tips, radii, view);
    const char* names[] = {"object", "fingers", "tips"};
    for (int m = 0; m < 3; ++m) {
      const long count = std::count(a[m].begin(), a[m].end(), true);
      EXPECT_GT(count, 50) << in.what << ": the frame's " << names[m] << " mask is nearly empty";
      const double v = iou(a[m], b[m]);
      std::printf("%s: %s IoU %.4f (%ld pixels)\n", in.what.c_str(), names[m], v, count);
      EXPECT_GE(v, 0.9) << in.what << " (row " << in.row << ", " << shots[k].url << "): the "
                        << names[m] << " masks' intersection over union is " << v;
    }
    shot_images.push_back(shot);
  }
  // Another #t=, another picture: every pair of the five, and the two whole pages.
  const auto differing = [](const ImageRgba8& x, const ImageRgba8& y) {
    long n = 0;
    for (std::size_t i = 0; i < std::min(x.pixels.size(), y.pixels.size()); i += 4)
      n += x.pixels[i] != y.pixels[i] || x.pixels[i + 1] != y.pixels[i + 1] ||
           x.pixels[i + 2] != y.pixels[i + 2];
    return n;
  };
  for (std::size_t i = 0; i < shot_images.size(); ++i)
    for (std::size_t j = i + 1; j < shot_images.size(); ++j)
      EXPECT_GT(differing(shot_images[i], shot_images[j]), 500) << i << " and " << j;
  const ImageRgba8 page_a = test_support::read_png(scratch / "page_a.png");
  const ImageRgba8 page_b = test_support::read_png(scratch / "page_b.png");
  ASSERT_EQ(page_a.width, 1280);
  EXPECT_GT(differing(page_a, page_b), 2000);
}

}  // namespace
}  // namespace fingergait::figures
