# The superellipse |x/3|^4 + |y/2|^4 = 1 of scenarios/superellipse_four_fingers.yaml, held by
# its four fingers at the middles of its sides, mu = 0.4, turned a quarter turn.
object: superellipse:3,2,4
mu: 0.4
hand:
  tip_radius: 0.6
  link_width: 0.25
  fingers:
    - base: [7, 0, 180]
      links: [2.5, 2.5, 1.5]
    - base: [0, 6, -90]
      links: [2.5, 2.5, 1.5]
    - base: [-7, 0, 0]
      links: [2.5, 2.5, 1.5]
    - base: [0, -6, 90]
      links: [2.5, 2.5, 1.5]
initial:
  pose: [0, 0, 0]
  fingers:
    - contact: {u: 0, elbow: 1}
    - contact: {u: 1.5707963267948966, elbow: 1}
    - contact: {u: 3.141592653589793, elbow: 1}
    - contact: {u: 4.71238898038469, elbow: 1}
goal:
  rotation_deg: 90
