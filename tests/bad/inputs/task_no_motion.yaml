# Bad: a task (valid.yaml without phases) whose goal.rotation_deg is a round angle in radians (π).
object: circle:2
mu: 0.3
hand:
  tip_radius: 0.7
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
goal: {pose: [0, 0, 0]}
