format: 1
initial:
  offset_B: .nan
