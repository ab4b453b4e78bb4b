// The record of a run: one row per accepted CVODE step of a roll and a slide and per checked
// sample of a gait path, the events, and the phases. Their files are record/'s
// (trajectory.csv: record/trajectory_csv.h; summary.json: record/summary.h).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "fingergait/core/grasp_modes.h"
#include "fingergait/sim/event.h"
#include "fingergait/sim/failure.h"
#include "fingergait/sim/load.h"
#include "fingergait/sim/model.h"
#include "fingergait/sim/scenario.h"

namespace fingergait::sim {

struct TrajectoryRow {
  double t = 0.0;
  int phase = 0;
  PhaseKind kind = PhaseKind::roll;
  Pose2 X_WO;
  std::vector<std::array<double, 3>> q;
  std::vector<Contact> contacts;
  bool fc = false;  // force closure of the contacts in touch; in a slide row, of the holders
  std::vector<ContactMask> modes;  // FC contact modes, over finger indices
  double epsilon = 0.0;
  double clearance = 0.0;  // smallest clearance between bodies that must not touch
  double residual = 0.0;   // constraint residual of the contacts in touch
  // Per finger, the slip velocity v_t of its contact (rolling.h: sliding_rates): the
  // slider's in a slide row, 0 for every other finger and row (NaN in a slide row read from a
  // trajectory.csv of the first layout, which did not record it: record/trajectory_csv.h).
  std::vector<double> slip;
  // A slide row's holding force: the least total normal force with which the holders
  // balance the slider's wrench (core/holding_force.h; +∞ when they are not force-closure),
  // its friction opposite the slide's slip, also at rest at the phase's ends. None in other
  // rows.
  std::optional<double> holding_force;
  // The least friction coefficient at which the contacts in touch (in a slide row, the
  // holders) are still force-closure (core/friction_margin.h: mu_critical): the row is
  // force-closure iff μ > mu_critical. +∞ with fewer than two such contacts, or when they are
  // not force-closure at any μ up to kMuCriticalBound. NaN in a row read from a trajectory.csv
  // written before the column (record/trajectory_csv.h).
  double mu_critical = std::numeric_limits<double>::infinity();
  // With a load (Model::loads; sim/load.h): the largest normal force the worst entry needs of
  // the touching fingers (a slide's holders), and per finger its largest joint |torque|. None
  // and empty without a load.
  std::optional<double> grip_force;
  std::vector<double> torque;
  // When no forces of the holders carry a load entry, or in a slide row the slider's push,
  // within the hand's limits (sim/load.h: past_limit), why and whose limit; none: within.
  std::optional<PastLimit> past_limit;
};

struct PhaseRecord {
  PhaseKind kind = PhaseKind::roll;
  double t_start = 0.0;
  double t_end = 0.0;
  int finger = -1;  // the gait's or the slide's finger (0-based), −1 for a roll
  // What ended it: the event (EventKind::end: the commanded motion completed; fc_lost,
  // clearance, joint_limit, and for a slide holding_force: above max_holding_force). A phase
  // that failed before any event has none, and `failed` says how it failed.
  std::optional<Event> stopped_by;
  std::optional<FailureKind> failed;
  // A roll's or a slide's achieved motion: θ(t_end) − θ(t_start), and the displacement beyond the
  // turn about the roll's centre c, p(t_end) − (c + R(rotation)(p(t_start) − c)).
  double rotation = 0.0;
  Vec2 translation = Vec2::Zero();
  // The largest joint speed |q̇_ij| over every finger's joints (rad/s) in the phase's first
  // and last rows: 0 for a motion that starts and ends at rest (rolls and slides until: end,
  // gaits), not for a roll stopped by an event (until: event) or a phase that failed.
  double joint_speed_first = 0.0;
  double joint_speed_last = 0.0;
};

struct Trajectory {
  std::vector<TrajectoryRow> rows;
  std::vector<PhaseRecord> phases;
  std::vector<Event> events;
  long steps = 0;              // accepted CVODE steps over all rolls
  long rhs_evals = 0;          // right-hand-side evaluations over all rolls
  long clearance_queries = 0;  // Box2D distance calls
  double max_residual = 0.0;
  double min_clearance = 0.0;
  // The stated bound on the distance between the object's curve and the convex pieces that
  // represent it in the clearance checks (interference.h).
  double curve_deviation = 0.0;
};

// What ended a phase, as summary.json's phases[].stopped_by writes it: the event's text, or
// for a phase that failed before any event the failure's kind ("interference", …).
std::string stopped_by_text(const PhaseRecord& phase);

// "12 23": each mode's fingers, numbered from 1, concatenated; modes separated by spaces.
std::string modes_string(const std::vector<ContactMask>& modes);

}  // namespace fingergait::sim
