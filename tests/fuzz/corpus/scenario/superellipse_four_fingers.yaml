# A scene the renderer was never tuned on (issue 4's golden images): the superellipse
# |x/3|^4 + |y/2|^4 = 1 held by FOUR planar 3R fingers with circular tips (r = 0.6),
# mu = 0.4, rolled by 12° about its centre in one stage.
#
# Hand. The bases lie on the axes, each pointing at the object's centre: finger 1 at
# (7, 0), finger 2 at (0, 6), finger 3 at (-7, 0), finger 4 at (0, -6). Links 2.5, 2.5,
# 1.5 (0.25 wide). Each finger starts in contact at the middle of the side it faces
# (u = 0, π/2, π, 3π/2); phi3_deg is omitted, so the engine chooses each posture.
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
frames: 12
phases:
  - roll: {rotation_deg: 12, center: [0, 0], duration: 1.0}
