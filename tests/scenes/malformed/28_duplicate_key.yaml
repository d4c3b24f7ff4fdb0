format: 1
ship:
  length_m: 300
  length_m: 200
