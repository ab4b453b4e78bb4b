# Two fingers with circular tips roll on a disk that turns 60° about its centre: the
# small closed-form case of the regression tests. In the disk's frame each tip centre
# stays on the circle of radius R + r and the tip turns (R + r)/r times as fast as it
# goes round: a point of the tip traces an epicycloid.
object: circle:2
mu: 0.3
hand:
  tip_radius: 0.7
  link_width: 0.2
  fingers:
    - base: [0, 7, -90]
      links: [2, 2, 1.5]
    - base: [0, -7, 90]
      links: [2, 2, 1.5]
initial:
  pose: [0, 0, 0]
  fingers:
    - contact: {u: 1.5707963267948966, phi3_deg: -90, elbow: 1}
    - contact: {u: 4.71238898038469, phi3_deg: 90, elbow: 1}
phases:
  - roll: {rotation_deg: 60, center: [0, 0], duration: 1.0}
