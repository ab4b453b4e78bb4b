task: ../../../scenarios/tasks/disk_three_fingers_90.yaml
what: fc
axes:
  - {path: mu, values: [0.7, 1.0]}
  - {path: mu, values: [0.8]}
