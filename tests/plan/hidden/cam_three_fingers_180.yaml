# A cam from a points file (cam.txt: r(t) = 2.6 + 0.5 cos t + 0.1 cos(3t + 0.4), no symmetry, so
# no half-turn period) turned a half turn by 3 equal fingers (links 3, 3, 1.5, tip radius 0.7,
# width 0.3), their bases 6.5 from the object's centre at 90°, 210°, 330°, facing it; mu 0.6. No
# initial grasp: the planner chooses it. (tests/plan/hidden_tasks_test.cpp)
object: points:cam.txt
mu: 0.6
hand:
  tip_radius: 0.7
  link_width: 0.3
  fingers:
    - base: [0, 6.5, -90]
      links: [3, 3, 1.5]
    - base: [-5.629165125, -3.25, 30]
      links: [3, 3, 1.5]
    - base: [5.629165125, -3.25, 150]
      links: [3, 3, 1.5]
initial:
  pose: [0, 0, 0]
goal:
  rotation_deg: 180
