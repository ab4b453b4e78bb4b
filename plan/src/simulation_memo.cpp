// The search's memo of simulations (simulation_memo.h).
#include "simulation_memo.h"

#include <type_traits>
#include <utility>

#include "dispatch.h"

namespace fingergait::plan::internal {
namespace {

// The phases' sizes when phase_key was written: a field added changes them, and must be added
// to the key too (else two phases that differ in it would share a simulation).
static_assert(sizeof(sim::RollPhase) == 80, "a RollPhase field: add it to phase_key");
static_assert(sizeof(sim::FingerPlacement) == 64, "a FingerPlacement field: add it to phase_key");
static_assert(sizeof(sim::GaitPhase) == 160, "a GaitPhase field: add it to phase_key");
static_assert(sizeof(sim::SlidePhase) == 128, "a SlidePhase field: add it to phase_key");
static_assert(sizeof(sim::Contact) == 24, "a Contact field: add it to key_of");

template <class T>
void put(std::string& key, const T& x) {
  static_assert(std::is_trivially_copyable_v<T>);
  key.append(reinterpret_cast<const char*>(&x), sizeof(T));
}

template <class T>
void put(std::string& key, const std::optional<T>& x) {
  put(key, x.has_value());
  if (x) put(key, *x);
}

void put_vec(std::string& key, const Vec2& v) {
  put(key, v.x());
  put(key, v.y());
}

void put_roll(std::string& key, const sim::RollPhase& r) {
  put(key, r.rotation);
  put_vec(key, r.center);
  put_vec(key, r.translation);
  put(key, r.duration);
  put(key, r.rolling_weight);
  put(key, r.until);
}

void put_placement(std::string& key, const sim::FingerPlacement& p) {
  put(key, p.u);
  put(key, p.phi3);
  put(key, p.elbow);
  put(key, p.choose_phi3);
  put(key, p.choose_elbow);
  put(key, p.joints);
}

void phase_key(std::string& key, const sim::Phase& phase) {
  put(key, phase.index());
  on_phase(
      phase, [&](const sim::RollPhase& r) { put_roll(key, r); },
      [&](const sim::GaitPhase& g) {
        put(key, g.finger);
        put_placement(key, g.target);
        put(key, g.duration);
        put(key, g.settle);
        put(key, g.lift);
        put(key, g.samples);
        put(key, g.via.size());
        for (const Vec2& v : g.via) put_vec(key, v);
        put(key, g.via_joints.size());
        for (const auto& q : g.via_joints) put(key, q);
        put(key, g.seed);
      },
      [&](const sim::SlidePhase& s) {
        put_roll(key, s.motion);
        put(key, s.finger);
        put(key, s.u);
        put(key, s.normal_force);
        put(key, s.mu_kinetic);
        put(key, s.max_holding_force);
      });
}

}  // namespace

std::string SimulationMemo::key_of(const sim::State& from, std::span<const sim::Phase> phases,
                                   int first_index) {
  std::string key;
  key.reserve(256);
  put(key, first_index);
  put(key, from.t);
  put_vec(key, from.X_WO.p);
  put(key, from.X_WO.theta);
  put(key, from.q.size());
  for (const auto& q : from.q) put(key, q);
  for (const sim::Contact& c : from.contacts) {
    put(key, c.touching);
    put(key, c.u);
    put(key, c.psi);
  }
  put(key, phases.size());
  for (const sim::Phase& p : phases) phase_key(key, p);
  return key;
}

const SimulationMemo::Held* SimulationMemo::find(const std::string& key) const {
  const auto it = held_.find(key);
  return it == held_.end() ? nullptr : &it->second;
}

void SimulationMemo::slim(sim::Trajectory& trajectory) {
  for (sim::TrajectoryRow& r : trajectory.rows) {
    r.modes = {};
    r.slip = {};
    r.torque = {};
  }
}

void SimulationMemo::add(std::string key, Simulated result, std::size_t phases_run) {
  const std::size_t rows = result.trajectory.rows.size();
  if (max_rows_ == 0 || rows > max_rows_) return;
  slim(result.trajectory);
  const auto [it, fresh] = held_.try_emplace(key, Held{std::move(result), phases_run});
  if (!fresh) return;
  rows_ += rows;
  order_.push_back(std::move(key));
  while (rows_ > max_rows_) {
    const auto old = held_.find(order_.front());
    rows_ -= old->second.result.trajectory.rows.size();
    held_.erase(old);
    order_.pop_front();
  }
}

}  // namespace fingergait::plan::internal
