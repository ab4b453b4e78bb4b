# Which ellipses can the four-finger hand turn a full turn, and at what friction? The task of
# scenarios/tasks/ellipse_four_fingers_360.yaml over the aspect ratio b/a = 0.4 … 1.0 (a = 4)
# and μ = 0.3 … 0.8: 7 × 6 = 42 points.
#   fingergait sweep scenarios/sweeps/ellipse_four_fingers_aspect_mu.yaml --out out/sweep_ab
task: ../tasks/ellipse_four_fingers_360.yaml
what: plan
axes:
  - {path: object.b, range: {from: 1.6, to: 4.0, count: 7}}
  - {path: mu, range: {from: 0.3, to: 0.8, count: 6}}
mode: grid
