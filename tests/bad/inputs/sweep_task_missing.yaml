task: no_such_task.yaml
what: fc
axes:
  - {path: mu, values: [0.7, 1.0]}
