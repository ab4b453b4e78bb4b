// Uses each installed fingergait library for real and checks the answers:
//   fingergait_consumer SCENARIO OUTDIR
// core: force closure, the FC contact modes and ε of a three-finger ellipse grasp (the
// README's `fingergait fc` example); contact: the rolling rates of a disk on a disk;
// record: SCENARIO loaded; sim: run to its end; figures: the scene of the run's last state;
// render: that scene drawn and written to OUTDIR/frame.png; mjcf: the run's MuJoCo export. Prints
// one line per check; exits 1 on the first wrong result.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "fingergait/contact/contact_equations.h"
#include "fingergait/core/curve.h"
#include "fingergait/core/force_closure.h"
#include "fingergait/core/grasp_modes.h"
#include "fingergait/core/wrench.h"
#include "fingergait/figures/frame_scene.h"
#include "fingergait/mjcf/mujoco_export.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/render/png_writer.h"
#include "fingergait/render/renderer.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
  if (!ok) ++failures;
}

void check_core() {
  const auto ellipse = fingergait::parse_object_spec("ellipse:4,2.5");
  const std::vector<double> u{0.0, 3.14159, 1.5};
  const std::vector<fingergait::Wrench> w = fingergait::grasp_map(*ellipse, u, 0.3);
  check(w.size() == 6, "core: 6 edge wrenches for 3 contacts");
  check(fingergait::force_closure(w), "core: the 3-finger ellipse grasp is force-closure");
  const std::vector<fingergait::ContactMask> modes = fingergait::fc_grasp_id(w);
  check(modes.size() == 1 && modes[0] == 0b011, "core: its one FC mode is fingers {1,2}");
  const double eps = fingergait::epsilon_l1(w, ellipse->max_radius());
  check(std::abs(eps - 0.20751195121808486) < 1e-12,
        "core: epsilon = 0.2075 (" + std::to_string(eps) + ")");
  // Two fingers: at both ends of the major axis the grasp is antipodal, hence force-closure;
  // at the ends of two half-axes the line between them leaves the friction cones.
  const std::vector<double> antipodal{0.0, 3.141592653589793}, corner{0.0, 1.5707963267948966};
  check(fingergait::force_closure(fingergait::grasp_map(*ellipse, antipodal, 0.3)) &&
            !fingergait::force_closure(fingergait::grasp_map(*ellipse, corner, 0.3)),
        "core: 2-finger grasps, antipodal force-closure, u = 0, pi/2 not");
}

void check_contact() {
  // A unit disk rolling on a unit disk at relative rate 2: each arc length moves at 1.
  const fingergait::contact::ContactRates r =
      fingergait::contact::contact_rates(1.0, 1.0, 2.0, 0.0);
  check(std::abs(r.ds_o - 1.0) < 1e-15 && std::abs(r.ds_f + 1.0) < 1e-15,
        "contact: disk on disk, ds_o = 1 and ds_f = -1");
  bool threw = false;
  try {
    fingergait::contact::contact_rates(-1.0, 1.0, 1.0, 0.0);
  } catch (const fingergait::contact::ContactEquationError&) {
    threw = true;
  }
  check(threw, "contact: kappa_f + kappa_o = 0 is refused");
}

void check_sim_and_render(const std::string& scenario_path, const std::filesystem::path& out) {
  const fingergait::sim::Scenario sc = fingergait::record::load_scenario(scenario_path);
  const fingergait::sim::RunResult run = fingergait::sim::run_scenario(sc);
  const auto& rows = run.trajectory.rows;
  check(!run.failure.has_value(), "sim: " + scenario_path + " runs to its end");
  check(rows.size() > 10, "sim: " + std::to_string(rows.size()) + " trajectory rows");
  check(!rows.empty() && rows.back().fc, "sim: the final grasp is force-closure");
  check(run.trajectory.max_residual < 1e-6, "sim: constraint residual below 1e-6");
  if (rows.empty()) return;

  fingergait::render::Renderer renderer({.width = 320, .height = 240});
  const fingergait::render::Scene scene = fingergait::figures::frame_scene(
      sc.model, rows.back(), fingergait::figures::FrameLabel{.frame = 1, .pixel_scale = 1.0 / 3},
      fingergait::figures::fit_view(sc.model, rows));
  const fingergait::render::ImageRgba8 image = renderer.draw(scene);
  check(image.width == 320 && image.height == 240 && image.pixels.size() == 320u * 240u * 4u,
        "render: a 320x240 RGBA image");
  // The frame has a background and something drawn on it: at least two colours.
  bool varied = false;
  for (std::size_t i = 4; i < image.pixels.size() && !varied; i += 4)
    for (int c = 0; c < 3; ++c) varied = varied || image.pixels[i + c] != image.pixels[c];
  check(varied, "render: the frame shows the hand and the object");
  std::filesystem::create_directories(out);
  const std::filesystem::path png = out / "frame.png";
  fingergait::render::write_png(png, image);
  check(std::filesystem::is_regular_file(png) && std::filesystem::file_size(png) > 1000,
        "render: wrote " + png.string());

  const fingergait::mjcf::MujocoExport exported = fingergait::mjcf::export_mujoco(sc, rows);
  check(exported.ctrl_rows == rows.size() &&
            exported.model_xml.find("<key name=\"start\"") != std::string::npos,
        "mjcf: model.xml with its keyframe and one ctrl.csv row per trajectory row");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fingergait_consumer SCENARIO OUTDIR\n");
    return 2;
  }
  try {
    check_core();
    check_contact();
    check_sim_and_render(argv[1], argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fingergait_consumer: %s\n", e.what());
    return 1;
  }
  std::printf("%s\n", failures == 0 ? "fingergait_consumer: all checks passed"
                                    : "fingergait_consumer: some checks FAILED");
  return failures == 0 ? 0 : 1;
}
