format: 1
initial:
  speed_knots: 8
