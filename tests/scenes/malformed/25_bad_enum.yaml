format: 1
run:
  engine: bulet
