# Five fingers on the cam of cam.txt, turned 240° clockwise by 5 equal fingers (links 3, 3, 1.5,
# tip radius 0.7, width 0.3), their bases 6.5 from the object's centre at 90°, 162°, 234°, 306°,
# 18°, facing it; mu 0.6. No initial grasp: the planner chooses it.
# (tests/plan/hidden_tasks_test.cpp)
object: points:cam.txt
mu: 0.6
hand:
  tip_radius: 0.7
  link_width: 0.3
  fingers:
    - base: [0, 6.5, -90]
      links: [3, 3, 1.5]
    - base: [-6.181867356, 2.008610463, -18]
      links: [3, 3, 1.5]
    - base: [-3.82060414, -5.258610463, 54]
      links: [3, 3, 1.5]
    - base: [3.82060414, -5.258610463, 126]
      links: [3, 3, 1.5]
    - base: [6.181867356, 2.008610463, -162]
      links: [3, 3, 1.5]
initial:
  pose: [0, 0, 0]
goal:
  rotation_deg: -240
