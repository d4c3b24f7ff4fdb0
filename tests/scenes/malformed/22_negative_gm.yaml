format: 1
ship:
  gm_m: -0.5
