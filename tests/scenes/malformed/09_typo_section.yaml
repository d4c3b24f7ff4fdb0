format: 1
shp:
  length_m: 300
