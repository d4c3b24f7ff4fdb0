format: 1
canal:
  bank_slope: 20
