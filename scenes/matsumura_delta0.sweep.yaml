# Matsumura (1977) section 3-3-1, fig. 3-5: delta = 0 from each start offset y/B = 0.2 .. 1.2 (b/B 4.8, h/d 7.9).
format: 1
name: matsumura_delta0_offsets
base: matsumura_delta0.yaml
axes:
  initial.offset_B: {from: 0.2, to: 1.2, step: 0.2}
