format: 1
ship:
  hydro:
    model: derivatives_csv
