# Three fingers 120° apart about the disk R = 2 (mu = 0.7: two contacts hold it when they are
# 110° to 250° apart), fingers 1 and 2 holding, finger 3 parked: a quarter turn for
# `fingergait plan`, which needs two re-grasps.
object: circle:2
mu: 0.7
hand:
  tip_radius: 0.7
  link_width: 0.2
  fingers:
    - base: [0, 7, -90]
      links: [2, 2, 1.5]
    - base: [-6.0621778264910704, -3.5, 30]
      links: [2, 2, 1.5]
    - base: [6.0621778264910704, -3.5, 150]
      links: [2, 2, 1.5]
initial:
  pose: [0, 0, 0]
  fingers:
    - contact: {u: 1.5707963267948966, phi3_deg: -90, elbow: 1}
    - contact: {u: 3.6651914291880923, phi3_deg: 30, elbow: 1}
    - joints_deg: [-57.29577951308232, 114.59155902616465, -57.29577951308232]
goal:
  rotation_deg: 90
