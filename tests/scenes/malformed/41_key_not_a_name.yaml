format: 1
ship:
  [a, b]: 3
