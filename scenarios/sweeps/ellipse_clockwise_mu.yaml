# How much friction does the paper's task need turned clockwise? The task of
# scenarios/tasks/ellipse_rotate_120.yaml planned to −120° over μ = 0.2 … 1.0, 17 points.
#   fingergait sweep scenarios/sweeps/ellipse_clockwise_mu.yaml --out out/sweep_mu
task: ../tasks/ellipse_rotate_120.yaml
what: plan
axes:
  - {path: goal.rotation_deg, values: [-120]}
  - {path: mu, range: {from: 0.2, to: 1.0, count: 17}}
mode: grid
