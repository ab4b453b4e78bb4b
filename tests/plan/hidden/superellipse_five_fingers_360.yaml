# Five fingers a full turn: the superellipse |x/3|^4 + |y/2.2|^4 = 1 by 5 equal fingers (links
# 2.5, 2.5, 1.5, tip radius 0.6, width 0.25), their bases 6.5 from the object's centre at 90°,
# 162°, 234°, 306°, 18°, facing it; mu 0.5. No initial grasp: the planner chooses it.
# (tests/plan/hidden_tasks_test.cpp)
object: superellipse:3,2.2,4
mu: 0.5
hand:
  tip_radius: 0.6
  link_width: 0.25
  fingers:
    - base: [0, 6.5, -90]
      links: [2.5, 2.5, 1.5]
    - base: [-6.181867356, 2.008610463, -18]
      links: [2.5, 2.5, 1.5]
    - base: [-3.82060414, -5.258610463, 54]
      links: [2.5, 2.5, 1.5]
    - base: [3.82060414, -5.258610463, 126]
      links: [2.5, 2.5, 1.5]
    - base: [6.181867356, 2.008610463, -162]
      links: [2.5, 2.5, 1.5]
initial:
  pose: [0, 0, 0]
goal:
  rotation_deg: 360
