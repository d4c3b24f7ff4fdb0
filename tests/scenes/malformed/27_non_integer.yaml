format: 1
run:
  substeps: 2.5
