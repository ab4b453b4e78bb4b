# Two full turns clockwise: an ellipse (3.5, 2.2) by 4 equal fingers (links 3, 3, 1.5, tip
# radius 0.7, width 0.3), their bases 6.5 from the object's centre at 45°, 135°, 225°, 315°,
# facing it; mu 0.6. No initial grasp: the planner chooses it.
# (tests/plan/hidden_tasks_test.cpp)
object: ellipse:3.5,2.2
mu: 0.6
hand:
  tip_radius: 0.7
  link_width: 0.3
  fingers:
    - base: [4.596194078, 4.596194078, -135]
      links: [3, 3, 1.5]
    - base: [-4.596194078, 4.596194078, -45]
      links: [3, 3, 1.5]
    - base: [-4.596194078, -4.596194078, 45]
      links: [3, 3, 1.5]
    - base: [4.596194078, -4.596194078, 135]
      links: [3, 3, 1.5]
initial:
  pose: [0, 0, 0]
goal:
  rotation_deg: -720
