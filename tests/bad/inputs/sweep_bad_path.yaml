task: ../../../scenarios/tasks/disk_three_fingers_90.yaml
what: fc
axes:
  - path: hand.fingers[9].links
    values: [[2, 2, 1.5]]
