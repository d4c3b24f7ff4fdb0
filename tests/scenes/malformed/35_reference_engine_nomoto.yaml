format: 1
ship:
  hydro:
    model: nomoto
    nomoto: {K_per_s: 0.01, T_s: 100}
run:
  engine: reference
