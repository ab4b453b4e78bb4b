#include "fingergait/mjcf/mujoco_export.h"

#include <algorithm>
#include <cmath>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/sim/interference.h"
#include "fingergait/sim/load.h"
#include "grip_targets.h"
#include "model_xml.h"

namespace fingergait::mjcf {
namespace {

void check_settings(const MujocoSettings& s) {
  const auto positive = [](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0.0))
      throw InputError(std::string("MuJoCo export: ") + name +
                       " must be positive and finite, got " + format_double(v));
  };
  positive(s.timestep, "timestep");
  positive(s.impratio, "impratio");
  positive(s.solref_time, "solref_time");
  positive(s.mesh_tolerance, "mesh_tolerance");
  positive(s.kp, "kp");
  positive(s.armature, "armature");
  positive(s.link_mass, "link_mass");
  if (!(std::isfinite(s.grip) && s.grip >= 0.0) || !(std::isfinite(s.damping) && s.damping >= 0.0))
    throw InputError("MuJoCo export: grip and damping must be finite and >= 0");
}

std::string ctrl_csv_text(const internal::CtrlTable& table, int fingers) {
  std::string out = "t";
  for (int i = 1; i <= fingers; ++i)
    for (int j = 1; j <= 3; ++j) out += ",finger" + std::to_string(i) + "_q" + std::to_string(j);
  out += '\n';
  for (std::size_t r = 0; r < table.t.size(); ++r) {
    out += format_double(table.t[r]);
    for (const double c : table.ctrl[r]) out += ',' + format_double(c);
    out += '\n';
  }
  return out;
}

}  // namespace

MujocoExport export_mujoco(const sim::Scenario& scenario,
                           const std::vector<sim::TrajectoryRow>& rows,
                           const MujocoSettings& settings) {
  const sim::Model& model = scenario.model;
  check_settings(settings);
  const std::size_t n = model.fingers.size();
  if (rows.empty())
    throw InputError(scenario.source + ": a run without rows has nothing to export");
  for (const sim::TrajectoryRow& row : rows)
    if (row.q.size() != n || row.contacts.size() != n || row.slip.size() != n)
      throw InputError(scenario.source + ": the trajectory's rows do not match its " +
                       std::to_string(n) + "-finger hand");

  // The object's polygon: the circumscribed one of the interference checks, at the export's
  // tolerance (never coarser than the run's).
  sim::Model fine = model;
  fine.curve_tolerance = std::min(settings.mesh_tolerance, model.curve_tolerance);
  internal::ModelInputs in;
  in.outline = sim::InterferenceChecker(fine).outline();

  // Gravity: the run's first gravity load, with its mass; other loads are not modelled.
  in.mass = 1.0;
  bool modelled = false;  // the first gravity entry
  std::size_t left_out = 0;
  for (const sim::Load& load : model.loads) {
    if (load.gravity && !modelled) {
      modelled = true;
      in.gravity = *load.gravity;
      in.mass = load.mass;
    } else {
      ++left_out;
    }
  }
  if (left_out > 0)
    in.note = "Of the run's " + std::to_string(model.loads.size()) +
              " load entries only the first gravity entry is modelled (as the option's gravity "
              "and the object's mass); MuJoCo applies no other external wrench here.";
  in.izz = in.mass * internal::polar_moment_per_area(in.outline);

  const internal::CtrlTable table = internal::grip_targets(
      scenario, rows, settings, internal::ObjectInertia{in.mass, in.izz}, in.gravity);

  const sim::TrajectoryRow& first = rows.front();  // unwrapping starts from it
  in.qpos0 = {first.X_WO.p.x(), first.X_WO.p.y(), first.X_WO.theta};
  for (const auto& q : first.q) in.qpos0.insert(in.qpos0.end(), q.begin(), q.end());
  in.ctrl0 = table.ctrl.front();
  in.scenario = &scenario;
  in.settings = &settings;
  in.key_time = first.t;

  MujocoExport out;
  out.model_xml = internal::model_xml(in);
  out.ctrl_csv = ctrl_csv_text(table, static_cast<int>(n));
  out.ctrl_rows = table.t.size();
  out.mesh_vertices = in.outline.size();
  out.largest_normal_force = table.largest_normal_force;
  out.least_cone_margin = table.least_cone_margin;
  out.unheld_rows = table.unheld_rows;
  out.over_limit_rows = table.over_limit_rows;
  return out;
}

void write_mujoco(const std::filesystem::path& dir, const MujocoExport& exported) {
  write_file_atomic(dir / "model.xml", exported.model_xml);
  write_file_atomic(dir / "ctrl.csv", exported.ctrl_csv);
}

}  // namespace fingergait::mjcf
