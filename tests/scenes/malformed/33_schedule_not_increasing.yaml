format: 1
control:
  controller: scheduled
  schedule:
    points:
      - {time_s: 10, rudder_deg: 5}
      - {time_s: 5, rudder_deg: -5}
