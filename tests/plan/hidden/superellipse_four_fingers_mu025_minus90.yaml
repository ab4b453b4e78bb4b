# Little friction: the superellipse |x/3|^4 + |y/2|^4 = 1 turned a quarter turn clockwise at mu
# 0.25 by 4 equal fingers (links 2.5, 2.5, 1.5, tip radius 0.6, width 0.25), their bases 6.5
# from the object's centre at 0°, 90°, 180°, 270°, facing it. No initial grasp: the planner
# chooses it. (tests/plan/hidden_tasks_test.cpp)
object: superellipse:3,2,4
mu: 0.25
hand:
  tip_radius: 0.6
  link_width: 0.25
  fingers:
    - base: [6.5, 0, -180]
      links: [2.5, 2.5, 1.5]
    - base: [0, 6.5, -90]
      links: [2.5, 2.5, 1.5]
    - base: [-6.5, 0, 0]
      links: [2.5, 2.5, 1.5]
    - base: [0, -6.5, 90]
      links: [2.5, 2.5, 1.5]
initial:
  pose: [0, 0, 0]
goal:
  rotation_deg: -90
