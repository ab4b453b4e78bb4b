# The paper's ellipse turned a full turn by three fingers: a hand of three equal fingers
# (links 3, 3, 1.5, tip radius 0.7) with their bases 7 from the object's centre, 120° apart
# and facing it, mu = 0.4; the planner chooses the initial grasp. With section 7.3's hand
# or mu = 0.3 the search has not found a full turn (bench/README.md says how far it gets).
object: ellipse:4,2.5
mu: 0.4
hand:
  tip_radius: 0.7
  link_width: 0.3
  fingers:
    - base: [0, 7, -90]
      links: [3, 3, 1.5]
    - base: [-6.0621778264910704, -3.5, 30]
      links: [3, 3, 1.5]
    - base: [6.0621778264910704, -3.5, 150]
      links: [3, 3, 1.5]
initial:
  pose: [0, 0, 0]
goal:
  rotation_deg: 360
