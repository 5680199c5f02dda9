# An aircraft at 250 m/s on a great circle from 50 N (heading 60 deg), 12 h, ideal scheme.
name: aircraft_great_circle
description: Aircraft, 250 m/s great circle from 50 N, 12 h, ideal scheme
duration: 43200          # s
loop_rate: 100           # Hz
output_interval: 10      # s
route:
  type: legs
  start: {lat_deg: 50.0, lon_deg: -5.0, heading_deg: 60.0, speed: 250.0}
  legs:
    - {type: great_circle, duration: 43200}
