// Scenarios and runs: load_scenario and scenario_from_yaml (record/scenario_yaml.h), run
// (sim/simulator.h: run_scenario, with the GIL released and Ctrl-C polled before every
// step), and the handle of a run from which fingergait.Run copies its arrays and which
// writes the run's directory as `fingergait run` does (record/run_record.h,
// figures/run_figures.h, staged as core/output_dir.h says).
#include "run.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "bindings.h"
#include "fingergait/core/io.h"
#include "fingergait/core/output_dir.h"
#include "fingergait/core/types.h"
#include "fingergait/figures/run_figures.h"
#include "fingergait/figures/view_page.h"
#include "fingergait/record/run_record.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/record/summary.h"
#include "fingergait/record/trajectory_csv.h"
#include "interrupt.h"

namespace fingergait::python {

namespace py = pybind11;

namespace {

ScenarioHandle load(const std::string& path) {
  ScenarioHandle h;
  {
    const py::gil_scoped_release release;
    h.scenario = std::make_shared<const sim::Scenario>(record::load_scenario(path));
  }
  return h;
}

ScenarioHandle from_yaml(const std::string& text, const std::string& source, bool from_mapping) {
  const record::TextOrigin origin =
      from_mapping ? record::TextOrigin::mapping : record::TextOrigin::file;
  ScenarioHandle h;
  {
    const py::gil_scoped_release release;
    h.scenario =
        std::make_shared<const sim::Scenario>(record::parse_scenario(text, source, origin));
  }
  return h;
}

RunHandle run(const ScenarioHandle& sc) {
  RunHandle h;
  h.scenario = sc.scenario;
  SignalPoll signals;
  {
    const py::gil_scoped_release release;
    sim::RunControl control;
    control.stop = [&] { return signals.stop(); };
    const auto t0 = std::chrono::steady_clock::now();
    h.result = sim::run_scenario(*h.scenario, control);
    h.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  signals.rethrow_if_interrupted();
  return h;
}

// ---- the phases, as dicts of the YAML keys (record/scenario_yaml.h) ----

// Angles in degrees as scenario.yaml writes them, so that a phase's rotation_deg: 24 is
// 24.0 here, not 23.999999999999996.
double degrees(double rad) { return record::degrees_written(rad); }

py::tuple vec2(const Vec2& v) { return py::make_tuple(v.x(), v.y()); }

py::tuple degrees3(const std::array<double, 3>& q) {
  return py::make_tuple(degrees(q[0]), degrees(q[1]), degrees(q[2]));
}

const char* until_text(sim::RollPhase::Until until) {
  return until == sim::RollPhase::Until::event ? "event" : "end";
}

py::dict phase_dict(const sim::RollPhase& r) {
  py::dict d;
  d["kind"] = "roll";
  d["rotation_deg"] = degrees(r.rotation);
  d["center"] = vec2(r.center);
  d["translation"] = vec2(r.translation);
  d["duration"] = r.duration;
  d["rolling_weight"] = r.rolling_weight;
  d["until"] = until_text(r.until);
  return d;
}

// A gait's target as the file gives it: u (None: parked at joints_deg), phi3_deg and
// elbow (None where the engine chooses them, and when parked), joints_deg (None in contact).
py::dict phase_dict(const sim::GaitPhase& g) {
  const sim::FingerPlacement& t = g.target;
  py::dict d;
  d["kind"] = "gait";
  d["finger"] = g.finger + 1;
  d["u"] = t.u ? py::object(py::float_(*t.u)) : py::object(py::none());
  d["phi3_deg"] =
      t.u && !t.choose_phi3 ? py::object(py::float_(degrees(t.phi3))) : py::object(py::none());
  d["elbow"] = t.u && !t.choose_elbow ? py::object(py::int_(t.elbow)) : py::object(py::none());
  d["joints_deg"] = !t.u ? py::object(degrees3(t.joints.value_or(std::array<double, 3>{})))
                         : py::object(py::none());
  d["duration"] = g.duration;
  d["lift"] = g.lift;
  d["settle"] = g.settle;
  d["samples"] = g.samples;
  d["seed"] = g.seed;
  py::list via, via_joints;
  for (const Vec2& p : g.via) via.append(vec2(p));
  for (const std::array<double, 3>& q : g.via_joints) via_joints.append(degrees3(q));
  d["via"] = py::tuple(via);
  d["via_joints_deg"] = py::tuple(via_joints);
  return d;
}

py::dict phase_dict(const sim::SlidePhase& s) {
  py::dict d;
  d["kind"] = "slide";
  d["finger"] = s.finger + 1;
  d["u"] = s.u;
  d["duration"] = s.motion.duration;
  d["normal_force"] = s.normal_force;
  d["mu_kinetic"] = s.mu_kinetic;
  d["rotation_deg"] = degrees(s.motion.rotation);
  d["center"] = vec2(s.motion.center);
  d["translation"] = vec2(s.motion.translation);
  d["rolling_weight"] = s.motion.rolling_weight;
  d["until"] = until_text(s.motion.until);
  d["max_holding_force"] =
      s.max_holding_force ? py::object(py::float_(*s.max_holding_force)) : py::object(py::none());
  return d;
}

py::list phases(const ScenarioHandle& h) {
  py::list out;
  for (const sim::Phase& phase : h.scenario->phases)
    out.append(std::visit([](const auto& p) { return phase_dict(p); }, phase));
  return out;
}

// The per-row arrays, each copied into a new array that Python owns.
py::dict arrays(const RunHandle& h) {
  const std::vector<sim::TrajectoryRow>& rows = h.result.trajectory.rows;
  const auto T = static_cast<py::ssize_t>(rows.size());
  const auto n = static_cast<py::ssize_t>(h.scenario->model.fingers.size());
  py::array_t<double> t(T), x(T), y(T), theta(T), epsilon(T), clearance(T), residual(T),
      holding_force(T), mu_critical(T);
  py::array_t<double> q({T, n, py::ssize_t{3}}), u({T, n}), vt({T, n});
  py::array_t<bool> contact({T, n}), fc(T);
  py::array_t<std::int64_t> phase(T);
  py::array_t<std::int8_t> kind(T);
  auto tv = t.mutable_unchecked<1>(), xv = x.mutable_unchecked<1>(), yv = y.mutable_unchecked<1>(),
       thv = theta.mutable_unchecked<1>(), ev = epsilon.mutable_unchecked<1>(),
       cv = clearance.mutable_unchecked<1>(), rv = residual.mutable_unchecked<1>(),
       hv = holding_force.mutable_unchecked<1>(), muv = mu_critical.mutable_unchecked<1>();
  auto qv = q.mutable_unchecked<3>();
  auto uv = u.mutable_unchecked<2>(), vtv = vt.mutable_unchecked<2>();
  auto contactv = contact.mutable_unchecked<2>();
  auto fcv = fc.mutable_unchecked<1>();
  auto pv = phase.mutable_unchecked<1>();
  auto kv = kind.mutable_unchecked<1>();
  py::list modes;
  for (py::ssize_t i = 0; i < T; ++i) {
    const sim::TrajectoryRow& r = rows[static_cast<std::size_t>(i)];
    tv(i) = r.t;
    xv(i) = r.X_WO.p.x();
    yv(i) = r.X_WO.p.y();
    thv(i) = r.X_WO.theta;
    ev(i) = r.epsilon;
    cv(i) = r.clearance;
    rv(i) = r.residual;
    fcv(i) = r.fc;
    pv(i) = r.phase;
    kv(i) = static_cast<std::int8_t>(r.kind);  // 0 roll, 1 gait, 2 slide
    hv(i) = r.holding_force ? *r.holding_force : std::numeric_limits<double>::quiet_NaN();
    muv(i) = r.mu_critical;
    for (py::ssize_t f = 0; f < n; ++f) {
      const auto k = static_cast<std::size_t>(f);
      for (py::ssize_t j = 0; j < 3; ++j) qv(i, f, j) = r.q[k][static_cast<std::size_t>(j)];
      const sim::Contact& c = r.contacts[k];
      contactv(i, f) = c.touching;
      uv(i, f) = c.touching ? c.u : std::numeric_limits<double>::quiet_NaN();
      vtv(i, f) = !c.touching         ? std::numeric_limits<double>::quiet_NaN()
                  : k < r.slip.size() ? r.slip[k]
                                      : 0.0;
    }
    modes.append(sim::modes_string(r.modes));
  }
  py::dict d;
  d["t"] = t;
  d["x"] = x;
  d["y"] = y;
  d["theta"] = theta;
  d["q"] = q;
  d["contact"] = contact;
  d["u"] = u;
  d["vt"] = vt;
  d["fc"] = fc;
  d["modes"] = modes;
  d["epsilon"] = epsilon;
  d["clearance"] = clearance;
  d["residual"] = residual;
  d["holding_force"] = holding_force;
  d["mu_critical"] = mu_critical;
  d["phase"] = phase;
  d["kind"] = kind;
  return d;
}

py::list events(const RunHandle& h) {
  py::list out;
  for (const sim::Event& e : h.result.trajectory.events) {
    py::dict d;
    d["t"] = e.t;
    d["phase"] = e.phase;
    d["cause"] = sim::to_string(e);
    out.append(d);
  }
  return out;
}

// None, or (kind, t, phase, cause) of the failure.
py::object failure(const RunHandle& h) {
  if (!h.result.failure) return py::none();
  const sim::RunError& f = *h.result.failure;
  return py::make_tuple(std::string(sim::to_string(f.kind())), f.t(), f.phase(),
                        std::string(f.what()));
}

// The run's directory as `fingergait run --out PATH` writes it (without --video; with
// view.html unless `view` is false), staged
// beside PATH and moved in when complete (Ctrl-C meanwhile leaves PATH as it was).
void write(const RunHandle& h, const std::string& path, bool frames, int width, int height,
           bool view) {
  SignalPoll signals;
  {
    const py::gil_scoped_release release;
    OutputDir out(path, "path");
    record::write_run_record(out.staging(), *h.scenario, h.result, h.wall_s);
    const sim::Trajectory& tr = h.result.trajectory;
    const bool interrupted =
        h.result.failure && h.result.failure->kind() == sim::FailureKind::interrupted;
    if (frames && !tr.rows.empty() && !interrupted) {
      figures::RunFigures figures;
      figures.count = h.scenario->frames;
      figures.width = width;
      figures.height = height;
      figures::write_run_figures(*h.scenario, tr.rows, out.staging(), figures);
    }
    // view.html from the files just written, as `fingergait run` writes it.
    if (view && !tr.rows.empty() && !interrupted)
      figures::write_view(out.staging(), out.staging() / "view.html");
    // Ctrl-C while drawing abandons the staged outputs and leaves DIR as it was.
    if (!signals.poll()) out.commit();
  }
  signals.rethrow_if_interrupted();
}

}  // namespace

void bind_run(py::module_& m) {
  py::class_<ScenarioHandle>(m, "ScenarioHandle", "A loaded, validated scenario (sim/scenario.h).")
      .def_property_readonly(
          "source", [](const ScenarioHandle& h) { return h.scenario->source; },
          "The file (or name) it was read from.")
      .def_property_readonly(
          "yaml", [](const ScenarioHandle& h) { return record::scenario_to_yaml(*h.scenario); },
          "The scenario fully resolved, every default written out (scenario.yaml's body).")
      .def_property_readonly(
          "object", [](const ScenarioHandle& h) { return h.scenario->model.curve->spec(); },
          "The object's SPEC.")
      .def_property_readonly(
          "mu", [](const ScenarioHandle& h) { return h.scenario->model.mu; }, "Friction.")
      .def_property_readonly(
          "fingers",
          [](const ScenarioHandle& h) {
            return static_cast<int>(h.scenario->model.fingers.size());
          },
          "The number of fingers.")
      .def_property_readonly("phases", &phases,
                             "The phases in order, each a dict of its kind and its fields, "
                             "named by the YAML keys (record/scenario_yaml.h).")
      .def_property_readonly(
          "frames", [](const ScenarioHandle& h) { return h.scenario->frames; },
          "The frames a run of it draws.");
  m.def("load_scenario", &load, py::arg("path"), "Reads and validates a scenario file.");
  m.def("scenario_from_yaml", &from_yaml, py::arg("text"), py::arg("source"),
        py::arg("from_mapping") = false,
        "Parses and validates scenario YAML text; `source` names it in messages. "
        "from_mapping: the text was made from a dict, so messages name key paths, not lines.");

  py::class_<RunHandle>(m, "RunHandle", "A finished or failed run (sim/simulator.h: RunResult).")
      .def("arrays", &arrays, "The per-row arrays, copied.")
      .def("events", &events, "The events as dicts {t, phase, cause}.")
      .def(
          "summary_json",
          [](const RunHandle& h) {
            return record::summary_json(record::run_summary(*h.scenario, h.result, h.wall_s));
          },
          "summary.json's text.")
      .def(
          "trajectory_csv",
          [](const RunHandle& h) {
            return record::trajectory_csv(h.result.trajectory,
                                          static_cast<int>(h.scenario->model.fingers.size()));
          },
          "trajectory.csv's text.")
      .def("failure", &failure, "None, or (kind, t, phase, cause).")
      .def_readonly("wall_s", &RunHandle::wall_s, "The run's wall time in seconds.")
      .def(
          "scenario", [](const RunHandle& h) { return ScenarioHandle{h.scenario}; },
          "The scenario it ran.")
      .def("write", &write, py::arg("path"), py::arg("frames"), py::arg("width"), py::arg("height"),
           py::arg("view"), "Writes the run's directory as `fingergait run` does.");
  m.def("run", &run, py::arg("scenario"),
        "Runs a scenario; a failure is kept in the handle, never raised.");
}

}  // namespace fingergait::python
