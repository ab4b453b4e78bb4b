// fingergait plan: find a roll-and-gait plan for a task (plan/planner.h), write it as
// DIR/plan.yaml (a scenario `fingergait run` replays) with DIR/plan.json, and, unless
// --no-run, run it into DIR exactly as `fingergait run DIR/plan.yaml --out DIR` would. No
// plan within the budget: exit 4, DIR/partial.yaml and DIR/plan.json.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "commands.h"
#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/core/output_dir.h"
#include "fingergait/plan/plan_record.h"
#include "fingergait/plan/planner.h"
#include "fingergait/plan/task.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/scenario.h"
#include "interrupt.h"
#include "progress.h"

namespace fingergait::cli {
namespace {

struct PlanOptions {
  std::string task, out;
  bool no_run = false;
  bool no_frames = false;
  bool no_view = false;
  std::string size = "960x720";
  std::string mujoco;  // --mujoco OUT
};

int run_plan(const PlanOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!opt.mujoco.empty() && opt.no_run)
    throw InputError("--mujoco exports the plan's run: it cannot go with --no-run");
  RunOutputs outputs;
  outputs.size = parse_frame_size(opt.size);  // bad --size fails before the search
  outputs.frames = !opt.no_frames;
  outputs.view = !opt.no_view;
  const plan::Task task = plan::load_task(opt.task);
  OutputDir out(opt.out, "--out");
  std::optional<OutputDir> mujoco;
  if (!opt.mujoco.empty()) {
    mujoco.emplace(opt.mujoco, "--mujoco");
    outputs.mujoco_staging = mujoco->staging().string();
    outputs.mujoco_shown = opt.mujoco;
  }
  const StopSignals signals;

  plan::PlanControl control;
  control.stop = stop_requested;
  std::optional<ProgressBar> bar;
  bar.emplace("plan");
  control.progress = [&](double share, long) { bar->update(std::min(1.0, share)); };
  const plan::PlanResult result = plan::plan(task, control);
  bar.reset();

  const std::filesystem::path dir = out.staging();
  const std::string yaml = plan::plan_yaml(opt.task, task, result);
  write_file_atomic(dir / (result.found ? "plan.yaml" : "partial.yaml"), yaml);
  write_file_atomic(dir / "plan.json", plan::plan_json(task, result));
  std::printf("%s: %s in %s, smallest ε %.4g%s, %ld simulated rows, %.3f s\n", opt.task.c_str(),
              result.found ? "planned" : "no plan", plan::stage_counts(result.stats).c_str(),
              result.stats.min_epsilon, plan::friction_words(task, result.stats).c_str(),
              result.stats.simulated_rows, result.stats.wall_s);

  if (const std::optional<std::string> cause = stop_requested()) {
    std::fprintf(stderr, "fingergait: %s during the search; %s left as it was\n", cause->c_str(),
                 opt.out.c_str());
    return kInterruptedExitCode;
  }
  if (!result.found) {
    out.commit();
    std::fprintf(stderr,
                 "fingergait: no plan found: %s: %s; the best partial plan is in "
                 "%s/partial.yaml\n",
                 plan::reached_words(task, result.stats).c_str(), result.stats.blocked_by.c_str(),
                 opt.out.c_str());
    return 4;
  }
  if (opt.no_run) {
    out.commit();
    return 0;
  }
  // The run, as `fingergait run DIR/plan.yaml --out DIR` does it: from the plan read back.
  const sim::Scenario replay = record::parse_scenario(yaml, (dir / "plan.yaml").string());
  const RunWritten written =
      run_into(replay, opt.out + "/plan.yaml", dir.string(), opt.out, outputs, t0);
  out.commit();
  if (mujoco && written.exit_code != kInterruptedExitCode) mujoco->commit();
  if (!written.line.empty()) std::fputs(written.line.c_str(), stderr);
  return written.exit_code;
}

}  // namespace

Command add_plan_command(CLI::App& app) {
  auto opt = std::make_shared<PlanOptions>();
  CLI::App* p = app.add_subcommand("plan", "Find rolls and finger gaits that reach a task's goal");
  p->add_option("task", opt->task, "Task YAML file (a scenario without phases, with a goal)")
      ->required();
  p->add_option("--out", opt->out, "Output directory")->required();
  p->add_flag("--no-run", opt->no_run, "Write plan.yaml and plan.json only");
  p->add_flag("--no-frames", opt->no_frames, "Run the plan without frames and contact sheet");
  p->add_flag("--no-view", opt->no_view, "Run the plan without view.html");
  p->add_option("--size", opt->size, "Frame size WxH (default 960x720)");
  p->add_option("--mujoco", opt->mujoco,
                "Also write the plan's run as OUT/model.xml and OUT/ctrl.csv for MuJoCo");
  return [p, opt] { return p->parsed() ? run_plan(*opt) : -1; };
}

}  // namespace fingergait::cli
