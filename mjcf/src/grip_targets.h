// The joint targets of the export (mujoco_export.h, "The grip"): the planned contact forces
// of every row and the servo targets that realise them.
#pragma once

#include <vector>

#include "fingergait/core/types.h"
#include "fingergait/mjcf/mujoco_export.h"

namespace fingergait::mjcf::internal {

// The object's inertia as the model states it: mass m at O's origin, I about it.
struct ObjectInertia {
  double mass = 1.0;
  double izz = 1.0;
};

// The contact forces on the object at one instant: every touching contact's edge
// coefficients x = (a_1, b_1, …) (its force a f⁺ + b f⁻, f± = n ± μ t, in W) that balance
// the wrench w_W = [f; τ] (τ about O's origin) the contacts must give the object and are
// nearest to every contact pushing along its normal with its aim (one per contact):
//   x = argmin |x − c|²  subject to  W x = w,  x ≥ δ c,   c_{2i} = c_{2i+1} = aim_i / 2,
// with the largest margin δ of {½, ¼, 0.1, 0.02} the grasp allows; where none does (a
// load too large for the squeeze) the aim c is doubled, up to 64 times. The optimum is
// continuous in the contacts, so the targets are too. Empty when no aim is feasible: the
// contacts cannot hold the object so (not force-closure, or a load beyond 64 grips).
inline constexpr int kMaxHolders = 6;
struct ContactForces {
  std::vector<Vec2> f_W;  // per contact
  double largest_normal = 0.0;
  double least_margin = 0.0;  // min_k min(a, b) / (a + b)
};
ContactForces squeeze_forces(const std::vector<Vec2>& p_W, const std::vector<Vec2>& n_W, double mu,
                             const Vec2& p_WO, const Vec3& w_W, const std::vector<double>& aim);

struct CtrlTable {
  std::vector<double> t;
  std::vector<std::vector<double>> ctrl;  // per row, 3 n targets, finger-major
  double largest_normal_force = 0.0;
  double least_cone_margin = 0.5;
  std::size_t unheld_rows = 0;      // rows whose touching fingers have no squeeze (forces 0)
  std::size_t over_limit_rows = 0;  // rows where a holder's force passes its max_normal_force
};

// The rows with every joint angle shifted by whole turns to the nearest of the row before:
// a gait's path and its final placement may name one posture by angles 2π apart (joints are
// taken modulo 2π), but a servo would turn the whole way round.
std::vector<sim::TrajectoryRow> unwrapped_joints(std::vector<sim::TrajectoryRow> rows);

// The targets of every row (of the rows unwrapped). gravity: in W (0 without a gravity load).
CtrlTable grip_targets(const sim::Scenario& scenario, const std::vector<sim::TrajectoryRow>& rows,
                       const MujocoSettings& settings, const ObjectInertia& object,
                       const Vec2& gravity);

}  // namespace fingergait::mjcf::internal
