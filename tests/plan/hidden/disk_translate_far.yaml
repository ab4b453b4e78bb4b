# A pure translation beyond one roll's reach: a disk R = 2 moved by (1.5, -1) (0.9 of its
# radius) without turning, by 4 equal fingers (links 2.5, 2.5, 1.5, tip radius 0.6, width 0.25),
# their bases 6.5 from the object's centre at 45°, 135°, 225°, 315°, facing it; mu 0.6. No
# initial grasp: the planner chooses it. (tests/plan/hidden_tasks_test.cpp)
object: circle:2
mu: 0.6
hand:
  tip_radius: 0.6
  link_width: 0.25
  fingers:
    - base: [4.596194078, 4.596194078, -135]
      links: [2.5, 2.5, 1.5]
    - base: [-4.596194078, 4.596194078, -45]
      links: [2.5, 2.5, 1.5]
    - base: [-4.596194078, -4.596194078, 45]
      links: [2.5, 2.5, 1.5]
    - base: [4.596194078, -4.596194078, 135]
      links: [2.5, 2.5, 1.5]
initial:
  pose: [0, 0, 0]
goal:
  rotation_deg: 0
  translation: [1.5, -1.0]
