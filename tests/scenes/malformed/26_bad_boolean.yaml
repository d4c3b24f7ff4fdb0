format: 1
run:
  stop:
    on_collision: maybe
