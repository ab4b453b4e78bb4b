// view.html: a run as one self-contained web page that plays it (`fingergait view`, written
// by `run` and `plan` unless --no-view, and by the Python package's Run.write and view).
//
// The page holds its data and its code inline (no external script, font or image, no network
// request; it works from file://) and draws on 2-D canvases: the scene as the frames draw it
// (frame_scene.h: the same colours, sizes and conventions), play/pause, speed, a timeline of
// the phases (and a plan's stages), ε(t), the clearance and a load's grip force with a cursor,
// the contacts' path in C₃ as three u-panels, and a readout of the row. `view.html#t=4.231`
// opens at the last row at or before that time, `#row=N` at row N (from 0); `&frame` shows
// the scene alone, filling the window, mapped as the renderer maps a frame (render/scene.h:
// pixel_map), for screenshots.
//
// The page does no kinematics: the program computes the world coordinates of every body for
// every drawn row with the frames' code (sim::forward_kinematics, the curve's points and
// normals at the contacts, sim::load_report, fit_view, object_outline), and the page only
// places the object's outline (given once, in O) at each row's pose X_WO. Every row is in
// the readout; the drawn rows are view_draw_rows's, all of them up to kViewDrawRows. Numbers
// are written with a fixed number of significant digits, so that one run gives one page,
// byte for byte. Every string in the page is escaped for its place (HTML text, or JSON in a
// script element, where <, >, &, U+2028 and U+2029 are written as \u escapes).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "fingergait/sim/scenario.h"
#include "fingergait/sim/trajectory.h"

namespace fingergait::figures {

// At most this many rows are drawn (the scene's geometry); the readout has every row.
inline constexpr std::size_t kViewDrawRows = 5000;

// A stage of a plan (plan.json's stage_records): its kind ("roll", "regrasp"), the phases
// it spans and its words (what ended a roll, a re-grasp's gaits: "place 3, move 1, park 3"),
// and the FC modes it ends in.
struct ViewStage {
  std::string kind;
  int first_phase = 0;
  int last_phase = 0;
  std::string words;
  std::string modes;
};

// The stages of plan.json's text (`file` names it in errors). Throws InputError when the
// text is not JSON or its stage_records are not a list of {kind, phases: [a, b], ended_by,
// modes}.
std::vector<ViewStage> view_stages(const std::string& plan_json, const std::string& file);

// The indices of the rows whose geometry the page holds, in order: every row when there are
// at most kViewDrawRows, else about kViewDrawRows evenly spaced in time, always with the
// first and the last row of each phase.
std::vector<std::size_t> view_draw_rows(const std::vector<sim::TrajectoryRow>& rows);

// The page of `rows` of `scenario` (with `stages`, a plan's, or none). Its heading names the
// object (the curve's spec), the fingers and μ, never a path, so that a run's page does not
// depend on where it was written. Throws InputError when a row does not match the scenario
// (its finger count, its phase not one of the scenario's or of another kind, a slide row's
// slide: frame_scene.h's row_slide) or there are no rows.
std::string view_page(const sim::Scenario& scenario, const std::vector<sim::TrajectoryRow>& rows,
                      const std::vector<ViewStage>& stages);

// Reads DIR/scenario.yaml, DIR/trajectory.csv (record/run_record.h: read_run_record) and,
// where present, DIR/plan.json, and writes the page to `out` atomically (core/io.h); returns
// the number of bytes written. Throws InputError for
// a bad or missing input (nothing is then written) or an unwritable `out`.
std::size_t write_view(const std::filesystem::path& dir, const std::filesystem::path& out);

// The page's script and style (view_page_html.cpp): the HTML before the data and after it.
extern const char* const kViewPageHead;
extern const char* const kViewPageTail;

}  // namespace fingergait::figures
