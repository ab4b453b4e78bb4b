# The dexterous manipulation example of section 7.3 (Fig. 8): three planar 3R fingers
# with circular tips (r = 0.7) rotate the ellipse (4 cos u, 2.5 sin u), mu = 0.3, by 120°
# about its centre in 5 rolling stages of 24° and 4 gaiting stages, alternating.
#
# Hand. The bases lie on the circle of radius 7 about the object's centre, each pointing
# at it: finger 1 at 160° (upper left) and finger 2 at 340° (lower right) pinch the
# ellipse across its flat sides, where the FC-2 set of the pair is widest (contacts on
# u ∈ [65°, 115°] against u ∈ [245°, 295°]); finger 3 at 60° (upper right) is the helper
# that makes each gait possible. Links 3, 3, 1.5 reach 7.5 from the base, enough to follow
# the flat sides through 120° (they move from 90°/270° to 210°/30° in the world); links
# are 0.3 wide.
#
# Rolling. Fingers 1 and 2 roll on the ellipse (rolling rate: minimum joint speed); the
# contacts drift by about −7° of u per 24° of rotation and stay in the FC-2 set F12.
#
# Gaiting. Each stage is three single-finger gaits, as in the paper's frames 6–11: finger
# 3 is put down where it forms FC pairs with the finger that stays (the grasp is then in
# the gait transition region F12 ∩ F23 or F12 ∩ F13), the other finger of the pair is
# lifted and put down again further along its side with a fresh posture, and finger 3 is
# lifted and parked. Stages 1–2 reposition finger 1 (finger 3 on the top side near the
# right vertex, u = 70°/76°), stages 3–4 finger 2 (finger 3 on the bottom side, u = 288°).
# Every grasp along the way has an FC-2 mode, every lift leaves a force-closure pair, and
# no two bodies come closer than the clearance threshold while rolling or touch during a
# gait (Box2D, curve pieces within 0.001 of the ellipse).
#
# The contact parameters u are radians; phi3_deg is link 3's angle in the world at the
# contact (the inward normal's direction plus the offset that was chosen per placement).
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
initial:
  pose: [0, 0, 0]
  fingers:
    - contact: {u: 1.710422666954443, phi3_deg: -69.980136, elbow: 1}
    - contact: {u: 4.974188368183839, phi3_deg: 129.507002, elbow: 1}
    - joints_deg: [-60, 130, 80]
phases:
  - roll: {rotation_deg: 24, center: [0, 0], duration: 1.0, rolling_weight: 0}
  - gait: {finger: 3, u: 1.2217304763960306, phi3_deg: -78.815634, elbow: 1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 1, u: 1.7976891295541595, phi3_deg: -57.789312, elbow: 1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 3, u: null, joints_deg: [-60, 130, 80], duration: 0.5, lift: 0.3, samples: 20}
  - roll: {rotation_deg: 24, center: [0, 0], duration: 1.0, rolling_weight: 0}
  - gait: {finger: 3, u: 1.3264502315156905, phi3_deg: -95.857167, elbow: -1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 1, u: 1.7976891295541595, phi3_deg: -33.789312, elbow: 1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 3, u: null, joints_deg: [-60, 130, 80], duration: 0.5, lift: 0.3, samples: 20}
  - roll: {rotation_deg: 24, center: [0, 0], duration: 1.0, rolling_weight: 0}
  - gait: {finger: 3, u: 5.026548245743669, phi3_deg: 218.479230, elbow: 1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 2, u: 4.642575810304916, phi3_deg: 159.497523, elbow: 1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 3, u: null, joints_deg: [30, 120, 100], duration: 0.5, lift: 0.3, samples: 20}
  - roll: {rotation_deg: 24, center: [0, 0], duration: 1.0, rolling_weight: 0}
  - gait: {finger: 3, u: 5.026548245743669, phi3_deg: 197.479230, elbow: 1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 2, u: 4.642575810304916, phi3_deg: 183.497523, elbow: 1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 3, u: null, joints_deg: [-60, 130, 80], duration: 0.5, lift: 0.3, samples: 20}
  - roll: {rotation_deg: 24, center: [0, 0], duration: 1.0, rolling_weight: 0}
