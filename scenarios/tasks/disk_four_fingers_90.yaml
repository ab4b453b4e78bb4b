# A quarter turn of the disk R = 2 with little friction, mu = 0.2: two contacts hold it alone
# only within 22.6° of antipodal, so four fingers stand at its four sides (links 3, 3, 1.5,
# bases 7 from its centre, facing it), and every re-grasp keeps an antipodal pair down. The
# planner chooses the initial grasp; the search needs about 130,000 simulated rows, more than
# the default budget's first share.
object: circle:2
mu: 0.2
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
  rotation_deg: 90
planner:
  budget: 400000
