format: 1
initial:
  speed_kn: .inf
