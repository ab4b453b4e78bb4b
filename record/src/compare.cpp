#include "fingergait/record/compare.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

#include "fingergait/core/error.h"
#include "fingergait/core/io.h"

namespace fingergait::record {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Row times closer than this (relative to the time, at least 1 s) are one node of an
// interpolant.
constexpr double kSameTime = 1e-10;

}  // namespace

const Tolerance* CompareTolerances::of(ColumnKind k) const {
  switch (k) {
    case ColumnKind::time:
      return &time;
    case ColumnKind::pose:
      return &pose;
    case ColumnKind::joint:
      return &joint;
    case ColumnKind::parameter:
      return &parameter;
    case ColumnKind::epsilon:
      return &epsilon;
    case ColumnKind::clearance:
      return &clearance;
    case ColumnKind::residual:
      return &residual;
    case ColumnKind::slip:
      return &slip;
    case ColumnKind::holding_force:
      return &holding_force;
    case ColumnKind::mu_critical:
      return &mu_critical;
    case ColumnKind::grip_force:
    case ColumnKind::torque:
      return &load;
    case ColumnKind::phase:
    case ColumnKind::kind:
    case ColumnKind::contact:
    case ColumnKind::fc:
    case ColumnKind::modes:
      return nullptr;
  }
  return nullptr;
}

CompareTolerances CompareTolerances::scaled(double s) const {
  if (!(s >= 0.0) || !std::isfinite(s))
    throw InputError("tolerance scale: expected a finite number >= 0, got " + format_double(s));
  CompareTolerances c = *this;
  for (Tolerance* t : {&c.time, &c.pose, &c.joint, &c.parameter, &c.slip, &c.epsilon, &c.clearance,
                       &c.residual, &c.holding_force, &c.mu_critical, &c.load}) {
    t->abs *= s;
    t->rel *= s;
    t->floor *= s;
  }
  return c;
}

namespace {

// A run of rows with the same discrete state (phase, kind, contacts, fc, modes): between two
// events. Rows [first, last].
struct Segment {
  std::size_t first = 0, last = 0;
};

bool discrete(ColumnKind k) {
  return k == ColumnKind::phase || k == ColumnKind::kind || k == ColumnKind::contact ||
         k == ColumnKind::fc || k == ColumnKind::modes;
}

// The first discrete column (in column order) where row ra of a and row rb of b differ, or npos.
std::size_t state_difference(const TrajectoryTable& a, std::size_t ra, const TrajectoryTable& b,
                             std::size_t rb) {
  for (std::size_t j = 0; j < a.columns.size(); ++j)
    if (discrete(a.kinds[j]) && a.rows[ra][j].text != b.rows[rb][j].text) return j;
  return TrajectoryTable::npos;
}

// The phase around a segment: the rows of the same phase number.
Segment phase_of(const TrajectoryTable& t, const Segment& s) {
  Segment p = s;
  const std::string& phase = t.rows[s.first][1].text;
  while (p.first > 0 && t.rows[p.first - 1][1].text == phase) --p.first;
  while (p.last + 1 < t.rows.size() && t.rows[p.last + 1][1].text == phase) ++p.last;
  return p;
}

std::vector<Segment> segments_of(const TrajectoryTable& t) {
  std::vector<Segment> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (r == 0 || state_difference(t, r - 1, t, r) != TrajectoryTable::npos)
      out.push_back({r, r});
    else
      out.back().last = r;
  }
  return out;
}

double time_of(const TrajectoryTable& t, std::size_t r) { return t.rows[r][0].value; }

// The value of column j of segment s at time `at` (within the segment's span): the
// interpolant of compare.h, through the rows of distinct times nearest `at`. A parameter u is
// unwrapped across 2π on the way.
double interpolate(const TrajectoryTable& t, const Segment& s, std::size_t j, double at,
                   bool smooth) {
  // The rows of distinct times, in order: of rows closer than kSameTime (a root located
  // and the step just after it), the last.
  FINGERGAIT_ASSERT(s.first <= s.last && s.last < t.rows.size() && j < t.kinds.size());
  std::vector<std::size_t> nodes;
  for (std::size_t r = s.first; r <= s.last; ++r) {
    if (!nodes.empty() && time_of(t, r) - time_of(t, nodes.back()) <=
                              kSameTime * std::max(1.0, std::abs(time_of(t, r))))
      nodes.back() = r;
    else
      nodes.push_back(r);
  }
  const auto after = std::upper_bound(nodes.begin(), nodes.end(), at,
                                      [&](double x, std::size_t r) { return x < time_of(t, r); });
  const std::size_t i =
      after == nodes.begin() ? 0 : static_cast<std::size_t>(after - nodes.begin()) - 1;
  if (time_of(t, nodes[i]) == at || nodes.size() == 1) return t.rows[nodes[i]][j].value;
  // The stencil: kStencil nodes about [i, i + 1] (2 for a linear one), inside the segment.
  const std::size_t want = smooth ? std::min<std::size_t>(6, nodes.size()) : 2;
  std::size_t lo = i + 1 >= want / 2 ? i + 1 - want / 2 : 0;
  if (lo + want > nodes.size()) lo = nodes.size() - want;
  FINGERGAIT_ASSERT(want >= 2 && lo + want <= nodes.size() && lo <= i);
  // Angles modulo 2π: a contact's u, and a joint, which a gait's path may carry across ±π.
  const bool wrap = t.kinds[j] == ColumnKind::parameter || t.kinds[j] == ColumnKind::joint;
  const double ref = t.rows[nodes[lo]][j].value;
  double value = 0.0;
  for (std::size_t k = lo; k < lo + want; ++k) {
    double w = 1.0;
    const double tk = time_of(t, nodes[k]);
    for (std::size_t m = lo; m < lo + want; ++m)
      if (m != k) w *= (at - time_of(t, nodes[m])) / (tk - time_of(t, nodes[m]));
    double y = t.rows[nodes[k]][j].value;
    if (wrap) y = ref + std::remainder(y - ref, kTwoPi);
    value += w * y;
  }
  return value;
}

// The value of column j of segment s at time `at` within its span, by the rule of
// compare.h: a roll's state (pose, joints, u) is smooth across its events (a contact mode
// that changes changes no rate), so it is interpolated over the whole roll; the kinked
// minima and everything in a gait linearly within the segment.
double value_in(const TrajectoryTable& t, const Segment& s, std::size_t j, double at) {
  const ColumnKind k = t.kinds[j];
  const bool state = k == ColumnKind::pose || k == ColumnKind::joint ||
                     k == ColumnKind::parameter || k == ColumnKind::slip;
  const bool smooth = state && t.rows[s.first][2].text != "gait";
  return smooth ? interpolate(t, phase_of(t, s), j, at, true) : interpolate(t, s, j, at, false);
}

// The group of a continuous column kind, for the report.
const char* group_of(ColumnKind k) {
  switch (k) {
    case ColumnKind::pose:
      return "pose";
    case ColumnKind::joint:
      return "joints";
    case ColumnKind::parameter:
      return "u";
    case ColumnKind::epsilon:
      return "epsilon";
    case ColumnKind::clearance:
      return "clearance";
    case ColumnKind::residual:
      return "residual";
    case ColumnKind::slip:
      return "slip";
    case ColumnKind::holding_force:
      return "holding_force";
    case ColumnKind::mu_critical:
      return "mu_critical";
    case ColumnKind::grip_force:
    case ColumnKind::torque:
      return "load";
    default:
      return "events";
  }
}

// The columns with a cell not recorded in a or in b, in column order.
std::vector<std::string> not_recorded(const TrajectoryTable& a, const TrajectoryTable& b) {
  std::vector<std::string> out;
  const auto has_unrecorded = [](const TrajectoryTable& t, std::size_t j) {
    return std::any_of(t.rows.begin(), t.rows.end(),
                       [&](const std::vector<Cell>& row) { return !row[j].recorded(); });
  };
  for (std::size_t j = 0; j < a.columns.size(); ++j)
    if (has_unrecorded(a, j) || has_unrecorded(b, j)) out.push_back(a.columns[j]);
  return out;
}

}  // namespace

double interpolate_at(const TrajectoryTable& table, std::size_t column, double t) {
  if (column >= table.columns.size() || table.rows.empty())
    throw std::invalid_argument("interpolate_at: no such column or no rows");
  const auto outside = [&] {
    return std::invalid_argument("interpolate_at: t = " + format_double(t) +
                                 " is outside the trajectory's segments");
  };
  // The first row at or after t; before it, when t falls between two rows of one segment.
  const auto at_or_after =
      std::lower_bound(table.rows.begin(), table.rows.end(), t,
                       [](const std::vector<Cell>& row, double x) { return row[0].value < x; });
  if (at_or_after == table.rows.end()) throw outside();
  std::size_t r = static_cast<std::size_t>(at_or_after - table.rows.begin());
  if (time_of(table, r) > t) {
    if (r == 0 || state_difference(table, r - 1, table, r) != TrajectoryTable::npos)
      throw outside();
    --r;
  }
  // Its segment.
  Segment s{r, r};
  while (s.first > 0 && state_difference(table, s.first - 1, table, r) == TrajectoryTable::npos)
    --s.first;
  while (s.last + 1 < table.rows.size() &&
         state_difference(table, s.last + 1, table, r) == TrajectoryTable::npos)
    ++s.last;
  return value_in(table, s, column, t);
}

namespace {

// One comparison of compare_trajectories (compare.h), in the order it reports: the events
// (the segments' order, states and start times), the ends, then the continuous columns. It
// keeps the earliest difference and each group's largest deviation within tolerance.
class Comparer {
 public:
  Comparer(const TrajectoryTable& a, const TrajectoryTable& b, const CompareTolerances& tolerances)
      : a_(a), b_(b), tol_(tolerances), sa_(segments_of(a)), sb_(segments_of(b)) {}

  Comparison run(Comparison c) {
    c.events = std::max(sa_.size(), sb_.size());
    const std::size_t common = std::min(sa_.size(), sb_.size());
    const std::size_t matched = compare_events(common);
    if (matched == common) compare_ends(common);
    compare_rows(a_, sa_, b_, sb_, true, matched);
    compare_rows(b_, sb_, a_, sa_, false, matched);
    return finish(std::move(c));
  }

 private:
  // A deviation within tolerance, kept when it is its group's largest (the first of equals).
  void note(const char* group, double deviation, double tolerance, double t, std::size_t row,
            const std::string& column, bool below_floor = false) {
    const double ratio = tolerance > 0.0 ? deviation / tolerance : 0.0;
    auto it = std::find_if(groups_.begin(), groups_.end(),
                           [&](const GroupDeviation& g) { return g.group == group; });
    const GroupDeviation here{group, deviation, ratio, t, row, column, tolerance, below_floor};
    if (it == groups_.end()) {
      groups_.push_back(here);
      return;
    }
    // A cell above its floor outweighs any below it; among cells of one kind, the larger.
    if (below_floor == it->below_floor ? deviation > it->largest : it->below_floor) *it = here;
  }
  // The earliest difference wins; at equal times, the earlier column.
  void part(CellDeviation d) {
    if (!first_ || d.t < first_->t || (d.t == first_->t && d.column < first_->column))
      first_ = std::move(d);
  }

  // Events: the segments must follow each other in the same order and states, each starting
  // at the same time within the time tolerance. Returns how many segments matched.
  std::size_t compare_events(std::size_t common) {
    const double t_tol = tol_.time.abs;
    for (std::size_t k = 0; k < common; ++k) {
      const std::size_t ra = sa_[k].first, rb = sb_[k].first;
      const double ta = time_of(a_, ra), tb = time_of(b_, rb);
      const std::size_t j = state_difference(a_, ra, b_, rb);
      if (j == TrajectoryTable::npos && std::abs(ta - tb) > t_tol) {
        // The same event at two times.
        CellDeviation d;
        d.event = true;
        d.t = std::min(ta, tb);
        d.row = ta <= tb ? ra : rb;
        d.column = 0;
        d.column_name = a_.columns[0];
        d.a = a_.rows[ra][0].text;
        d.b = b_.rows[rb][0].text;
        d.deviation = std::abs(ta - tb);
        d.tolerance = t_tol;
        part(d);
        return k;
      }
      if (j != TrajectoryTable::npos) {
        parted_states(ra, rb, j);
        return k;
      }
      if (k > 0) note("events", std::abs(ta - tb), t_tol, std::min(ta, tb), ra, a_.columns[0]);
    }
    return common;
  }
  // Another event, or one the other has not (column j differs at the segments' starts ra,
  // rb): they part where the earlier of the two segments starts, the other trajectory being
  // in its own state at that time.
  void parted_states(std::size_t ra, std::size_t rb, std::size_t j) {
    const double ta = time_of(a_, ra), tb = time_of(b_, rb);
    const bool a_first = ta <= tb;
    const double t = a_first ? ta : tb;
    const TrajectoryTable& other = a_first ? b_ : a_;
    const std::size_t r = a_first ? ra : rb;
    std::size_t ro = 0;  // the other's row at time t: the last at or before it
    for (std::size_t q = 0; q < other.rows.size() && time_of(other, q) <= t; ++q) ro = q;
    const std::size_t col = state_difference(a_first ? a_ : b_, r, other, ro);
    CellDeviation d;
    d.exact = true;
    d.event = true;
    d.t = t;
    d.row = r;
    d.column = col == TrajectoryTable::npos ? j : col;
    d.column_name = a_.columns[d.column];
    d.a = a_.rows[a_first ? r : ro][d.column].text;
    d.b = b_.rows[a_first ? ro : r][d.column].text;
    part(d);
  }
  // One ends first: the first row of the longer beyond the shorter's end (and its tolerance).
  void compare_ends(std::size_t common) {
    if (a_.rows.empty() || b_.rows.empty()) {  // a run that failed before its first row
      if (!a_.rows.empty() || !b_.rows.empty()) missing_row(a_.rows.empty() ? b_ : a_, 0);
      return;
    }
    const double t_tol = tol_.time.abs;
    const double end_a = time_of(a_, a_.rows.size() - 1), end_b = time_of(b_, b_.rows.size() - 1);
    if (sa_.size() == sb_.size() && std::abs(end_a - end_b) <= t_tol) {
      note("events", std::abs(end_a - end_b), t_tol, std::min(end_a, end_b), a_.rows.size() - 1,
           a_.columns[0]);
      return;
    }
    const bool a_longer = sa_.size() != sb_.size() ? sa_.size() > sb_.size() : end_a > end_b;
    const TrajectoryTable& longer = a_longer ? a_ : b_;
    const double end = a_longer ? end_b : end_a;
    std::size_t r = 0;
    while (r < longer.rows.size() && time_of(longer, r) <= end + t_tol &&
           !(sa_.size() != sb_.size() && r >= (a_longer ? sa_ : sb_)[common].first))
      ++r;
    missing_row(longer, r);
  }
  // Row r of `longer` (a_ or b_) has none in the other.
  void missing_row(const TrajectoryTable& longer, std::size_t r) {
    CellDeviation d;
    d.missing_row = true;
    d.event = true;
    d.row = r;
    d.column = a_.columns.size();
    d.t = time_of(longer, r);
    (&longer == &a_ ? d.a : d.b) = longer.rows[r][0].text;
    part(d);
  }

  // Continuous columns at every row time of x, y interpolated in the same segment; only the
  // `matched` segments both have in the same order are compared.
  void compare_rows(const TrajectoryTable& x, const std::vector<Segment>& sx,
                    const TrajectoryTable& y, const std::vector<Segment>& sy, bool x_is_a,
                    std::size_t matched) {
    for (std::size_t k = 0; k < matched; ++k) {
      const double y0 = time_of(y, sy[k].first), y1 = time_of(y, sy[k].last);
      for (std::size_t r = sx[k].first; r <= sx[k].last; ++r) {
        const double t = time_of(x, r);
        if (t < y0 || t > y1) continue;  // within the time tolerance of an event
        for (std::size_t j = 0; j < x.columns.size(); ++j)
          if (!compare_cell(x, r, y, sy[k], j, x_is_a)) break;  // the earliest column of this row
        if (first_ && first_->t <= t) break;                    // later rows cannot part earlier
      }
    }
  }
  // Cell (r, j) of x against y interpolated at its time in segment s: false where they part.
  bool compare_cell(const TrajectoryTable& x, std::size_t r, const TrajectoryTable& y,
                    const Segment& s, std::size_t j, bool x_is_a) {
    const Tolerance* tol = tol_.of(x.kinds[j]);
    if (tol == nullptr || x.kinds[j] == ColumnKind::time) return true;
    const Cell& cx = x.rows[r][j];
    // A u out of contact (the same in the other), or a cell not recorded.
    if (cx.text.empty()) return true;
    const double t = time_of(x, r);
    const bool infinite = !std::isfinite(cx.value) || !std::isfinite(y.rows[s.first][j].value) ||
                          !std::isfinite(y.rows[s.last][j].value);
    double vy = 0.0;
    std::string ty;
    if (infinite) {
      // inf (no pair of bodies): the cell at the same time, which must be equal.
      std::size_t ry = s.first;
      for (std::size_t q = s.first; q <= s.last && time_of(y, q) <= t; ++q) ry = q;
      vy = y.rows[ry][j].value;
      ty = y.rows[ry][j].text;
    } else {
      vy = value_in(y, s, j, t);
      ty = format_double(vy);
    }
    if (std::isnan(vy)) return true;  // not recorded in y
    double deviation = cx.value == vy ? 0.0 : std::abs(cx.value - vy);
    if (x.kinds[j] == ColumnKind::parameter || x.kinds[j] == ColumnKind::joint)
      deviation = std::abs(std::remainder(cx.value - vy, kTwoPi));
    const bool both_tiny =
        tol->floor > 0.0 && std::abs(cx.value) < tol->floor && std::abs(vy) < tol->floor;
    const bool finite = std::isfinite(cx.value) && std::isfinite(vy);
    const double allowed =
        finite ? tol->abs + tol->rel * std::max(std::abs(cx.value), std::abs(vy)) : tol->abs;
    if (cx.value == vy || both_tiny || (finite && deviation <= allowed)) {
      // Both below the floor: equal as far as the floor tells, measured against it.
      note(group_of(x.kinds[j]), deviation, both_tiny ? tol->floor : allowed, t, r, x.columns[j],
           both_tiny);
      return true;
    }
    CellDeviation d;
    d.row = r;
    d.column = j;
    d.column_name = x.columns[j];
    d.t = t;
    d.a = x_is_a ? cx.text : ty;
    d.b = x_is_a ? ty : cx.text;
    d.interpolated = x_is_a ? 'b' : 'a';
    d.deviation = finite ? deviation : kInfinity;
    d.tolerance = allowed;
    d.floor = tol->floor;
    part(d);
    return false;
  }

  // The groups in the report's order, the earliest difference, and when they agree the
  // group deviation closest to its tolerance.
  Comparison finish(Comparison c) {
    c.groups = std::move(groups_);
    std::sort(c.groups.begin(), c.groups.end(),
              [](const GroupDeviation& x, const GroupDeviation& y) {
                static constexpr std::string_view order[] = {
                    "events",    "pose",     "joints",        "u",           "slip", "epsilon",
                    "clearance", "residual", "holding_force", "mu_critical", "load"};
                const auto rank = [](std::string_view g) {
                  return std::find(std::begin(order), std::end(order), g) - std::begin(order);
                };
                return rank(x.group) < rank(y.group);
              });
    c.first_difference = first_;
    if (first_) return c;
    for (const GroupDeviation& g : c.groups)
      if (!g.below_floor && g.ratio > c.largest_ratio) {
        c.largest_ratio = g.ratio;
        CellDeviation d;
        d.row = g.row;
        d.column_name = g.column;
        d.column = a_.column(g.column);
        d.t = g.t;
        d.deviation = g.largest;
        d.tolerance = g.tolerance;
        c.largest = d;
      }
    return c;
  }

  const TrajectoryTable& a_;
  const TrajectoryTable& b_;
  const CompareTolerances& tol_;
  const std::vector<Segment> sa_, sb_;
  std::vector<GroupDeviation> groups_;
  std::optional<CellDeviation> first_;
};

}  // namespace

Comparison compare_trajectories(const TrajectoryTable& a, const TrajectoryTable& b,
                                const CompareTolerances& tolerances) {
  if (a.fingers != b.fingers || a.columns != b.columns)
    throw InputError(a.source + " has " + std::to_string(a.fingers) + " fingers and " + b.source +
                     " has " + std::to_string(b.fingers) +
                     ": their trajectories cannot be compared");
  Comparison c;
  c.rows_a = a.rows.size();
  c.rows_b = b.rows.size();
  c.not_recorded = not_recorded(a, b);
  c.identical = c.rows_a == c.rows_b;
  for (std::size_t r = 0; c.identical && r < c.rows_a; ++r)
    for (std::size_t j = 0; c.identical && j < a.columns.size(); ++j)
      c.identical = a.rows[r][j].text == b.rows[r][j].text;
  if (c.identical) return c;
  return Comparer(a, b, tolerances).run(std::move(c));
}

}  // namespace fingergait::record
