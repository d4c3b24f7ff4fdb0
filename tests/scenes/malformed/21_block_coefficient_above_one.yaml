format: 1
ship:
  block_coefficient: 1.2
