# Matsumura (1977) sections 4-2 and 4-3, table 4-3 and Appendix IV: the navigable-width study.
# Bang-bang steering with delta_s 7.5, 15 and 35 deg; canal widths b/B 4..8; depths h/d 2..7 and 7.9; start
# offsets y/B from 0.2 upward in 0.2 steps while the track lies at least 1.4 B inside the limit line's
# ... i.e. y/B <= b/(2B) - 1.4 (this reproduces fig. 4-9's range 0.2 <= y/B <= 2.6 at b/B 8): 819 cases.
# Run: shipsim sweep scenes/navigable_width.sweep.yaml --out out/nw --jobs 2
#      shipsim table navigable-width out/nw
format: 1
name: navigable_width
base: matsumura_bang_bang.yaml
axes:
  control.bang_bang.rudder_deg: [7.5, 15, 35]
  canal.depth_over_draft: [2, 3, 4, 5, 6, 7, 7.9]
  canal.width_B: [4, 5, 6, 7, 8]
  initial.offset_B: {from: 0.2, to: 2.6, step: 0.2}
where: "initial.offset_B <= canal.width_B / 2 - 1.4 + 1e-9"
