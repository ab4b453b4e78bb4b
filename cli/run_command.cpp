// fingergait run: simulate a scenario, write trajectory.csv and summary.json, and (unless
// --no-frames) the frames and the contact sheet, and (unless --no-view) view.html.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/core/output_dir.h"
#include "fingergait/figures/run_figures.h"
#include "fingergait/record/run_record.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/record/summary.h"
#include "fingergait/render/gl_context.h"
#include "fingergait/sim/scenario.h"
#include "fingergait/sim/simulator.h"
#include "interrupt.h"

namespace fingergait::cli {

// --video: DIR/motion.mp4 and motion.gif through ffmpeg, or a line saying it is missing
// (render_command.cpp).
void write_video(const std::string& dir, const std::string& shown);

namespace {

struct RunOptions {
  std::string scenario, out;
  bool no_frames = false;
  bool no_view = false;
  bool video = false;
  std::string size = "960x720";
  std::string gl;      // --gl osmesa|egl; empty: automatic
  std::string mujoco;  // --mujoco OUT
};

int run_run(const RunOptions& opt) {
  if (!opt.gl.empty()) render::set_default_gl_backend(*render::parse_gl_backend(opt.gl));  // --gl
  RunOutputs outputs;
  outputs.size = parse_frame_size(opt.size);  // bad --size fails before the run
  outputs.frames = !opt.no_frames;
  outputs.view = !opt.no_view;
  outputs.video = opt.video;
  const auto t0 = std::chrono::steady_clock::now();
  const sim::Scenario sc = record::load_scenario(opt.scenario);
  // Everything is written beside --out and moved in at the end (output_dir.h); an
  // unwritable --out is refused before the run.
  OutputDir out(opt.out, "--out");
  std::optional<OutputDir> mujoco;
  if (!opt.mujoco.empty()) {
    mujoco.emplace(opt.mujoco, "--mujoco");
    outputs.mujoco_staging = mujoco->staging().string();
    outputs.mujoco_shown = opt.mujoco;
  }
  // SIGINT or SIGTERM ends the run at its next step (interrupt.h).
  const StopSignals signals;
  const RunWritten written =
      run_into(sc, opt.scenario, out.staging().string(), opt.out, outputs, t0);
  out.commit();
  if (mujoco && written.exit_code != kInterruptedExitCode) mujoco->commit();
  if (!written.line.empty()) std::fputs(written.line.c_str(), stderr);
  return written.exit_code;
}

// One screen of summary: the run's phases, its end, its clearances and its wall time.
void print_run_screen(const sim::Scenario& sc, const sim::RunResult& result,
                      const std::string& label, double wall) {
  const sim::Trajectory& tr = result.trajectory;
  std::printf("%s: %s, mu = %s, %zu fingers\n", label.c_str(), sc.model.curve->spec().c_str(),
              format_double(sc.model.mu).c_str(), sc.model.fingers.size());
  for (std::size_t p = 0; p < tr.phases.size(); ++p) {
    const sim::PhaseRecord& ph = tr.phases[p];
    std::string end;
    for (const sim::Event& e : tr.events)
      if (e.phase == static_cast<int>(p)) end = sim::to_string(e);
    std::printf(
        "  phase %zu %s%s  t = %.4f … %.4f  %s\n", p, std::string(sim::to_string(ph.kind)).c_str(),
        ph.kind != sim::PhaseKind::roll ? (" finger " + std::to_string(ph.finger + 1)).c_str() : "",
        ph.t_start, ph.t_end, end.c_str());
  }
  std::printf("final theta %.6f rad (%.3f deg); %ld steps, %ld rhs evals, %zu rows, %zu events\n",
              result.final_state.X_WO.theta, result.final_state.X_WO.theta * 180.0 / kPi, tr.steps,
              tr.rhs_evals, tr.rows.size(), tr.events.size());
  // The clearance of rolls and slides apart from that of gaits (whose transfers may pass
  // closer than the rolls' threshold), and the translation achieved.
  double in_rolls = std::numeric_limits<double>::infinity(), in_gaits = in_rolls;
  for (const sim::TrajectoryRow& r : tr.rows) {
    double& m = r.kind == sim::PhaseKind::gait ? in_gaits : in_rolls;
    m = std::min(m, r.clearance);
  }
  const Vec2 moved = result.final_state.X_WO.p - sc.initial_pose.p;
  std::printf("final position (%.6g, %.6g), moved by (%.6g, %.6g)\n", result.final_state.X_WO.p.x(),
              result.final_state.X_WO.p.y(), moved.x(), moved.y());
  const auto clear = [](double c) { return std::isfinite(c) ? format_significant(c, 4) : "none"; };
  std::printf("largest residual %.3g, smallest clearance %.4g (rolls %s, gaits %s), wall %.3f s\n",
              tr.max_residual, tr.min_clearance, clear(in_rolls).c_str(), clear(in_gaits).c_str(),
              wall);
}

// What `run` says at the end, after the outputs: its exit code and its one line (none when
// the run succeeded and was not interrupted).
RunWritten run_written(const sim::RunResult& result, const std::string& shown) {
  RunWritten written;
  if (result.failure && result.failure->kind() == sim::FailureKind::interrupted) {
    written.line = "fingergait: " + std::string(result.failure->what()) +
                   " at t = " + format_double(result.failure->t()) + " in phase " +
                   std::to_string(result.failure->phase()) + "; the trajectory so far is in " +
                   shown + "\n";
    written.exit_code = kInterruptedExitCode;
  } else if (result.failure) {
    written.line = "fingergait: run failed at t = " + format_double(result.failure->t()) +
                   " in phase " + std::to_string(result.failure->phase()) + " (" +
                   std::string(sim::to_string(result.failure->kind())) +
                   "): " + result.failure->what() + "\n";
    written.exit_code = 3;
  } else if (const std::optional<std::string> late = stop_requested()) {
    // The signal came after the last step (while drawing): everything is written.
    written.line = "fingergait: " + *late + " after the run; all outputs are in " + shown + "\n";
    written.exit_code = kInterruptedExitCode;
  }
  return written;
}

}  // namespace

RunWritten run_into(const sim::Scenario& sc, const std::string& label, const std::string& staging,
                    const std::string& shown, const RunOutputs& outputs,
                    std::chrono::steady_clock::time_point t0) {
  sim::RunControl control;
  control.stop = stop_requested;
  // The frames' renderer set up on its own thread while the scenario runs (renderer_thread.h).
  std::optional<render::RendererThread> renderer;
  if (outputs.frames)
    renderer.emplace(render::RendererOptions{outputs.size.width, outputs.size.height, 4},
                     render::opaque_warm_up());
  const sim::RunResult result = sim::run_scenario(sc, control);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool interrupted =
      result.failure && result.failure->kind() == sim::FailureKind::interrupted;

  // trajectory.csv, summary.json and scenario.yaml (record/run_record.h).
  record::write_run_record(staging, sc, result, wall);

  // One screen of summary.
  print_run_screen(sc, result, label, wall);
  const sim::Trajectory& tr = result.trajectory;
  std::printf("wrote %s/trajectory.csv, summary.json and scenario.yaml\n", shown.c_str());
  // An interrupted run is written out without its frames: the user asked it to stop.
  const bool frames = outputs.frames && !tr.rows.empty() && !interrupted;
  if (frames) {
    figures::RunFigures figures;
    figures.count = sc.frames;
    figures.width = outputs.size.width;
    figures.height = outputs.size.height;
    figures.renderer = &*renderer;
    write_figures(sc, tr.rows, staging, shown, figures);
  }
  if (outputs.video && frames) write_video(staging, shown);
  // The page, from the files just written (and plan.json where `plan` wrote it), so that it is
  // byte for byte what `fingergait view` writes; not of an interrupted run.
  if (outputs.view && !tr.rows.empty() && !interrupted)
    write_view_page(staging, (std::filesystem::path(staging) / "view.html").string(),
                    (std::filesystem::path(shown) / "view.html").string());
  // The MuJoCo export of what ran (a failed run's rows too), not of an interrupted one.
  if (!outputs.mujoco_staging.empty() && !tr.rows.empty() && !interrupted)
    write_mujoco_export(sc, tr.rows, outputs.mujoco_staging, outputs.mujoco_shown);

  return run_written(result, shown);
}

Command add_run_command(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* r = app.add_subcommand("run", "Simulate a scenario (rolling phases and finger gaits)");
  r->add_option("scenario", opt->scenario, "Scenario YAML file")->required();
  r->add_option("--out", opt->out, "Output directory")->required();
  r->add_flag("--no-frames", opt->no_frames, "Do not render the frames and the contact sheet");
  r->add_flag("--no-view", opt->no_view, "Do not write view.html (the page that plays the run)");
  r->add_option("--size", opt->size, "Frame size WxH (default 960x720)");
  r->add_flag("--video", opt->video, "Also write motion.mp4 and motion.gif through ffmpeg");
  r->add_option("--mujoco", opt->mujoco,
                "Also write OUT/model.xml and OUT/ctrl.csv for MuJoCo (as fingergait export)");
  r->add_option("--gl", opt->gl, "OpenGL backend: osmesa (default) or egl (surfaceless)")
      ->check(CLI::IsMember({"osmesa", "egl"}));
  return [r, opt] { return r->parsed() ? run_run(*opt) : -1; };
}

}  // namespace fingergait::cli
