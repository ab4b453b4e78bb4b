#include "fingergait/plan/plan_record.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/core/types.h"
#include "fingergait/record/scenario_yaml.h"

namespace fingergait::plan {

std::string plan_json(const Task& task, const PlanResult& r) {
  const PlanStats& st = r.stats;
  nlohmann::ordered_json j;
  j["found"] = r.found;
  j["goal_rotation"] = task.goal.rotation;
  j["rotation"] = st.rotation;
  j["goal_translation"] = {task.goal.translation.x(), task.goal.translation.y()};
  j["translation"] = {st.translation.x(), st.translation.y()};
  j["stages"] = st.stages;
  j["rolls"] = st.rolls;
  j["gaits"] = st.gaits;
  j["slides"] = st.slides;
  j["min_epsilon"] = st.min_epsilon;
  j["min_clearance"] = st.min_clearance;
  // null where the plan needs no finite μ (never in a plan found) or any μ > 0 holds it.
  const double margin = task.scenario.model.mu / st.mu_critical;
  j["mu_critical"] = std::isfinite(st.mu_critical) ? nlohmann::ordered_json(st.mu_critical)
                                                   : nlohmann::ordered_json(nullptr);
  j["mu_margin"] = std::isfinite(margin) && margin > 0.0 ? nlohmann::ordered_json(margin)
                                                         : nlohmann::ordered_json(nullptr);
  j["expansions"] = st.expansions;
  j["simulated_rows"] = st.simulated_rows;
  j["repeated_rows"] = st.repeated_rows;
  j["look_ahead_steps"] = st.look_ahead_steps;
  j["wall_s"] = st.wall_s;
  j["blocked_by"] =
      r.found ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(st.blocked_by);
  j["stage_records"] = nlohmann::ordered_json::array();
  for (const StageRecord& s : st.stage_records) {
    nlohmann::ordered_json sj;
    sj["kind"] = s.kind;
    sj["phases"] = {s.first_phase, s.last_phase};
    sj["ended_by"] = s.ended_by;
    sj["modes"] = s.modes;
    if (s.kind == "roll") sj["rotation"] = s.rotation;
    sj["min_epsilon"] = s.min_epsilon;
    sj["min_clearance"] = s.min_clearance;
    j["stage_records"].push_back(sj);
  }
  return j.dump(2) + "\n";
}

std::string stage_counts(const PlanStats& st) {
  const auto n = [](int k, const char* one, const char* many) {
    return std::to_string(k) + " " + (k == 1 ? one : many);
  };
  const int regrasps = st.stages - st.rolls;
  std::string out = n(st.stages, "stage", "stages") + " (" + n(st.rolls, "roll", "rolls") + ", " +
                    n(regrasps, "re-grasp", "re-grasps");
  if (st.gaits > 0 || st.slides > 0) {
    out += " of " + n(st.gaits, "gait", "gaits");
    if (st.slides > 0) out += " and " + n(st.slides, "slide", "slides");
  }
  return out + ")";
}

std::string reached_words(const Task& task, const PlanStats& st) {
  char line[256];
  std::snprintf(line, sizeof line, "reached %.6g° of %.6g°", st.rotation / kDeg,
                task.goal.rotation / kDeg);
  std::string out = line;
  if (task.goal.translation.norm() > 0.0) {
    std::snprintf(line, sizeof line, " and a translation of (%.6g, %.6g) of (%.6g, %.6g)",
                  st.translation.x(), st.translation.y(), task.goal.translation.x(),
                  task.goal.translation.y());
    out += line;
  }
  return out;
}

std::string friction_words(const Task& task, const PlanStats& st) {
  if (!std::isfinite(st.mu_critical)) return "";
  char line[128];
  std::snprintf(line, sizeof line, ", friction margin %.3g (needs μ ≥ %.3g)",
                task.scenario.model.mu / st.mu_critical, st.mu_critical);
  return line;
}

std::string plan_yaml(const std::string& task_path, const Task& task, const PlanResult& r) {
  char line[256];
  // The path in a comment line: its control characters escaped, so that no part of it can
  // become a line of YAML (a file named "a\nmu: 0.9" would add a key).
  const std::string shown = escape_control(task_path, false);
  std::string out = r.found ? "# A plan found by `fingergait plan " + shown + "`:\n"
                            : "# The best partial plan of `fingergait plan " + shown +
                                  "` (no plan reached the goal):\n";
  std::string moved;
  if (task.goal.translation.norm() > 0.0) {
    std::snprintf(line, sizeof line, " and moved by (%.6g, %.6g) of (%.6g, %.6g)",
                  r.stats.translation.x(), r.stats.translation.y(), task.goal.translation.x(),
                  task.goal.translation.y());
    moved = line;
  }
  std::snprintf(line, sizeof line,
                "# %s: the object turned by %.6g° of %.6g°%s; smallest ε "
                "%.4g, smallest clearance %.4g.\n",
                stage_counts(r.stats).c_str(), r.stats.rotation / kDeg, task.goal.rotation / kDeg,
                moved.c_str(), r.stats.min_epsilon, r.stats.min_clearance);
  out += line;
  const std::string body = record::scenario_to_yaml(r.scenario);
  // A partial plan may not be a scenario `run` accepts (every finger parked, a roll that
  // cannot start): the header says so, with the loader's own words.
  std::string refused;
  if (!r.found) {
    try {
      record::parse_scenario(body, task_path);
    } catch (const InputError& e) {
      // Without "SOURCE line N: ": the lines are those of the scenario below the header.
      refused = e.what();
      if (const std::size_t at = refused.find(": ", refused.find(" line "));
          at != std::string::npos)
        refused.erase(0, at + 2);
    }
  }
  // A partial plan it accepts: how the planner's replay of it ended (planner.h), so that a
  // grasp that does not hold at all says it fails at once.
  if (!refused.empty())
    out += "# `fingergait run` refuses it: " + escape_control(refused, false) + "\n";
  else if (!r.found && !r.partial_fails.empty())
    out += "# `fingergait run` replays it until it fails " +
           escape_control(r.partial_fails, false) + "\n";
  else
    out += "# `fingergait run` replays it as it is.\n";
  return out + body;
}

}  // namespace fingergait::plan
