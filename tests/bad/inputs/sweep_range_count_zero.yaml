task: ../../../scenarios/tasks/disk_three_fingers_90.yaml
what: fc
axes:
  - {path: mu, range: {from: 0.2, to: 1.0, count: 0}}
