# A convex shape from a points file (egg.txt: an egg, blunter at x < 0) turned 120° by the
# paper's hand with mu = 0.5, the planner choosing the initial grasp.
object: points:egg.txt
mu: 0.5
hand:
  tip_radius: 0.7
  link_width: 0.3
  fingers:
    - base: [-6.5778, 2.3941, -20]
      links: [3, 3, 1.5]
    - base: [6.5778, -2.3941, 160]
      links: [3, 3, 1.5]
    - base: [3.5, 6.0622, -120]
      links: [3, 3, 1.5]
initial:
  pose: [0, 0, 0]
goal:
  rotation_deg: 120
