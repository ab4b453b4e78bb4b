# The 120° rotation of section 7.3's ellipse (4 cos u, 2.5 sin u), mu = 0.3, by the paper's
# hand (scenarios/ellipse_rotate_120.yaml), with finger 3 relocated by a slide (section 7.4)
# where the paper lifts and places: 4 stages.
#   1. finger 3 is put down at the ellipse's right vertex (u = 0), by a gait;
#   2. the three fingers roll the object 47.5° (least joint speed plus rolling penalised,
#      rolling_weight 10);
#   3. finger 3 slides along the lower right of the ellipse from u = −0.213 to −0.916
#      (written as 5.367: a slide goes the shorter way around) while fingers 1 and 2 hold
#      the object still in force closure; the tip pushes with normal force 1 and kinetic
#      friction mu_k = 0.3 on the cone edge opposite its slip, and the holders need a total
#      normal force of 3.3 to 5.2 to balance it (trajectory.csv: holding_force);
#   4. the three fingers roll it the remaining 72.5°.
# Every row keeps force closure (in the slide, of the holders alone) with ε ≥ 0.0876.
#
# How it was made: `fingergait plan` on this hand with the initial grasp left to the
# planner, planner {allow_slide: true, min_epsilon: 0.1, budget: 1000000}, found stages 1–4
# with the last roll cut at 106.9° (there ε reaches the floor 0.1); the last roll was then
# lengthened to the goal (a roll's path does not depend on how far it goes). At lower
# floors the planner prefers a plan of 3 stages without a slide (place 3 and no move).
# Finger 3 starts parked at [-150, 90, 0]°, the planner's clearest posture now that a
# finger is kept clear of itself (hand.self_interference, on by default); the posture it
# was planned with, [180, -150, -150]°, put its tip on its own link 1.
object: ellipse:4,2.5
mu: 0.3
hand:
  tip_radius: 0.7
  link_width: 0.3
  fingers:
    - base: [-6.5778, 2.3941, -20]
      links: [3, 3, 1.5]
    - base: [6.5778, -2.3941, 160]
      links: [3, 3, 1.5]
    - base: [3.5, 6.0622, -120]
      links: [3, 3, 1.5]
initial:
  pose: [0, 0, 0]
  fingers:
    - contact: {u: 1.5707963267948966, phi3_deg: -30.000000000000004, elbow: 1}
    - contact: {u: 4.71238898038469, phi3_deg: 149.99999999999997, elbow: 1}
    - joints_deg: [-150, 90, 0]
integrator: {method: adams, rtol: 1e-10, atol: 1e-12, max_steps: 200000, min_step: 0, max_step: 0, max_error_test_failures: 7, max_convergence_failures: 10, max_nonlinear_iterations: 3}
clearance_threshold: 0.05
curve_tolerance: 0.001
frames: 40
phases:
  - gait: {finger: 3, u: 0, phi3_deg: -140, elbow: -1, duration: 0.5, lift: 0.3, samples: 10, seed: 1}
  - roll: {rotation_deg: 47.535332614337406, center: [0, 0], translation: [0, 0], duration: 1.9806388589307253, rolling_weight: 10, until: end}
  - slide: {finger: 3, u: 5.3668874498825625, duration: 0.5, normal_force: 1, mu_kinetic: 0.3, rotation_deg: 0, center: [0, 0], translation: [0, 0], rolling_weight: 0, until: end, max_holding_force: null}
  - roll: {rotation_deg: 72.464667385662594, center: [0, 0], translation: [0, 0], duration: 3.0, rolling_weight: 10, until: end}
