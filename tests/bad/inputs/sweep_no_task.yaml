what: fc
axes:
  - {path: mu, values: [0.7, 1.0]}
