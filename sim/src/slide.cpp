// The slide phase's slider (slide.h).
#include "slide.h"

#include "fingergait/core/holding_force.h"
#include "fingergait/core/wrench.h"

namespace fingergait::sim::internal {

SlidingRates Slide::rates(const State& s, double t) const {
  const auto i = static_cast<std::size_t>(phase->finger);
  return sliding_rates(model->fingers[i], s.q[i], *model->curve, s.contacts[i].u, path.udot(t),
                       s.X_WO, motion->twist(t), phase->rolling_weight);
}

int Slide::slip_sign(const State& s, double t) const {
  const auto i = static_cast<std::size_t>(phase->finger);
  const double v_dir =
      sliding_rates(model->fingers[i], s.q[i], *model->curve, s.contacts[i].u, path.u1 - path.u0,
                    s.X_WO, motion->twist_per_rate(t), phase->rolling_weight)
          .v_t;
  return (v_dir > 0.0) - (v_dir < 0.0);
}

double Slide::holding_force(const State& s, const std::vector<int>& holders, double t) const {
  std::vector<double> u;
  for (const int i : holders) u.push_back(s.contacts[static_cast<std::size_t>(i)].u);
  const std::vector<Wrench> w = grasp_map(*model->curve, u, model->mu);
  const Wrench slider =
      sliding_wrench(*model->curve, s.contacts[static_cast<std::size_t>(phase->finger)].u,
                     phase->normal_force, phase->mu_kinetic, slip_sign(s, t));
  return fingergait::holding_force(w, slider);
}

}  // namespace fingergait::sim::internal
