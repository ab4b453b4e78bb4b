task: ../../../scenarios/tasks/disk_three_fingers_90.yaml
what: fc
axes:
  - {path: goal.rotaton_deg, values: [45, 90]}
