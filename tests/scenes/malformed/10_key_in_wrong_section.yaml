format: 1
ship:
  speed_kn: 8
