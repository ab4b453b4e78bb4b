task: ../../../scenarios/tasks/disk_three_fingers_90.yaml
what: fc
mode: zip
axes:
  - {path: mu, values: [0.7, 1.0]}
  - {path: goal.rotation_deg, values: [45, 90, 135]}
