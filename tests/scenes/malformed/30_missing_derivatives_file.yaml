format: 1
ship:
  hydro:
    model: derivatives_csv
    derivatives_file: no_such_table.csv
