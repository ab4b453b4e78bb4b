// A three-finger trajectory for the trajectory.csv and compare tests, and the helpers both
// use (tests/record/trajectory_csv_test.cpp, compare_test.cpp).
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fingergait/record/trajectory_csv.h"
#include "fingergait/sim/trajectory.h"

namespace fingergait::record::sample {

using namespace fingergait::sim;

constexpr int kFingers = 3;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A three-finger trajectory whose numbers stress the round trip: 17-digit values, -0, a
// subnormal, huge and tiny magnitudes, a finger out of contact, a gait row, inf clearance.
inline Trajectory sample_trajectory() {
  Trajectory tr;
  for (int i = 0; i < 6; ++i) {
    TrajectoryRow r;
    r.t = 0.1 * i + 1e-17 * i;
    r.phase = i < 4 ? 0 : 1;
    r.kind = i < 4 ? PhaseKind::roll : PhaseKind::gait;
    r.X_WO.p = Vec2(0.1 + i / 3.0, -2.0 / 7.0 * i);
    r.X_WO.theta = i == 0 ? -0.0 : std::nextafter(2.0943951023931953, 3.0) * i / 5.0;
    for (int f = 0; f < kFingers; ++f)
      r.q.push_back({-0.7953988301841436 + f + i * 1e-3, 1.5907976603682872 / (i + 1),
                     i == 2 ? 4.9406564584124654e-324 : -1e-300 * (f + 1)});
    for (int f = 0; f < kFingers; ++f) {
      Contact c;
      c.touching = !(i >= 4 && f == 1);
      c.u = 1.5707963267948966 + f * 2.0943951023931953 + i * 0.1;
      c.psi = 0.25;
      r.contacts.push_back(c);
    }
    r.fc = i != 3;
    if (r.fc)
      r.modes = i == 1 ? std::vector<ContactMask>{0b011, 0b110} : std::vector<ContactMask>{0b101};
    r.epsilon = 0.20751433915982234 / (i + 1);
    r.clearance = i == 5 ? kInf : 0.7000000476837158 - i * 0.01;
    r.residual = 7.596885841390481e-16 * (i + 1);
    tr.rows.push_back(r);
  }
  return tr;
}

inline TrajectoryTable table_of(const Trajectory& tr, const std::string& source = "test.csv") {
  return parse_trajectory_csv(trajectory_csv(tr, kFingers), source);
}

inline std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Replaces the cell in `column` of data line `line` (2 = the first row) by `cell`.
inline std::string with_cell(std::string csv, int line, const std::string& column,
                             const std::string& cell) {
  const std::vector<std::string> columns = trajectory_columns(kFingers);
  const std::size_t j =
      static_cast<std::size_t>(std::find(columns.begin(), columns.end(), column) - columns.begin());
  std::size_t start = 0;
  for (int l = 1; l < line; ++l) start = csv.find('\n', start) + 1;
  for (std::size_t k = 0; k < j; ++k) start = csv.find(',', start) + 1;
  const std::size_t end = csv.find_first_of(",\n", start);
  return csv.replace(start, end - start, cell);
}

}  // namespace fingergait::record::sample
