# Two fingers: an ellipse (3, 2) turned 30° by 2 equal fingers (links 2.5, 2.5, 1.5, tip radius
# 0.6, width 0.25), their bases 6 from the object's centre at 90°, 270°, facing it; mu 0.8. Two
# fingers cannot re-grasp (lifting one leaves one), so the plan is one roll of an antipodal
# grasp. No initial grasp: the planner chooses it. (tests/plan/hidden_tasks_test.cpp)
object: ellipse:3,2
mu: 0.8
hand:
  tip_radius: 0.6
  link_width: 0.25
  fingers:
    - base: [0, 6, -90]
      links: [2.5, 2.5, 1.5]
    - base: [0, -6, 90]
      links: [2.5, 2.5, 1.5]
initial:
  pose: [0, 0, 0]
goal:
  rotation_deg: 30
