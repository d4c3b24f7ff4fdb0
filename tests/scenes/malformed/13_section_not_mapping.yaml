format: 1
ship: 5
