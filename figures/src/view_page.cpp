#include "fingergait/figures/view_page.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"
#include "fingergait/figures/frame_scene.h"
#include "fingergait/record/run_record.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/load.h"
#include "view_json.h"

namespace fingergait::figures {

namespace {

std::string css(const render::Color& c) {
  char buf[16];
  const auto byte = [](float v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

// Every row of the scenario's kind and phase (record/run_record.h), each slide row with its
// slide.
void check_rows(const sim::Scenario& scenario, const std::vector<sim::TrajectoryRow>& rows) {
  try {
    record::check_rows_match(scenario, rows);
  } catch (const InputError& e) {
    throw InputError("view: " + std::string(e.what()));
  }
  for (const sim::TrajectoryRow& row : rows) row_slide(row, scenario.phases);
}

// The finger of the phase of rows[first … last]: a slide's slider (row_slide), a gait's the
// one finger it moves (the others hold still: the largest joint travel over its rows), −1 for
// a roll. From the rows, so that the phase variant is dispatched in row_slide alone.
int phase_finger(const sim::Scenario& scenario, const std::vector<sim::TrajectoryRow>& rows,
                 std::size_t first, std::size_t last) {
  if (const sim::SlidePhase* slide = row_slide(rows[first], scenario.phases)) return slide->finger;
  if (rows[first].kind != sim::PhaseKind::gait) return -1;
  int moved = -1;
  double most = 0.0;
  for (std::size_t i = 0; i < rows[first].q.size(); ++i) {
    double travel = 0.0;
    for (std::size_t r = first; r < last; ++r)
      for (std::size_t a = 0; a < 3; ++a) travel += std::abs(rows[r + 1].q[i][a] - rows[r].q[i][a]);
    if (travel > most) {
      most = travel;
      moved = static_cast<int>(i);
    }
  }
  return moved;
}

// The constants and fixed geometry of the scene: colours, sizes, the view, the object's
// outline and mark in O, the fingers' bases.
void write_scene_constants(ViewJson& j, const sim::Model& model,
                           const std::vector<sim::TrajectoryRow>& rows) {
  const Curve& curve = *model.curve;
  j.key("colors");
  j.raw("{");
  const std::pair<const char*, render::Color> colors[] = {
      {"background", kBackground},
      {"objectFill", kObjectFill},
      {"objectOutline", kObjectOutline},
      {"objectMark", kObjectMark},
      {"fingerIdle", kFingerIdle},
      {"fingerActive", kFingerActive},
      {"fingerSliding", kFingerSliding},
      {"fingerOutline", kFingerOutline},
      {"joint", kJoint},
      {"contact", kContact},
      {"slip", kSlip},
      {"friction", kFriction},
      {"loadForce", kLoadForce},
      {"text", kText},
      {"basePlate",
       render::Color{kFingerIdle.r * 0.6f, kFingerIdle.g * 0.6f, kFingerIdle.b * 0.6f, 1.0f}}};
  bool first = true;
  for (const auto& [name, c] : colors) {
    if (!first) j.raw(",");
    first = false;
    j.key(name);
    j.str(css(c));
  }
  j.raw("},");
  const render::View v = fit_view(model, rows);
  j.field("view", {v.x_min, v.x_max, v.y_min, v.y_max});
  j.field("rho", curve.max_radius());
  j.field("mu", model.mu);
  const FrameGeometryConstants k = frame_geometry_constants();
  j.key("sizes");
  j.raw("{");
  j.field("contact", k.contact_radius);
  j.field("markDot", k.mark_dot_radius);
  j.field("joint", k.joint_radius);
  j.field("arrowHead", kArrowHead);
  j.field("widths", {k.object_outline_width, k.mark_width, k.finger_outline_width, k.sector_width,
                     k.arrow_width, k.ring_width});
  j.text().back() = '}';  // the last field's comma
  j.raw(",");
  // The outline in O; the page places it at each row's X_WO.
  j.key("outline");
  j.raw("[");
  first = true;
  for (const Vec2& p : object_outline(curve, Pose2{})) {
    if (!first) j.raw(",");
    first = false;
    j.num(p);
  }
  j.raw("],");
  const ObjectMark mark = object_mark(curve);
  j.field("mark", {mark.tail.x(), mark.tail.y(), mark.tip.x(), mark.tip.y(), mark.head});
  j.key("fingers");
  j.raw("[");
  for (std::size_t i = 0; i < model.fingers.size(); ++i) {
    const sim::FingerModel& f = model.fingers[i];
    if (i > 0) j.raw(",");
    j.raw("{");
    j.field("w", f.link_width);
    j.field("r", f.tip_radius);
    j.key("base");
    j.raw("[");
    const std::vector<Vec2> plate = base_plate(f);
    for (std::size_t c = 0; c < plate.size(); ++c) {
      if (c > 0) j.raw(",");
      j.num(plate[c]);
    }
    j.raw("]}");
  }
  j.raw("],");
}

// The phases (runs of rows of one phase, with their finger) and a plan's stages.
void write_timeline(ViewJson& j, const sim::Scenario& scenario,
                    const std::vector<sim::TrajectoryRow>& rows,
                    const std::vector<ViewStage>& stages) {
  j.key("phases");
  j.raw("[");
  for (std::size_t r = 0; r < rows.size();) {
    std::size_t e = r;
    while (e + 1 < rows.size() && rows[e + 1].phase == rows[r].phase) ++e;
    if (r > 0) j.raw(",");
    j.raw("{");
    j.key("index");
    j.integer(rows[r].phase);
    j.raw(",");
    j.key("kind");
    j.str(sim::to_string(rows[r].kind));
    j.raw(",");
    j.key("finger");
    j.integer(phase_finger(scenario, rows, r, e));
    j.raw(",");
    j.key("rows");
    j.raw("[");
    j.integer(static_cast<long long>(r));
    j.raw(",");
    j.integer(static_cast<long long>(e));
    j.raw("]}");
    r = e + 1;
  }
  j.raw("],");
  j.key("stages");
  j.raw("[");
  for (std::size_t s = 0; s < stages.size(); ++s) {
    if (s > 0) j.raw(",");
    j.raw("{");
    j.key("kind");
    j.str(stages[s].kind);
    j.raw(",");
    j.key("phases");
    j.raw("[");
    j.integer(stages[s].first_phase);
    j.raw(",");
    j.integer(stages[s].last_phase);
    j.raw("],");
    j.key("words");
    j.str(stages[s].words);
    j.raw(",");
    j.key("modes");
    j.str(stages[s].modes);
    j.raw("}");
  }
  j.raw("],");
}

// The readout, one entry per row in each column: t, phase, fc, modes, ε, clearance, the
// grip force (with a load), each finger's joints, its contact's u (null when lifted).
void write_readout(ViewJson& j, const sim::Scenario& scenario,
                   const std::vector<sim::TrajectoryRow>& rows) {
  const std::size_t n = scenario.model.fingers.size();
  const bool load = !scenario.model.loads.empty();
  const auto column = [&](const char* name, auto&& write) {
    j.key(name);
    j.raw("[");
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (r > 0) j.raw(",");
      write(rows[r]);
    }
    j.raw("],");
  };
  column("t", [&](const sim::TrajectoryRow& row) { j.num(row.t, kTimeDigits); });
  column("phase", [&](const sim::TrajectoryRow& row) { j.integer(row.phase); });
  column("fc", [&](const sim::TrajectoryRow& row) { j.integer(row.fc ? 1 : 0); });
  column("modes", [&](const sim::TrajectoryRow& row) { j.str(sim::modes_string(row.modes)); });
  column("epsilon", [&](const sim::TrajectoryRow& row) { j.num(row.epsilon); });
  column("clearance", [&](const sim::TrajectoryRow& row) { j.num(row.clearance); });
  if (load)
    column("grip",
           [&](const sim::TrajectoryRow& row) { j.num(row.grip_force.value_or(std::nan(""))); });
  // Per row, each finger's joints, and its contact's u (null when lifted).
  column("q", [&](const sim::TrajectoryRow& row) {
    j.raw("[");
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t a = 0; a < 3; ++a) {
        if (i + a > 0) j.raw(",");
        j.num(row.q[i][a]);
      }
    j.raw("]");
  });
  column("u", [&](const sim::TrajectoryRow& row) {
    j.raw("[");
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) j.raw(",");
      j.num(row.contacts[i].touching ? row.contacts[i].u : std::nan(""));
    }
    j.raw("]");
  });
}

// A load's contact forces in a row, as frame_scene draws them: from each holder's contact
// (those in touch but the slider) along its force on the object of the entry that needs the
// most (sim::load_report), kLoadLength ρ long for the largest; and the label frame_scene
// gives them. None (and no label) without a load.
struct LoadArrows {
  std::vector<std::pair<Vec2, Vec2>> arrows;
  std::string label;
};

LoadArrows load_arrows(const sim::Model& model, const sim::TrajectoryRow& row, std::size_t slider) {
  LoadArrows out;
  const LoadForces load = load_forces(model, row, slider);
  const double rho = model.curve->max_radius();
  for (const LoadForce& lf : load.forces)
    out.arrows.emplace_back(lf.p_W, lf.p_W + kLoadLength * rho * lf.f_W / load.largest);
  if (load.largest > 0.0) out.label = load_label(load);
  return out;
}

// The geometry of one drawn row, in W: {"row", "pose": [x, y, θ], "fingers": [[colour,
// joint 1, joint 2, joint 3, tip centre] …], "contacts": [[slider?, p, edge+, edge−] …],
// "arrows": [[colour, from, to] …], and with a load "load": the label's text}, sizes at pixel
// scale 1 left to the page.
void write_draw_row(ViewJson& j, const sim::Scenario& scenario, const sim::TrajectoryRow& row,
                    std::size_t index) {
  const sim::Model& model = scenario.model;
  const Curve& curve = *model.curve;
  const double rho = curve.max_radius();
  const sim::SlidePhase* slide = row_slide(row, scenario.phases);
  const std::size_t slider =
      slide != nullptr ? static_cast<std::size_t>(slide->finger) : model.fingers.size();
  ContactMask active = 0;
  for (const ContactMask m : row.modes) active |= m;
  j.raw("[");
  j.integer(static_cast<long long>(index));
  j.raw(",[");
  j.num(row.X_WO.p);
  j.raw(",");
  j.num(row.X_WO.theta);
  j.raw("],[");
  // Each finger: 0 idle, 1 in an FC mode, 2 the slider; its joints and tip centre.
  for (std::size_t i = 0; i < model.fingers.size(); ++i) {
    const bool on = i < 64 && ((active >> i) & 1u) != 0;
    if (i > 0) j.raw(",");
    j.integer(i == slider ? 2 : on ? 1 : 0);
    const sim::FingerKinematics fk = sim::forward_kinematics(model.fingers[i], row.q[i]);
    for (const Vec2& p : fk.joints) {
      j.raw(",");
      j.num(p);
    }
  }
  j.raw("],[");
  // Each contact in touch: 1 for the slider's; its point and its sector's edge ends.
  bool first = true;
  std::string arrows;
  ViewJson a;
  const auto arrow = [&](int colour, const Vec2& from, const Vec2& to) {
    if (!a.text().empty()) a.raw(",");
    a.integer(colour);
    a.raw(",");
    a.num(from);
    a.raw(",");
    a.num(to);
  };
  for (std::size_t i = 0; i < row.contacts.size(); ++i) {
    const sim::Contact& c = row.contacts[i];
    if (!c.touching) continue;
    const Vec2 p_WC = transform(row.X_WO, curve.point(c.u));
    const Vec2 t_W = rotate(row.X_WO.theta, curve.tangent(c.u));
    const Vec2 n_W = rotate(row.X_WO.theta, curve.inward_normal(c.u));
    if (!first) j.raw(",");
    first = false;
    j.integer(i == slider ? 1 : 0);
    j.raw(",");
    j.num(p_WC);
    for (const double sign : {1.0, -1.0}) {
      j.raw(",");
      j.num(p_WC + kSectorLength * rho * (n_W + sign * model.mu * t_W).normalized());
    }
    const double v_t = row.slip.empty() ? 0.0 : row.slip[i];
    if (i == slider && v_t != 0.0 && !std::isnan(v_t)) {  // NaN: not recorded (older layout)
      // As frame_scene: the slip along −sign(v_t) t, the friction force along n − sign(v_t) μ_k t.
      const double s = v_t > 0.0 ? 1.0 : -1.0;
      arrow(0, p_WC, p_WC - kSlipLength * rho * s * t_W);
      arrow(1, p_WC,
            p_WC + kFrictionLength * rho * (n_W - s * slide->mu_kinetic * t_W).normalized());
    }
  }
  // A load's contact forces, as frame_scene draws them.
  const LoadArrows load = load_arrows(model, row, slider);
  for (const auto& [from, to] : load.arrows) arrow(2, from, to);
  j.raw("],[");
  j.raw(a.text());
  j.raw("]");
  if (!load.label.empty()) {
    j.raw(",");
    j.str(load.label);
  }
  j.raw("]");
}

}  // namespace

std::vector<ViewStage> view_stages(const std::string& plan_json, const std::string& file) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(plan_json);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": not JSON (" + e.what() + ")");
  }
  const auto bad = [&](const std::string& what) {
    return InputError(file + ": stage_records" + what);
  };
  std::vector<ViewStage> stages;
  if (!doc.is_object() || !doc.contains("stage_records")) return stages;
  const nlohmann::json& list = doc["stage_records"];
  if (!list.is_array()) throw bad(": not a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& s = list[i];
    const std::string at = "[" + std::to_string(i) + "]";
    if (!s.is_object() || !s.contains("kind") || !s["kind"].is_string() || !s.contains("phases") ||
        !s["phases"].is_array() || s["phases"].size() != 2 || !s["phases"][0].is_number_integer() ||
        !s["phases"][1].is_number_integer())
      throw bad(at + ": expected {kind, phases: [first, last], ended_by, modes}");
    const long long first = s["phases"][0].get<long long>(), last = s["phases"][1].get<long long>();
    if (first < 0 || first > last || last > std::numeric_limits<int>::max())
      throw bad(at + ".phases: expected 0 ≤ first ≤ last, got [" + std::to_string(first) + ", " +
                std::to_string(last) + "]");
    ViewStage stage;
    stage.kind = s["kind"].get<std::string>();
    stage.first_phase = static_cast<int>(first);
    stage.last_phase = static_cast<int>(last);
    if (s.contains("ended_by") && s["ended_by"].is_string())
      stage.words = s["ended_by"].get<std::string>();
    if (s.contains("modes") && s["modes"].is_string()) stage.modes = s["modes"].get<std::string>();
    stages.push_back(std::move(stage));
  }
  return stages;
}

std::vector<std::size_t> view_draw_rows(const std::vector<sim::TrajectoryRow>& rows) {
  std::vector<std::size_t> out;
  if (rows.size() <= kViewDrawRows) {
    for (std::size_t r = 0; r < rows.size(); ++r) out.push_back(r);
    return out;
  }
  // About kViewDrawRows − (phase ends) slots evenly spaced in time; a row is kept when it is
  // the first at or after its slot's time, or a phase's first or last row.
  std::size_t ends = 0;
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (r == 0 || r + 1 == rows.size() || rows[r].phase != rows[r - 1].phase ||
        rows[r].phase != rows[r + 1].phase)
      ++ends;
  const std::size_t slots = kViewDrawRows > ends + 2 ? kViewDrawRows - ends : 2;
  const double t0 = rows.front().t, t1 = rows.back().t;
  const double dt = (t1 - t0) / static_cast<double>(slots - 1);
  double next = t0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const bool end = r == 0 || r + 1 == rows.size() || rows[r].phase != rows[r - 1].phase ||
                     rows[r].phase != rows[r + 1].phase;
    const bool slot = dt > 0.0 && rows[r].t >= next;
    if (end || slot) out.push_back(r);
    // The next slot after this row's time. Where dt is below the spacing of doubles at t,
    // next + dt == next: the next slot is then the next later time.
    while (slot && next <= rows[r].t) {
      const double after = next + dt;
      next = after > next ? after : std::nextafter(rows[r].t, rows[r].t + 1.0);
    }
  }
  return out;
}

std::string view_page(const sim::Scenario& scenario, const std::vector<sim::TrajectoryRow>& rows,
                      const std::vector<ViewStage>& stages) {
  const sim::Model& model = scenario.model;
  if (!model.curve) throw InputError("view: the scenario has no object");
  check_rows(scenario, rows);
  char head[160];
  std::snprintf(head, sizeof head, ", %zu fingers, \xce\xbc = %s", model.fingers.size(),
                format_double(model.mu).c_str());
  const std::string title = model.curve->spec() + head;

  ViewJson j;
  j.raw("{");
  j.key("title");
  j.str(title);
  j.raw(",");
  j.key("load");
  j.raw(model.loads.empty() ? "false," : "true,");
  write_scene_constants(j, model, rows);
  write_timeline(j, scenario, rows, stages);
  write_readout(j, scenario, rows);
  j.key("draw");
  j.raw("[");
  const std::vector<std::size_t> drawn = view_draw_rows(rows);
  for (std::size_t d = 0; d < drawn.size(); ++d) {
    if (d > 0) j.raw(",\n");
    write_draw_row(j, scenario, rows[drawn[d]], drawn[d]);
  }
  j.raw("]}");

  std::string page = kViewPageHead;
  const std::string escaped = html_escape(title);
  const std::string marker = "@TITLE@";
  for (std::size_t at = page.find(marker); at != std::string::npos; at = page.find(marker, at))
    page.replace(at, marker.size(), escaped), at += escaped.size();
  page += j.text();
  page += kViewPageTail;
  return page;
}

std::size_t write_view(const std::filesystem::path& dir, const std::filesystem::path& out) {
  if (!std::filesystem::is_directory(dir))
    throw InputError("DIR '" + dir.string() + "' is not a directory");
  const record::RecordedRun recorded = record::read_run_record(dir);
  std::vector<ViewStage> stages;
  const std::filesystem::path plan = dir / "plan.json";
  if (std::filesystem::exists(plan)) {
    if (!std::filesystem::is_regular_file(plan))
      throw InputError(plan.string() + ": not a regular file");
    std::ifstream in(plan, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) throw InputError(plan.string() + ": cannot be read");
    stages = view_stages(text.str(), plan.string());
    for (std::size_t i = 0; i < stages.size(); ++i)
      if (static_cast<std::size_t>(stages[i].last_phase) >= recorded.scenario.phases.size())
        throw InputError(plan.string() + ": stage_records[" + std::to_string(i) +
                         "].phases: phase " + std::to_string(stages[i].last_phase) +
                         ", but the scenario has " +
                         std::to_string(recorded.scenario.phases.size()) +
                         " phases (the plan and the run disagree)");
  }
  std::string page;
  try {
    page = view_page(recorded.scenario, recorded.rows, stages);
  } catch (const InputError& e) {
    // A row the scenario does not have: named by the file it is in.
    std::string what = e.what();
    for (const std::string_view prefix : {"view: ", "frames: "})
      if (what.starts_with(prefix)) what.erase(0, prefix.size());
    throw InputError((dir / "trajectory.csv").string() + ": " + what);
  }
  write_file_atomic(out, page);
  return page.size();
}

}  // namespace fingergait::figures
