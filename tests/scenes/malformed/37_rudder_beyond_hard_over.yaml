format: 1
control:
  controller: fixed
  rudder_deg: 40
