// Tests record/src/summary.cpp: summary.json written and read back through its field tables
// (byte for byte, a failure and an infinite clearance included), the key order of the file,
// and refusals that name the field.
#include "fingergait/record/summary.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <string>

#include "fingergait/core/error.h"
#include "fingergait/record/scenario_yaml.h"
#include "support/test_paths.h"

namespace fingergait::record {
namespace {

using namespace fingergait::sim;  // the scenarios and trajectories the files hold

Scenario circle_roll() {
  return load_scenario((std::filesystem::path(FINGERGAIT_SOURCE_DIR) / "scenarios/circle_roll.yaml")
                           .lexically_normal()
                           .string());
}

std::string refusal(const std::string& text) {
  try {
    parse_summary_json(text, "summary.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Summary, RoundTripsByteForByte) {
  const Scenario sc = circle_roll();
  const RunResult run = run_scenario(sc);
  ASSERT_FALSE(run.failure);
  const RunSummary s = run_summary(sc, run, 0.25);
  const std::string text = summary_json(s);
  const RunSummary back = parse_summary_json(text, "summary.json");
  EXPECT_EQ(summary_json(back), text);
  EXPECT_EQ(back.object, "circle:2");
  EXPECT_EQ(back.fingers.size(), 2u);
  EXPECT_EQ(back.rows, run.trajectory.rows.size());
  EXPECT_EQ(back.phases.size(), 1u);
  EXPECT_EQ(back.phases[0].kind, "roll");
  EXPECT_FALSE(back.phases[0].finger);
  ASSERT_TRUE(back.phases[0].rotation);
  EXPECT_EQ(*back.phases[0].rotation, run.trajectory.phases[0].rotation);
  EXPECT_EQ(back.wall_s, 0.25);
  EXPECT_FALSE(back.failure);
  // The keys in the documented order.
  std::size_t at = 0;
  for (const char* key :
       {"\"object\"", "\"mu\"", "\"fingers\"", "\"phases\"", "\"final_theta\"", "\"steps\"",
        "\"rhs_evals\"", "\"events\"", "\"max_residual\"", "\"min_clearance\"", "\"wall_s\"",
        "\"rows\"", "\"clearance_queries\"", "\"curve_deviation\"", "\"frames\"", "\"failure\""}) {
    const std::size_t next = text.find(key, at);
    ASSERT_NE(next, std::string::npos) << key;
    at = next;
  }
}

TEST(Summary, AFailureAGaitAndAnInfiniteClearanceRoundTrip) {
  RunSummary s;
  s.object = "ellipse:4,2.5";
  s.mu = 0.3;
  s.fingers.push_back({{1, 2, 0.5}, {3, 3, 1.5}, 0.3, 0.7});
  RunSummary::Phase gait;
  gait.kind = "gait";
  gait.t_start = 1.0;
  gait.t_end = 1.5;
  gait.finger = 3;
  gait.stopped_by = "end";
  s.phases.push_back(gait);
  s.min_clearance = std::numeric_limits<double>::infinity();
  s.failure = RunSummary::Failure{1.25, 0, "gait of finger 3: …", "interference"};
  const std::string text = summary_json(s);
  EXPECT_NE(text.find("\"min_clearance\": null"), std::string::npos) << text;
  EXPECT_EQ(text.find("\"rotation\""), std::string::npos);  // a gait has none
  const RunSummary back = parse_summary_json(text, "summary.json");
  EXPECT_EQ(summary_json(back), text);
  ASSERT_TRUE(back.failure);
  EXPECT_EQ(back.failure->kind, "interference");
  EXPECT_EQ(back.phases[0].finger, 3);
  EXPECT_EQ(back.min_clearance, std::numeric_limits<double>::infinity());
}

TEST(Summary, RefusesNamingTheField) {
  const Scenario sc = circle_roll();
  const std::string good = summary_json(run_summary(sc, run_scenario(sc), 0.0));
  const auto edited = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const std::size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  EXPECT_EQ(refusal("{"), refusal("{"));  // deterministic
  EXPECT_NE(refusal("{").find("summary.json: not valid JSON"), std::string::npos);
  EXPECT_EQ(refusal("[1]"), "summary.json: expected a JSON object");
  EXPECT_EQ(refusal(edited("\"rows\"", "\"row_count\"")), "summary.json: rows: missing");
  EXPECT_EQ(refusal(edited("\"t_end\": ", "\"t_end\": \"soon\", \"was\": ")),
            "summary.json: phases[0].t_end: expected a number");
  EXPECT_EQ(refusal(edited("\"link_width\"", "\"colour\": 1, \"link_width\"")),
            "summary.json: fingers[0].colour: not a field of summary.json");
  EXPECT_EQ(refusal(edited("\"steps\": ", "\"steps\": 0.5, \"x\": ")),
            "summary.json: steps: expected an integer");
  EXPECT_NE(refusal(edited("\"base\": [", "\"base\": [1, "))
                .find("fingers[0].base: expected a list of 3"),
            std::string::npos);
  EXPECT_THROW(read_summary_json("/nonexistent/summary.json"), InputError);
}

}  // namespace
}  // namespace fingergait::record
