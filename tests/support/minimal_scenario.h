// The smallest valid scenario of the record and plan tests, and the one edit they make of it.
// Header-only: the tests that use it link record or plan alone.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace fingergait::test_support {

// Two fingers on the ellipse (4, 2.5) holding it at u = π and 0, a 24° roll and a gait of
// finger 2. Tests that edit it rely on its line numbers: line 1 object, 2 mu, 5-8 fingers, 10
// pose, 12-13 initial fingers, 15-16 phases.
inline const std::string kMinimalScenario = R"(object: ellipse:4,2.5
mu: 0.3
hand:
  fingers:
    - base: [-9, 0, 0]
      links: [3, 2.5, 1.5]
    - base: [9, 0, 180]
      links: [3, 2.5, 1.5]
initial:
  pose: [0, 0, 0]
  fingers:
    - contact: {u: 3.14159, phi3_deg: 0}
    - contact: {u: 0, phi3_deg: 180}
phases:
  - roll: {rotation_deg: 24}
  - gait: {finger: 2, u: 0.5, phi3_deg: 170}
)";

// `text` with the first `from` replaced by `to`; a test fails (non-fatally) when `from` is
// not in it.
inline std::string edited(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// kMinimalScenario with its phases replaced by `tail` (a `phases:` block, a task's `goal:`, …).
inline std::string minimal_scenario_with(const std::string& tail) {
  return edited(kMinimalScenario, kMinimalScenario.substr(kMinimalScenario.find("phases:")), tail);
}

}  // namespace fingergait::test_support
