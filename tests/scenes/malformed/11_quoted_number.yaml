format: 1
ship:
  draft_m: "19"
