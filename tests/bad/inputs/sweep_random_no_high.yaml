task: ../../../scenarios/tasks/disk_three_fingers_90.yaml
what: fc
axes:
  - {path: mu, random: {low: 0.2, count: 4}}
