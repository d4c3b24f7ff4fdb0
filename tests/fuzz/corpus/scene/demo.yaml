# The default demo (the README's first command): Matsumura's 300 m tanker at 8 kn, laid 0.8 B off the axis of
# a b/B 4.8, h/d 7.9 canal, holding her track with the bang-bang rule (delta_s 15 deg) against the bank
# suction for 20 ship lengths. Run: shipsim run scenes/demo.yaml --out out/demo
format: 1
name: demo
description: Matsumura's tanker 0.8 B off the axis of a b/B 4.8 canal, bang-bang steering 15 deg, 20 L
ship:
  name: matsumura_tanker
  length_m: 300
  breadth_m: 50
  draft_m: 19
  gm_m: 5.0
  roll:
    kappa_estimator: imo
  rudder:
    max_angle_deg: 35
    max_rate_deg_s: 2.3
  vertical:
    squat: none
canal:
  width_B: 4.8
  depth_over_draft: 7.9
  length_m: 7000
initial:
  offset_B: 0.8
  speed_kn: 8
control:
  controller: bang_bang
  bang_bang:
    rudder_deg: 15
run:
  duration_s: 1500
  time_step_s: 0.2
  substeps: 5
  stop:
    max_distance_L: 20
outputs:
  interval_s: 1
