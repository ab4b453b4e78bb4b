// Private to record. The scenario loader: a YAML tree (yaml_tree.h) read into a Scenario, or the
// scenario part of a document that extends one (yaml_fields.h: ScenarioRead), field by field,
// each checked with its line and key path (the line left out of the messages for text made from
// a mapping, TextOrigin). The fields are those of the tables of scenario_fields.h, each read with
// the readers of single values of yaml_fields.h (Loader); scenario_loader.cpp reads a file
// through them, scenario_reach.cpp holds the pre-flight checks (every contact within reach, no
// initial interference).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fingergait/core/types.h"
#include "fingergait/record/scenario_yaml.h"
#include "fingergait/record/yaml_fields.h"
#include "fingergait/sim/scenario.h"
#include "yaml_tree.h"

namespace fingergait::record::internal {

// The types the reader fills (sim/scenario.h, sim/model.h), named as sim names them.
using sim::FingerModel;
using sim::FingerPlacement;
using sim::GaitPhase;
using sim::IntegratorSettings;
using sim::JointLimits;
using sim::Load;
using sim::Model;
using sim::Phase;
using sim::PhaseKind;
using sim::RollPhase;
using sim::Scenario;
using sim::SlidePhase;

// The field tables and the readers (yaml_fields.h).
using yaml::entry;
using yaml::Field;
using yaml::FieldSpec;
using yaml::kDegToRad;
using yaml::kMaxMagnitude;
using yaml::kMaxSeed;
using yaml::kMaxSteps;
using yaml::kMinSize;
using yaml::Loader;
using yaml::MapRule;
using yaml::MapSpec;
using yaml::MapView;
using yaml::read_map;
using yaml::ScenarioRead;
using yaml::Sign;

constexpr long long kMaxSamples = 10000;
constexpr long long kMaxFrames = 10000;
constexpr double kMaxRtol = 0.1;
// The least integrator.atol: far below it CVODE's error weights 1/atol overflow (the state's
// rounding, lengths of 1e-6 and more, is some 1e-22 at the least).
constexpr double kMinAtol = 1e-30;
// A friction coefficient above this is a percent or a typo, not a material.
constexpr double kMaxMu = 10.0;
// Two initial contacts closer than this in u (modulo 2π) coincide.
constexpr double kCoincidentU = 1e-9;

// The pre-flight (scenario_reach.cpp, scenario_loader.cpp: check_scenario runs them).
// The object as the interference checker's convex pieces, within curve_tolerance.
void check_curve(const Loader& loader, const MapView& m, const Scenario& s);
// Every initial contact and every gait's target contact within its finger's reach.
void check_reach(const Loader& loader, const Scenario& s,
                 const std::vector<std::optional<Field>>& initial_u,
                 const std::vector<Field>& phases);
// No interference in the initial state.
void check_initial_interference(const Loader& loader, const Scenario& s, const Field& initial);
// No finger's base lies in or on the object at its initial pose; with within_reach also every
// finger able to touch it there (the base within l_1 + l_2 + l_3 + r of its boundary), so that
// a planner's grasps are not refused for a reason it cannot name.
void check_bases(const Loader& loader, const Scenario& s, const Field& hand, bool within_reach);

}  // namespace fingergait::record::internal
