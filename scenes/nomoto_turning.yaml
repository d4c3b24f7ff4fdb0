# A Nomoto turning test (Motora 1958, eqs. 17-18): first-order K-T ship (Matsumura's tanker's indices,
# K' 1.110, T' 2.037) in deep open water, rudder 10 deg to starboard from t = 0; the heading follows
# psi(t) = K delta [t - T (1 - exp(-t/T))].
format: 1
name: nomoto_turning
description: Nomoto first-order ship, 10 deg rudder step, deep open water
ship:
  hydro:
    model: nomoto
    surge: hold_speed
    nomoto:
      source: given
      K_prime: 1.110
      T_prime: 2.037
  rudder:
    max_rate_deg_s: 0      # an ideal step, as the closed form assumes
  vertical:
    squat: none
canal:
  width_m: 20000
  depth_m: 1000
  length_m: 20000
  wall_effect:
    enabled: false
initial:
  station_m: 5000
  speed_kn: 8
control:
  controller: fixed
  rudder_deg: 10
run:
  duration_s: 600
  time_step_s: 0.1
  substeps: 2
  stop:
    at_limit_line: false
    max_yaw_rate_deg_s: 0
    at_canal_end: false
outputs:
  interval_s: 1
