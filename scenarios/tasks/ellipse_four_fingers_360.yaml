# The paper's ellipse turned a full turn by four fingers: section 7.3's hand with a fourth
# finger opposite the third (its base point-symmetric about the object's centre), fingers
# 1 and 2 holding as in ellipse_rotate_120.yaml, 3 and 4 parked.
object: ellipse:4,2.5
mu: 0.3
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
    - base: [-3.5, -6.0622, 60]
      links: [3, 3, 1.5]
initial:
  pose: [0, 0, 0]
  fingers:
    - contact: {u: 1.710422666954443, phi3_deg: -69.980136, elbow: 1}
    - contact: {u: 4.974188368183839, phi3_deg: 129.507002, elbow: 1}
    - joints_deg: [-60, 130, 80]
    - joints_deg: [-60, 130, 80]
goal:
  rotation_deg: 360
