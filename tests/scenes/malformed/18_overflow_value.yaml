format: 1
ship:
  breadth_m: 1e999
