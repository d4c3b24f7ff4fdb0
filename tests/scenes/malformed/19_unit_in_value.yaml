format: 1
canal:
  depth_m: 10 m
