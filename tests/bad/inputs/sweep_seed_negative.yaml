task: ../../../scenarios/tasks/disk_three_fingers_90.yaml
what: fc
seed: -1
axes:
  - {path: mu, random: {low: 0.2, high: 1.0, count: 4}}
