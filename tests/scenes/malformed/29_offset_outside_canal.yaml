format: 1
canal:
  width_B: 4.8
initial:
  offset_B: 3
