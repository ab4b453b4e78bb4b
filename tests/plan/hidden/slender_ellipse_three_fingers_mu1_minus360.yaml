# Much friction: a slender ellipse (3, 1.8) a full turn clockwise at mu 1 by 3 equal fingers
# (links 2.5, 2.5, 1.5, tip radius 0.6, width 0.25), their bases 6 from the object's centre at
# 90°, 210°, 330°, facing it. No initial grasp: the planner chooses it.
# (tests/plan/hidden_tasks_test.cpp)
object: ellipse:3,1.8
mu: 1.0
hand:
  tip_radius: 0.6
  link_width: 0.25
  fingers:
    - base: [0, 6, -90]
      links: [2.5, 2.5, 1.5]
    - base: [-5.196152423, -3, 30]
      links: [2.5, 2.5, 1.5]
    - base: [5.196152423, -3, 150]
      links: [2.5, 2.5, 1.5]
initial:
  pose: [0, 0, 0]
goal:
  rotation_deg: -360
