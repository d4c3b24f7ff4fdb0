ship:
  length_m: 300
