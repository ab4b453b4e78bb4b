// Private to plan. Dispatch on plan's variants: Overloaded, a visitor made of one lambda per
// alternative, and on_phase, the one place where plan dispatches on the kind of a phase
// (sim::Phase = std::variant<RollPhase, GaitPhase, SlidePhase>).
#pragma once

#include <type_traits>
#include <utility>
#include <variant>

#include "fingergait/sim/scenario.h"

namespace fingergait::plan::internal {

// The visitor of a variant made of one lambda per alternative.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};

// Calls the one of `f` that takes the kind of `phase` (a sim::Phase, const or not), and
// returns what it returns. Every kind must be taken.
template <class P, class... F>
decltype(auto) on_phase(P& phase, F&&... f) {
  static_assert(std::is_same_v<std::remove_const_t<P>, sim::Phase>);
  return std::visit(Overloaded{std::forward<F>(f)...}, phase);
}

}  // namespace fingergait::plan::internal
