# The scenario of this run: `fingergait run` on this file reproduces trajectory.csv byte for byte.
# fingergait scenario, fully resolved: every default written out.
object: circle:2
mu: 0.3
hand:
  self_interference: false
  fingers:
    - base: [0, 7, -90]
      links: [2, 2, 1.5]
      tip_radius: 0.7
      link_width: 0.2
      joint_limits_deg: [null, null, null]
    - base: [0, -7, 90]
      links: [2, 2, 1.5]
      tip_radius: 0.7
      link_width: 0.2
      joint_limits_deg: [null, null, null]
initial:
  pose: [0, 0, 0]
  fingers:
    - contact: {u: 1.5707963267948966, phi3_deg: -90, elbow: 1}
    - contact: {u: 4.71238898038469, phi3_deg: 90, elbow: 1}
integrator: {method: adams, rtol: 1e-10, atol: 1e-12, max_steps: 200000, min_step: 0, max_step: 0, max_error_test_failures: 7, max_convergence_failures: 10, max_nonlinear_iterations: 3}
clearance_threshold: 0.05
curve_tolerance: 0.001
frames: 40
phases:
  - roll: {rotation_deg: 60, center: [0, 0], translation: [0, 0], duration: 1, rolling_weight: 0, until: end}
