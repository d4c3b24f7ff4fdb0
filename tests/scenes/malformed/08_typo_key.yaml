format: 1
ship:
  lenght_m: 300
