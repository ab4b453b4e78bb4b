# Bad: valid.yaml with one thing broken (initial_link_through_object.yaml).
object: circle:2
mu: 0.3
hand:
  tip_radius: 0.7
  fingers:
    - base: [-1.2, 1.95, 0]
      links: [2, 2, 1.5]
    - base: [0, -7, 90]
      links: [2, 2, 1.5]
initial:
  pose: [0, 0, 0]
  fingers:
    - joints_deg: [0, 90, 0]
    - contact: {u: 4.71238898038469, phi3_deg: 90, elbow: 1}
phases:
  - roll: {rotation_deg: 30, center: [0, 0], duration: 0.5}
