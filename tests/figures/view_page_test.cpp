// view.html's data (figures/view_page.h), without a browser: the geometry it holds for a row
// is the frames' (forward kinematics, the contact points, the pose), every row is in the
// readout, the same run gives the same bytes, the page stays under 2 MB for the 120°
// example, strings are escaped (a points file named like a closing script tag), rows that
// do not match the scenario are refused, plan.json's stages are read, and the drawn rows of
// a long run keep every phase's ends. view_browser_test.cpp opens the page in Chromium.
#include "fingergait/figures/view_page.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fingergait/core/curve.h"
#include "fingergait/core/error.h"
#include "fingergait/figures/frame_scene.h"
#include "fingergait/sim/hand.h"
#include "fingergait/sim/load.h"
#include "fingergait/sim/simulator.h"
#include "support/example_run.h"

namespace fingergait::figures {
namespace {

using test_support::example_run;

// The page's data: the JSON between its data script's tags.
nlohmann::json page_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"fg-data\">";
  const std::size_t a = page.find(open);
  EXPECT_NE(a, std::string::npos);
  const std::size_t b = page.find("</script>", a);
  return nlohmann::json::parse(page.substr(a + open.size(), b - a - open.size()));
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ViewPage, HoldsTheFramesGeometryForEveryDrawnRowAndEveryRowInTheReadout) {
  const auto& ex = example_run();
  const std::vector<sim::TrajectoryRow>& rows = ex.result.trajectory.rows;
  const std::string page = view_page(ex.scenario, rows, {});
  EXPECT_LE(page.size(), 2'000'000u);
  EXPECT_EQ(page, view_page(ex.scenario, rows, {}));  // byte for byte
  const nlohmann::json d = page_data(page);
  ASSERT_EQ(d["t"].size(), rows.size());
  ASSERT_EQ(d["epsilon"].size(), rows.size());
  const std::vector<std::size_t> drawn = view_draw_rows(rows);
  ASSERT_EQ(d["draw"].size(), drawn.size());
  EXPECT_EQ(drawn.size(), rows.size());  // 2578 rows: all drawn, under kViewDrawRows
  const sim::Model& model = ex.scenario.model;
  for (std::size_t k = 0; k < drawn.size(); k += 97) {
    const nlohmann::json& g = d["draw"][k];
    const sim::TrajectoryRow& row = rows[drawn[k]];
    ASSERT_EQ(g[0].get<std::size_t>(), drawn[k]);
    EXPECT_NEAR(g[1][0].get<double>(), row.X_WO.p.x(), 1e-5 * std::max(1.0, row.X_WO.p.norm()));
    EXPECT_NEAR(g[1][2].get<double>(), row.X_WO.theta, 1e-5);
    EXPECT_NEAR(d["t"][drawn[k]].get<double>(), row.t, 1e-9 * std::max(1.0, row.t));
    for (std::size_t i = 0; i < model.fingers.size(); ++i) {
      const sim::FingerKinematics fk = sim::forward_kinematics(model.fingers[i], row.q[i]);
      for (std::size_t j = 0; j < 4; ++j) {
        // Six significant digits.
        EXPECT_NEAR(g[2][9 * i + 1 + 2 * j].get<double>(), fk.joints[j].x(),
                    1e-5 * std::max(1.0, std::abs(fk.joints[j].x())));
        EXPECT_NEAR(g[2][9 * i + 2 + 2 * j].get<double>(), fk.joints[j].y(),
                    1e-5 * std::max(1.0, std::abs(fk.joints[j].y())));
      }
    }
    // The contacts in touch, each at X_WO p_O(u).
    std::size_t c = 0;
    for (std::size_t i = 0; i < row.contacts.size(); ++i) {
      if (!row.contacts[i].touching) continue;
      const Vec2 p = transform(row.X_WO, model.curve->point(row.contacts[i].u));
      EXPECT_NEAR(g[3][7 * c + 1].get<double>(), p.x(), 1e-5 * std::max(1.0, std::abs(p.x())));
      EXPECT_NEAR(g[3][7 * c + 2].get<double>(), p.y(), 1e-5 * std::max(1.0, std::abs(p.y())));
      ++c;
    }
    EXPECT_EQ(g[3].size(), 7 * c);
  }
  // The frames' colours.
  EXPECT_EQ(d["colors"]["objectFill"], "#b8cce6");
  EXPECT_EQ(d["colors"]["fingerActive"], "#f59433");
}

TEST(ViewPage, DrawsALoadsContactForcesAndPlotsItsGripForce) {
  sim::Scenario sc = example_run().scenario;
  sim::Load gravity;
  gravity.gravity = Vec2(0.0, -9.81);
  gravity.mass = 1.0;
  sc.model.loads = {gravity};
  const sim::RunResult run = sim::run_scenario(sc);
  ASSERT_FALSE(run.failure);
  const std::vector<sim::TrajectoryRow>& rows = run.trajectory.rows;
  const nlohmann::json d = page_data(view_page(sc, rows, {}));
  ASSERT_TRUE(d["load"].get<bool>());
  ASSERT_EQ(d["grip"].size(), rows.size());
  ASSERT_TRUE(rows[5].grip_force.has_value());
  EXPECT_NEAR(d["grip"][5].get<double>(), *rows[5].grip_force, 1e-5 * *rows[5].grip_force);
  // Row 5: fingers 1 and 2 hold, two arrows in the load's colour (2), the longer kLoadLength ρ.
  const nlohmann::json& arrows = d["draw"][5][4];
  int loads = 0;
  double longest = 0.0;
  for (std::size_t a = 0; a + 4 < arrows.size(); a += 5) {
    if (arrows[a].get<int>() != 2) continue;
    ++loads;
    longest =
        std::max(longest, std::hypot(arrows[a + 3].get<double>() - arrows[a + 1].get<double>(),
                                     arrows[a + 4].get<double>() - arrows[a + 2].get<double>()));
  }
  EXPECT_EQ(loads, 2);
  EXPECT_NEAR(longest, kLoadLength * sc.model.curve->max_radius(), 1e-4);
  // The label's load text, the frames' own: "load 1: largest force F".
  ASSERT_EQ(d["draw"][5].size(), 6u);
  const std::string text = d["draw"][5][5].get<std::string>();
  EXPECT_EQ(text, load_label(load_forces(sc.model, rows[5])));
  EXPECT_EQ(text.rfind("load 1: largest force ", 0), 0u) << text;
  // Without a load, no text.
  const nlohmann::json bare =
      page_data(view_page(example_run().scenario, example_run().result.trajectory.rows, {}));
  EXPECT_EQ(bare["draw"][5].size(), 5u);
}

TEST(ViewPage, EscapesEveryStringItHolds) {
  const auto& ex = example_run();
  sim::Scenario sc = ex.scenario;
  // The ellipse as a spline through its points, from a file named to break out of the page.
  std::vector<Vec2> pts;
  for (int k = 0; k < 64; ++k) pts.push_back(sc.model.curve->point(kTwoPi * k / 64));
  const std::string evil = "</script><script>alert('x')</script>&\xe2\x80\xa8\"";
  sc.model.curve = make_point_spline(pts, evil);
  const std::string page = view_page(sc, ex.result.trajectory.rows, {{"roll", 0, 0, evil, "12"}});
  EXPECT_EQ(count(page, "</script"), 2);  // the data's and the code's
  EXPECT_EQ(count(page, "<script"), 2);
  EXPECT_EQ(page.find("\xe2\x80\xa8"), std::string::npos);
  EXPECT_NE(page.find("&lt;/script&gt;&lt;script&gt;alert(&#39;x&#39;)"), std::string::npos);
  const nlohmann::json d = page_data(page);
  EXPECT_EQ(d["title"].get<std::string>().find("points:" + evil), 0u);
  EXPECT_EQ(d["stages"][0]["words"], evil);
}

TEST(ViewPage, RefusesRowsTheScenarioDoesNotHave) {
  const auto& ex = example_run();
  std::vector<sim::TrajectoryRow> rows = ex.result.trajectory.rows;
  rows[5].phase = 99;
  EXPECT_THROW(view_page(ex.scenario, rows, {}), InputError);
  rows[5].phase = 1;  // a gait in the scenario
  rows[5].kind = sim::PhaseKind::roll;
  EXPECT_THROW(view_page(ex.scenario, rows, {}), InputError);
  rows = ex.result.trajectory.rows;
  rows[7].q.pop_back();
  EXPECT_THROW(view_page(ex.scenario, rows, {}), InputError);
  EXPECT_THROW(view_page(ex.scenario, {}, {}), InputError);
}

TEST(ViewPage, ReadsAPlansStages) {
  const std::vector<ViewStage> s = view_stages(
      R"({"stage_records": [{"kind": "roll", "phases": [0, 0], "ended_by": "end", "modes": "12"},
          {"kind": "regrasp", "phases": [1, 3], "ended_by": "place 3, move 1, park 3",
           "modes": "12 23"}]})",
      "plan.json");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].first_phase, 1);
  EXPECT_EQ(s[1].last_phase, 3);
  EXPECT_EQ(s[1].words, "place 3, move 1, park 3");
  EXPECT_TRUE(view_stages("{}", "plan.json").empty());
  EXPECT_THROW(view_stages("{", "plan.json"), InputError);
  EXPECT_THROW(view_stages(R"({"stage_records": [{"kind": 1}]})", "plan.json"), InputError);
  // Phases that are no int, or backwards: refused, not wrapped.
  for (const char* phases : {"[0, 4000000000]", "[-1, 2]", "[3, 2]"}) {
    const std::string text =
        std::string(R"({"stage_records": [{"kind": "roll", "phases": )") + phases + "}]}";
    EXPECT_THROW(view_stages(text, "plan.json"), InputError) << phases;
  }
}

TEST(ViewPage, DrawsAboutKViewDrawRowsOfALongRunWithEveryPhasesEnds) {
  std::vector<sim::TrajectoryRow> rows(3 * kViewDrawRows);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    rows[r].t = 0.001 * static_cast<double>(r);
    rows[r].phase = static_cast<int>(r / 1000);
  }
  const std::vector<std::size_t> drawn = view_draw_rows(rows);
  EXPECT_LE(drawn.size(), kViewDrawRows + 2);
  EXPECT_GE(drawn.size(), kViewDrawRows * 99 / 100);
  EXPECT_EQ(drawn.front(), 0u);
  EXPECT_EQ(drawn.back(), rows.size() - 1);
  for (std::size_t r = 999; r + 1 < rows.size(); r += 1000) {
    EXPECT_TRUE(std::binary_search(drawn.begin(), drawn.end(), r)) << r;
    EXPECT_TRUE(std::binary_search(drawn.begin(), drawn.end(), r + 1)) << r + 1;
  }
  for (std::size_t k = 1; k < drawn.size(); ++k) {
    EXPECT_LT(drawn[k - 1], drawn[k]);
  }
}

// A run whose time span is below the spacing of doubles per slot: the slots cannot advance
// by dt, and the rows drawn are still a finite choice (this once never returned).
TEST(ViewPage, DrawsARunOfATimeSpanBelowTheSlotsSpacing) {
  std::vector<sim::TrajectoryRow> rows(kViewDrawRows + 2);
  for (sim::TrajectoryRow& r : rows) r.t = 1.0;
  rows.back().t = std::nextafter(1.0, 2.0);
  const std::vector<std::size_t> drawn = view_draw_rows(rows);
  ASSERT_GE(drawn.size(), 2u);
  EXPECT_LE(drawn.size(), 3u);
  EXPECT_EQ(drawn.front(), 0u);
  EXPECT_EQ(drawn.back(), rows.size() - 1);
}

}  // namespace
}  // namespace fingergait::figures
