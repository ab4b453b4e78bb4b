// Why a run, a roll or a gait failed: the kinds (summary.json's "failure"."kind") and the
// error that carries one with its time, phase and cause.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace fingergait::sim {

// Why a run stopped early. The names (to_string) are summary.json's "failure"."kind".
enum class FailureKind {
  solver,                 // CVODE: too much work, repeated error-test or convergence failures
  singular_contact,       // κ_f + κ_o near 0: the contact equations cannot be solved for u̇
  kinematic_singularity,  // a finger's Jacobian of (c, φ_3) is singular (det J_q ≈ 0)
  unreachable,            // an inverse-kinematics target is out of the finger's reach, or a
                          // slide's finger not in contact
  interference,           // bodies that must not touch come closer than allowed
  force_closure,          // a roll or a lift without force closure of the fingers in touch,
                          // a slide whose holders lose it or need more than max_holding_force
  joint_limit,            // a joint reached its limit during a roll that had to be completed,
                          // or a gait's posture lies outside its limits
  load_limit,             // the touching fingers cannot carry a load within the hand's limits
                          // (sim/load.h): a roll or a slide that had to be completed, or a
                          // gait that would leave them so
  interrupted,            // RunControl::stop was set (SIGINT or SIGTERM in the CLI)
};
std::string_view to_string(FailureKind kind);

// A failure during a run (numerical or geometric): the time, the phase, the kind and the
// cause.
class RunError : public std::runtime_error {
 public:
  RunError(double t, int phase, FailureKind kind, const std::string& cause);
  double t() const { return t_; }
  int phase() const { return phase_; }
  FailureKind kind() const { return kind_; }

 private:
  double t_;
  int phase_;
  FailureKind kind_;
};

}  // namespace fingergait::sim
