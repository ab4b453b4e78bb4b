# The paper's ellipse, hand and initial grasp (ellipse_rotate_120.yaml) moved without turning
# for `fingergait plan`: a pure translation by (-2.5, -1), beyond one roll's reach — roll,
# re-grasp, roll again, every roll's rotation 0.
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
  translation: [-2.5, -1]
