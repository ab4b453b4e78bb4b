# A pure translation: the paper's ellipse (4, 2.5) moved by (0.5, 0.3) without turning, by 3
# equal fingers (links 3, 3, 1.5, tip radius 0.7, width 0.3), their bases 7 from the object's
# centre at 90°, 210°, 330°, facing it; mu 0.5. No initial grasp: the planner chooses it.
# (tests/plan/hidden_tasks_test.cpp)
object: ellipse:4,2.5
mu: 0.5
hand:
  tip_radius: 0.7
  link_width: 0.3
  fingers:
    - base: [0, 7, -90]
      links: [3, 3, 1.5]
    - base: [-6.062177827, -3.5, 30]
      links: [3, 3, 1.5]
    - base: [6.062177827, -3.5, 150]
      links: [3, 3, 1.5]
initial:
  pose: [0, 0, 0]
goal:
  rotation_deg: 0
  translation: [0.5, 0.3]
