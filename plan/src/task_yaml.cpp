// Planning task files (task.h: the task's keys): a scenario's top level without phases, read
// through record's field tables (record/yaml_fields.h), with the goal and the planner's settings
// as tables of their own and initial.fingers optional. A task is not written.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "fingergait/core/io.h"
#include "fingergait/core/types.h"
#include "fingergait/plan/task.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/record/yaml_fields.h"
#include "fingergait/sim/scenario.h"

namespace fingergait::plan {
namespace {

using namespace fingergait::record::yaml;  // the field tables and their readers

// ---- goal and planner (Goal, PlannerSettings) ----

// A goal is read with the object's initial pose at hand: `pose` is absolute, and becomes the
// rotation and translation from there.
struct GoalRead {
  Goal goal;
  Pose2 start;
};

// An angle given in degrees that looks like a round angle written in radians (3.14159 for
// 180°, 2.0943951 for 120°): within one turn and 1e-4 of a multiple of π/12, in the units of
// the number as given. Refused with a hint, as a contact's u in degrees is.
void refuse_radians(const Loader& l, const Field& f, std::string_view name, double degrees) {
  const double v = std::abs(degrees);
  const double twelfths = v / (kPi / 12.0);
  if (v > 0.0 && v <= kTwoPi + 1e-4 &&
      std::abs(twelfths - std::round(twelfths)) * (kPi / 12.0) <= 1e-4)
    l.fail(f, std::string(name) + " is in degrees; " + f.node->value + " looks like radians (" +
                  format_significant(degrees * 180.0 / kPi, 6) + "°?): write the angle in degrees");
}

constexpr std::array<FieldSpec<GoalRead>, 5> kGoalFields{{
    {.key = "rotation_deg",
     .read =
         [](const Loader& l, const Field& f, GoalRead& g) {
           g.goal.rotation = l.degrees(f);
           refuse_radians(l, f, "rotation_deg", g.goal.rotation / kDegToRad);
         }},
    {.key = "translation",
     .read =
         [](const Loader& l, const Field& f, GoalRead& g) {
           const std::array<double, 2> v = l.reals<2>(f);
           g.goal.translation = Vec2(v[0], v[1]);
         }},
    {.key = "pose",
     .read =
         [](const Loader& l, const Field& f, GoalRead& g) {
           const std::array<double, 3> X = l.reals<3>(f);
           refuse_radians(l, l.list(f)[2], "theta_deg", X[2]);
           g.goal.rotation = X[2] * kDegToRad - g.start.theta;
           g.goal.translation = Vec2(X[0], X[1]) - g.start.p;
         }},
    {.key = "tolerance_deg",
     .read =
         [](const Loader& l, const Field& f, GoalRead& g) {
           g.goal.tolerance = l.degrees(f);
           if (!(g.goal.tolerance > 0.0)) l.fail(f, "must be > 0, got " + f.node->value);
         }},
    {.key = "tolerance_position",
     .read = [](const Loader& l, const Field& f,
                GoalRead& g) { g.goal.position_tolerance = l.real(f, Sign::size); }},
}};

constexpr std::array<MapRule<GoalRead>, 2> kGoalRules{{
    {.before = "pose",
     .check =
         [](const Loader& l, const MapView& m, GoalRead&) {
           const auto pose = m.get("pose");
           if (pose && (m.has("rotation_deg") || m.has("translation")))
             l.fail(*pose,
                    "is the goal's absolute pose [x, y, theta_deg]: give it, or rotation_deg and "
                    "translation (relative to initial.pose), not both");
         }},
    {.before = "",  // after the last field
     .check =
         [](const Loader& l, const MapView& m, GoalRead& g) {
           if (!m.has("rotation_deg") && !m.has("translation") && !m.has("pose"))
             l.fail(m.field(), "gives no motion: give rotation_deg, translation or pose");
           if (g.goal.rotation == 0.0 && g.goal.translation.norm() == 0.0)
             l.fail(m.field(), "asks for no motion (the object is at the goal already)");
         }},
}};

constexpr MapSpec<GoalRead> kGoalMap{kGoalFields, kGoalRules};

constexpr std::array<FieldSpec<PlannerSettings>, 7> kPlannerFields{{
    {.key = "max_stages",
     .read = [](const Loader& l, const Field& f,
                PlannerSettings& p) { p.max_stages = static_cast<int>(l.integer(f, 1, 1000)); }},
    {.key = "min_epsilon",
     .read = [](const Loader& l, const Field& f,
                PlannerSettings& p) { p.min_epsilon = l.real(f, Sign::non_negative); }},
    {.key = "seed",
     .read =
         [](const Loader& l, const Field& f, PlannerSettings& p) {
           p.seed = static_cast<std::uint32_t>(l.integer(f, 0, kMaxSeed));
         }},
    {.key = "budget",
     .read = [](const Loader& l, const Field& f,
                PlannerSettings& p) { p.budget = static_cast<long>(l.integer(f, 1, kMaxSteps)); }},
    {.key = "allow_slide",
     .read = [](const Loader& l, const Field& f,
                PlannerSettings& p) { p.allow_slide = l.boolean(f); }},
    {.key = "settle",
     .read = [](const Loader& l, const Field& f,
                PlannerSettings& p) { p.settle = l.real(f, Sign::non_negative); }},
    {.key = "mu_margin",
     .read =
         [](const Loader& l, const Field& f, PlannerSettings& p) {
           p.mu_margin = l.real(f, Sign::size);
           if (!(p.mu_margin >= 1.0 && p.mu_margin <= 1e3))
             l.fail(f, "must be ≥ 1 (1: the plan needs the task's mu) and ≤ 1000, got " +
                           f.node->value);
         }},
}};

constexpr MapSpec<PlannerSettings> kPlannerMap{kPlannerFields};

// ---- the top level: a scenario's fields but phases, the goal and the planner ----

// What a task's top level is read into: the scenario's part, the goal and the settings.
struct TaskRead : ScenarioRead {
  Goal goal;
  PlannerSettings planner;
};

using TopField = FieldSpec<TaskRead, sim::Scenario>;

// The scenario's shared fields, then the goal and the planner; phases are the planner's to find.
const MapSpec<TaskRead, sim::Scenario>& task_map() {
  static const std::array<TopField, kScenarioTopFieldCount + 3> fields = [] {
    std::array<TopField, kScenarioTopFieldCount + 3> out{};
    const std::array<TopField, kScenarioTopFieldCount> shared = scenario_top_fields_for<TaskRead>();
    std::copy(shared.begin(), shared.end(), out.begin());
    out[kScenarioTopFieldCount] = {.key = "goal",
                                   .read =
                                       [](const Loader& l, const Field& f, TaskRead& t) {
                                         // initial (its pose) is read before the goal.
                                         GoalRead g{t.goal, t.scenario.initial_pose};
                                         read_map(l, f, kGoalMap, g);
                                         t.goal = g.goal;
                                       },
                                   .required = true};
    out[kScenarioTopFieldCount + 1] = {.key = "planner",
                                       .read = [](const Loader& l, const Field& f, TaskRead& t) {
                                         read_map(l, f, kPlannerMap, t.planner);
                                       }};
    out[kScenarioTopFieldCount + 2] = {.key = "phases"};
    return out;
  }();
  static constexpr std::array<MapRule<TaskRead>, 1> kRules{{
      {.before = "object",
       .check =
           [](const Loader& l, const MapView& m, TaskRead&) {
             if (const auto phases = m.get("phases"))
               l.fail(*phases, "a task has no phases: the planner finds them");
           }},
  }};
  static const MapSpec<TaskRead, sim::Scenario> spec{fields, kRules};
  return spec;
}

}  // namespace

Task parse_task(const std::string& yaml_text, const std::string& source,
                record::TextOrigin origin) {
  TaskRead doc;
  doc.fingers_optional = true;    // the planner then chooses the initial grasp
  doc.bases_within_reach = true;  // and its grasps are not refused for a reason it cannot name
  record::yaml::read_document(yaml_text, source, origin, task_map(), doc);
  Task t;
  t.scenario = std::move(doc.scenario);
  t.initial_given = !t.scenario.initial.empty();
  t.goal = doc.goal;
  t.planner = doc.planner;
  return t;
}

Task load_task(const std::string& path) {
  return parse_task(record::yaml::read_document_text(path, "task"), path);
}

}  // namespace fingergait::plan
