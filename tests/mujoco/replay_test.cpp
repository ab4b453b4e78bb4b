// MuJoCo as the judge of fingergait's runs (the issue "fingergait export --mujoco"): each run
// is written to its directory, exported from it as `fingergait export DIR --mujoco OUT` does,
// loaded with mj_loadXML and replayed by exactly the protocol of mjcf/mujoco_export.h (replay.h).
// The object's pose must stay within 1° and 0.01 ρ (the curve's largest radius) of
// trajectory.csv at every phase end and at the end. A negative control, the example's model
// with friction 0.05, must lose the object.
#include "mujoco/replay.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "fingergait/core/io.h"
#include "fingergait/mjcf/mujoco_export.h"
#include "fingergait/plan/planner.h"
#include "fingergait/plan/task.h"
#include "fingergait/record/run_record.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/simulator.h"
#include "support/test_paths.h"

namespace fingergait::mujoco_test {
namespace {

constexpr double kDeg = 180.0 / M_PI;

std::filesystem::path source(const std::string& relative) {
  return std::filesystem::path(FINGERGAIT_SOURCE_DIR) / relative;
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fingergait_mujoco_test_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The run into DIR/run, exported from there into DIR/mujoco.
std::filesystem::path run_and_export(const sim::Scenario& scenario, const std::string& name) {
  const std::filesystem::path dir = scratch(name);
  const sim::RunResult run = sim::run_scenario(scenario);
  EXPECT_FALSE(run.failure) << run.failure->what();
  std::filesystem::create_directories(dir / "run");
  record::write_run_record(dir / "run", scenario, run, 0.0);
  const record::RecordedRun recorded = record::read_run_record(dir / "run");
  const mjcf::MujocoExport exported = mjcf::export_mujoco(recorded.scenario, recorded.rows);
  EXPECT_EQ(exported.unheld_rows, 0u);
  std::filesystem::create_directories(dir / "mujoco");
  mjcf::write_mujoco(dir / "mujoco", exported);
  return dir;
}

sim::Scenario planned(plan::Task task) {
  const plan::PlanResult r = plan::plan(task);
  EXPECT_TRUE(r.found) << r.stats.blocked_by;
  return r.scenario;
}

// Replays DIR/mujoco against DIR/run's rows, prints the figures and checks the bounds.
void expect_held(const std::filesystem::path& dir, const std::string& label) {
  const record::RecordedRun recorded = record::read_run_record(dir / "run");
  const Replay r = replay(dir / "mujoco", recorded.rows);
  std::printf("[mujoco] %s: %s\n", label.c_str(), describe(r).c_str());
  const double rho = recorded.scenario.model.curve->max_radius();
  ASSERT_FALSE(r.phase_ends.empty());
  for (std::size_t p = 0; p < r.phase_ends.size(); ++p) {
    SCOPED_TRACE("phase end " + std::to_string(p) + " at t " + format_double(r.phase_ends[p].t));
    EXPECT_LT(std::abs(r.phase_ends[p].dtheta) * kDeg, 1.0);
    EXPECT_LT(r.phase_ends[p].dxy, 0.01 * rho);
  }
  EXPECT_LT(std::abs(r.final.dtheta) * kDeg, 1.0);
  EXPECT_LT(r.final.dxy, 0.01 * rho);
  std::filesystem::remove_all(dir);
}

TEST(MujocoReplay, ThePapersExample) {
  const auto dir = run_and_export(
      record::load_scenario(source("scenarios/ellipse_rotate_120.yaml").string()), "example");
  expect_held(dir, "ellipse_rotate_120.yaml (5 rolls, 12 gaits)");
}

TEST(MujocoReplay, ThePapersTaskPlannedClockwise) {
  plan::Task task = plan::load_task(source("scenarios/tasks/ellipse_rotate_120.yaml").string());
  task.goal.rotation = -task.goal.rotation;
  const auto dir = run_and_export(planned(task), "clockwise");
  expect_held(dir, "the paper's task planned, -120°");
}

TEST(MujocoReplay, TheSlideScenario) {
  const auto dir = run_and_export(
      record::load_scenario(source("scenarios/ellipse_slide.yaml").string()), "slide");
  expect_held(dir, "ellipse_slide.yaml");
}

TEST(MujocoReplay, TheFourFingerFullTurn) {
  const plan::Task task =
      plan::load_task(source("scenarios/tasks/ellipse_four_fingers_360.yaml").string());
  const auto dir = run_and_export(planned(task), "four_fingers_360");
  expect_held(dir, "ellipse_four_fingers_360.yaml planned");
}

// The paper's task against gravity 9.81 on a unit mass, each finger pressing with at most 70,
// every row force-closure at μ / 1.3, the grasp the planner's: replayed with gravity on.
TEST(MujocoReplay, ThePapersTaskPlannedAgainstGravity) {
  plan::Task task = plan::load_task(source("scenarios/tasks/ellipse_rotate_120.yaml").string());
  task.scenario.initial.clear();
  task.initial_given = false;
  sim::Load gravity;
  gravity.gravity = Vec2(0.0, -9.81);
  gravity.mass = 1.0;
  task.scenario.model.loads = {gravity};
  for (sim::FingerModel& f : task.scenario.model.fingers) f.max_normal_force = 70.0;
  task.planner.mu_margin = 1.3;
  const auto dir = run_and_export(planned(task), "gravity");
  const std::string xml = [&] {
    std::ifstream in(dir / "mujoco" / "model.xml");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }();
  EXPECT_NE(xml.find("gravity=\"0 -9.81 0\""), std::string::npos);
  expect_held(dir, "the paper's task planned against gravity");
}

// The negative control: the example's export with every pair's friction 0.05 instead of 0.3
// loses the object (more than 1° off at some phase end).
TEST(MujocoReplay, TheExampleAtFriction005LosesTheObject) {
  const auto dir = run_and_export(
      record::load_scenario(source("scenarios/ellipse_rotate_120.yaml").string()), "low_friction");
  const std::filesystem::path xml_file = dir / "mujoco" / "model.xml";
  std::string xml;
  {
    std::ifstream in(xml_file);
    std::stringstream ss;
    ss << in.rdbuf();
    xml = ss.str();
  }
  int replaced = 0;
  for (std::size_t k; (k = xml.find("friction=\"0.3 0.3 ")) != std::string::npos; ++replaced)
    xml.replace(k, 18, "friction=\"0.05 0.05 ");
  ASSERT_GT(replaced, 0);
  std::ofstream(xml_file) << xml;
  const record::RecordedRun recorded = record::read_run_record(dir / "run");
  const Replay r = replay(dir / "mujoco", recorded.rows);
  std::printf("[mujoco] negative control, friction 0.05: %s\n", describe(r).c_str());
  double worst = 0.0;
  for (const PoseError& e : r.phase_ends) worst = std::max(worst, std::abs(e.dtheta) * kDeg);
  EXPECT_GT(worst, 1.0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fingergait::mujoco_test
