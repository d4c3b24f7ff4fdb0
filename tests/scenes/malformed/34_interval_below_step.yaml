format: 1
run:
  time_step_s: 0.5
outputs:
  interval_s: 0.1
