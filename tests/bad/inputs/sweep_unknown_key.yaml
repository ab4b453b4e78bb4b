task: ../../../scenarios/tasks/disk_three_fingers_90.yaml
what: fc
colour: blue
axes:
  - {path: mu, values: [0.7, 1.0]}
