format: 1
ship:
  draft_m: 19
canal:
  depth_m: 15
