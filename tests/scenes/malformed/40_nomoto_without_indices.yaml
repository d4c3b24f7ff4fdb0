format: 1
ship:
  hydro:
    model: nomoto
