# The paper's task (section 7.3) turned clockwise, -120°, by the hand and from the initial grasp
# of scenarios/ellipse_rotate_120.yaml, with slides allowed (section 7.4): where a re-grasp
# would lift a touching finger and put it down further along, the finger may slide there
# instead while the other fingers hold. `fingergait plan` finds 8 stages, one of them
# "slide 1" (without allow_slide: "move 1", a gait, in its place).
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
goal:
  rotation_deg: -120
planner:
  allow_slide: true
