# Matsumura (1977) section 3-3-2, fig. 3-9: counter-rudder from each start offset y/B = 0.2 .. 1.2.
format: 1
name: matsumura_counter_rudder_offsets
base: matsumura_counter_rudder.yaml
axes:
  initial.offset_B: {from: 0.2, to: 1.2, step: 0.2}
