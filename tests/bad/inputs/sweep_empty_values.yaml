task: ../../../scenarios/tasks/disk_three_fingers_90.yaml
what: fc
axes:
  - {path: mu, values: []}
