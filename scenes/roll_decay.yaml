# A roll-decay test (Nasu 1991, eq. 2-2): released at 5 deg heel in calm deep water, rudder midships; the
# undamped period is T_R = 2 pi kappa / sqrt(g GM) = 2 pi 17.5 / sqrt(9.81 * 5) = 15.70 s, damped by zeta 0.05.
format: 1
name: roll_decay
description: Matsumura's tanker released at 5 deg heel, kappa 0.35 B, GM 5 m
ship:
  gm_m: 5.0
  roll:
    kappa_B: 0.35
    damping_ratio: 0.05
  vertical:
    squat: none
canal:
  width_m: 2000
  depth_m: 300
  length_m: 10000
  wall_effect:
    enabled: false
initial:
  roll_deg: 5
  speed_kn: 8
control:
  controller: fixed
  rudder_deg: 0
run:
  duration_s: 120
  time_step_s: 0.05
  substeps: 2
outputs:
  interval_s: 0.25
