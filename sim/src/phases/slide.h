// Private to sim. What a slide phase adds to a roll (scenario.h: SlidePhase): the slider's
// commanded path, its rates, the direction of its slip and the holders' least normal force
// against its wrench, for the rolling motion's right-hand side, witness functions and rows
// (rolling_motion.h). run_slide (phases.h) owns one for the length of the phase.
#pragma once

#include <vector>

#include "fingergait/sim/model.h"
#include "fingergait/sim/rolling.h"
#include "fingergait/sim/scenario.h"

namespace fingergait::sim::internal {

struct Slide {
  const Model& model;
  const SlidePhase& phase;
  ContactPath path;     // of the slider's u
  ObjectMotion motion;  // of the object, as in a roll
  double slip = 0.0;    // δ = ∫ v_t dt since the phase began

  // The slider's rates in `s` at time t (rolling.h: sliding_rates).
  SlidingRates rates(const State& s, double t) const;

  // The direction of the slip in `s` at time t: the sign of v_t per unit profile rate ṡ.
  // The object's twist and u̇ are both ṡ times a rate per unit ṡ (ObjectMotion::
  // twist_per_rate, u_1 − u_0) and v_t is linear in them, so v_t = ṡ · v_dir: sign(v_t)
  // wherever the slider moves, and at the phase's ends (ṡ = 0, at rest) the direction it
  // starts or ends sliding in.
  int slip_sign(const State& s, double t) const;

  // The slider's wrench on the object, its push f = f_n (n − slip_sign · μ_k t) in `s` at
  // time t (core/holding_force.h: sliding_wrench), which the holders carry (sim/load.h:
  // push_past_limit decides whether within the limits and max_holding_force).
  Wrench push(const State& s, double t) const;

  // The least total normal force with which `holders` balance the push in `s` at time t
  // (core/holding_force.h: the LP min 1ᵀx, W x = −w_ext, x ≥ 0; +∞ when the holders are not
  // force-closure): the row's holding_force, and the witness that locates where it crosses
  // max_holding_force (rolling_motion.h).
  double holding_force(const State& s, const std::vector<int>& holders, double t) const;
};

}  // namespace fingergait::sim::internal
