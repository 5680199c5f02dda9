# An aircraft at 250 m/s from 80 N heading North: over the North Pole after 4448 s, on to the
# South Pole and back, 12 h. The direction-cosine navigation form is singularity-free; the
# seed's form (navigation: {form: seed}) reports itself invalid inside the polar cap.
name: polar_crossing
description: Aircraft, 250 m/s across the North Pole, 12 h, direction-cosine navigation
duration: 43200
loop_rate: 100
output_interval: 10
route:
  type: legs
  start: {lat_deg: 80.0, lon_deg: 20.0, heading_deg: 0.0, speed: 250.0}
  legs:
    - {type: great_circle, duration: 43200}
navigation:
  form: direction_cosine
