format: 1
canal:
  centreline:
    - {kind: straight, length_m: 1000}
    - {kind: arc, turn_deg: 20}
