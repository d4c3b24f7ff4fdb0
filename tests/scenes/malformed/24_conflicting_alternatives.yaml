format: 1
canal:
  width_m: 240
  width_B: 4.8
