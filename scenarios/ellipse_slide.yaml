# Sliding instead of a gait (section 7.4): the first two stages of the 120° example
# (ellipse_rotate_120.yaml, same hand, initial grasp, first roll and finger-3 placement)
# turn the ellipse (4 cos u, 2.5 sin u), mu = 0.3, by 48° in two rolls of 24°, and between
# them finger 1 is relocated along the top side by a slide instead of being lifted and put
# down again.
#
# After the first roll (rolling_weight 3, as in the 120° example) finger 3 is put down near
# the right vertex (u = 73°), where fingers 2 and 3 alone are force-closure. Finger 1 then
# slides from where the roll left it (u ≈ 93.7°) to u = 1.7977 (103°) in 0.5 s while
# fingers 2 and 3 hold the ellipse still: its tip's rotation relative to the ellipse is
# chosen for the least joint speed plus 10 (r ω_rel)², so the tip turns little and slips;
# it pushes with the default normal force 1 and kinetic friction mu_kinetic = mu, and
# trajectory.csv logs its slip velocity (vt1) and the least total normal force with which
# fingers 2 and 3 balance it (holding_force). Finger 3 is parked and the second roll turns
# the ellipse on fingers 1 and 2.
#
# Self-interference (hand.self_interference, on by default): each finger's tip also keeps
# clear of its own links 1 and 2, and its link 1 of its link 3; joints 2 and 3 bend at
# most 150° (the fold limit). The previous version (the
# 120° example's old initial grasp: finger 1 phi3 −70°, finger 2 at u = 285°, phi3 129.5°,
# elbow 1; finger 3 at u = 70°; first roll at rolling_weight 0) failed with it on: in the
# slide finger 1 folded to q3 = −143° and its tip came within 0.05 of its own link 2 (u =
# 1.643 of 1.798). It now shares the re-derived 120° example's initial grasp (finger 1
# phi3 −41°; finger 2 at u = 276°, phi3 202°, elbow −1), first roll and finger-3
# placement; the slide, the park and the second roll are unchanged. Smallest ε 0.0334
# (previously 0.0187 up to the failure), smallest clearance 0.194, no row in which a
# finger overlaps itself.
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
  - slide: {finger: 1, u: 1.7976891295541595, duration: 0.5, rolling_weight: 10}
  - gait: {finger: 3, u: null, joints_deg: [-60, 130, 80], duration: 0.5, lift: 0.3, samples: 20}
  - roll: {rotation_deg: 24, center: [0, 0], duration: 1.0, rolling_weight: 0}
