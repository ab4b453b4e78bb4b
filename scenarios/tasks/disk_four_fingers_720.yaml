# A disk of radius 1.5 turned two full turns by four fingers 90° apart at μ 0.5, the planner
# choosing the initial grasp (issue 25's job: it stalled near 100° while only pairs of fingers
# were tried as initial grasps; with every finger down as an initial grasp it plans).
# fingergait plan scenarios/tasks/disk_four_fingers_720.yaml --out out/disk720
object: circle:1.5
mu: 0.5
hand:
  tip_radius: 0.7
  link_width: 0.2
  fingers:
    - base: [7, 0, 180]
      links: [3, 3, 1.5]
    - base: [0, 7, -90]
      links: [3, 3, 1.5]
    - base: [-7, 0, 0]
      links: [3, 3, 1.5]
    - base: [0, -7, 90]
      links: [3, 3, 1.5]
initial:
  pose: [0, 0, 0]
goal:
  rotation_deg: 720
