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
# Rolling. Fingers 1 and 2 roll on the ellipse and stay in the FC-2 set F12. The rolls'
# rolling_weight (least joint speed plus w (σ u̇)², sim/rolling.h) is 3, 1, 0, 0.3 and 10:
# a weight above 0 lets the contacts drift less (about −2° to −6° of u per 24° instead of
# −7°), which keeps the pair's ε up.
#
# Gaiting. Each stage is three single-finger gaits, as in the paper's frames 6–11: finger
# 3 is put down where it forms FC pairs with the finger that stays (the grasp is then in
# the gait transition region F12 ∩ F23 or F12 ∩ F13), the other finger of the pair is
# lifted and put down again further along its side (3° to 5° of u forward of where the
# roll left it) with a fresh posture, and finger 3 is lifted and parked. Stages 1–2
# reposition finger 1 (finger 3 on the top side near the right vertex, u = 73°, finger 1
# back to u = 98°), stages 3–4 finger 2 (finger 3 on the bottom side, u = 285°/282°,
# finger 2 to u = 265°/262°). Every grasp along the way has an FC-2 mode, every lift
# leaves a force-closure pair, and no two bodies come closer than the clearance threshold
# while rolling or touch during a gait (Box2D, curve pieces within 0.001 of the ellipse).
#
# Self-interference (hand.self_interference, on by default): each finger's tip also keeps
# clear of its own links 1 and 2, and its link 1 of its link 3; joints 2 and 3 bend at
# most 150° (the fold limit). The previous version of this file (initial finger 2 at
# u = 285°, phi3 129.5°, elbow 1; every roll at
# rolling_weight 0) no longer ran with it on: in the rolls finger 2 curled (q3 from −109°
# to −165° over the first three rolls) until its tip came within 0.05 of its own link 2
# (the run failed at t = 2.97 in phase 4), finger 1 folded to q3 = −143° in the second
# roll, and with the check off ~600 rows overlapped (finger 2 tip / link 2 mostly, finger
# 3 in some gaits). Re-derived, same staging, hand, bases, links, tip radius and mu:
# finger 2 now starts at u = 276° in the other elbow (elbow −1, phi3 202°), where it rolls
# with q3 between 19° and 134° instead of curling, and the re-placements, finger 3's
# placements and parks and the rolls' weights were re-chosen by a coordinate search over
# each phase's u (within 15° of the previous values), phi3_deg, elbow, parked joints_deg
# and rolling_weight, with full runs (self-interference on) as the test, maximising the
# smallest ε (with the smallest ε of the four worst phases and the clearance as tie
# breakers) under two constraints: every holder re-placement moves its contact at least
# 3° forward, and the run's smallest clearance is at least 0.06. Result: smallest ε
# 0.0271 (previous version 0.0155), smallest clearance 0.140 (previously 0.054), no row in
# which a finger overlaps itself.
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
    - contact: {u: 1.710422666954443, phi3_deg: -40.980136, elbow: 1}
    - contact: {u: 4.81710873550435, phi3_deg: 202.000000, elbow: -1}
    - joints_deg: [-60, 130, 80]
phases:
  - roll: {rotation_deg: 24, center: [0, 0], duration: 1.0, rolling_weight: 3}
  - gait: {finger: 3, u: 1.2740903539558606, phi3_deg: -78.815634, elbow: 1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 1, u: 1.710422666954443, phi3_deg: -12.000000, elbow: 1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 3, u: null, joints_deg: [-60, 140, 80], duration: 0.5, lift: 0.3, samples: 20}
  - roll: {rotation_deg: 24, center: [0, 0], duration: 1.0, rolling_weight: 1}
  - gait: {finger: 3, u: 1.2740903539558606, phi3_deg: -95.857167, elbow: -1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 1, u: 1.7104226669544431, phi3_deg: -68.789312, elbow: -1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 3, u: null, joints_deg: [-70, 130, 80], duration: 0.5, lift: 0.3, samples: 20}
  - roll: {rotation_deg: 24, center: [0, 0], duration: 1.0, rolling_weight: 0}
  - gait: {finger: 3, u: 4.97418836818384, phi3_deg: 208.479230, elbow: 1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 2, u: 4.625122517784973, phi3_deg: 135.497523, elbow: -1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 3, u: null, joints_deg: [30, 120, 100], duration: 0.5, lift: 0.3, samples: 20}
  - roll: {rotation_deg: 24, center: [0, 0], duration: 1.0, rolling_weight: 0.3}
  - gait: {finger: 3, u: 4.9218284906240095, phi3_deg: 197.479230, elbow: 1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 2, u: 4.572762640225143, phi3_deg: 196.497523, elbow: -1, duration: 0.5, lift: 0.3, samples: 20}
  - gait: {finger: 3, u: null, joints_deg: [-60, 130, 80], duration: 0.5, lift: 0.3, samples: 20}
  - roll: {rotation_deg: 24, center: [0, 0], duration: 1.0, rolling_weight: 10}
