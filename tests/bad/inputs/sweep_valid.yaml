# The base of the bad sweep files: valid as it stands (the runner checks that it runs);
# every other sweep_*.yaml here is this file with one thing broken.
task: ../../../scenarios/tasks/disk_three_fingers_90.yaml
what: fc
axes:
  - {path: mu, values: [0.7, 1.0]}
