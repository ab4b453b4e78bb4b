task: ../../../scenarios/tasks/disk_three_fingers_90.yaml
what: fc
axes:
  - path: hand.fingers[*].links
    values: [[2, 2, 1.5], [2, 2.5, 1.5]]
  - {path: "hand.fingers[1].links[1]", values: [2, 3]}
