// plan: a roll-and-gait plan for a task (plan/planner.h), with the GIL released and Ctrl-C
// polled between simulations; its plan.yaml and plan.json texts as `fingergait plan` writes
// them (plan/plan_record.h).
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "bindings.h"
#include "fingergait/plan/plan_record.h"
#include "fingergait/plan/planner.h"
#include "fingergait/plan/task.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/sim/scenario.h"
#include "interrupt.h"

namespace fingergait::python {

namespace py = pybind11;

namespace {

// The task of the file at `source` (no origin) or of `text`; (found, plan.yaml's text or
// partial.yaml's, plan.json's text, blocked_by).
py::tuple plan_task(const std::string& text, const std::string& source,
                    std::optional<record::TextOrigin> origin) {
  SignalPoll signals;
  bool found = false;
  std::string yaml, json, blocked_by;
  {
    const py::gil_scoped_release release;
    const plan::Task task =
        origin ? plan::parse_task(text, source, *origin) : plan::load_task(source);
    plan::PlanControl control;
    control.stop = [&] { return signals.stop(); };
    const plan::PlanResult result = plan::plan(task, control);
    found = result.found;
    yaml = plan::plan_yaml(source, task, result);
    json = plan::plan_json(task, result);
    blocked_by = result.stats.blocked_by;
  }
  signals.rethrow_if_interrupted();
  return py::make_tuple(found, yaml, json, blocked_by);
}

}  // namespace

void bind_plan(py::module_& m) {
  m.def(
      "plan_file", [](const std::string& path) { return plan_task("", path, std::nullopt); },
      py::arg("path"), "Plans the task file at PATH: (found, yaml, json, blocked_by).");
  m.def(
      "plan_text",
      [](const std::string& text, const std::string& source, bool from_mapping) {
        return plan_task(text, source,
                         from_mapping ? record::TextOrigin::mapping : record::TextOrigin::file);
      },
      py::arg("text"), py::arg("source"), py::arg("from_mapping") = false,
      "Plans the task of YAML text: (found, yaml, json, blocked_by). from_mapping: the text "
      "was made from a dict, so messages name key paths, not lines.");
  m.def(
      "read_task_text",
      [](const std::string& text, const std::string& source, bool from_mapping) {
        const py::gil_scoped_release release;
        plan::parse_task(text, source,
                         from_mapping ? record::TextOrigin::mapping : record::TextOrigin::file);
      },
      py::arg("text"), py::arg("source"), py::arg("from_mapping") = false,
      "Reads the task of YAML text as plan_text does, every check and message the same, and "
      "plans nothing: InputError where it is refused.");
}

}  // namespace fingergait::python
