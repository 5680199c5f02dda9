# The seed's chapter I: motion along a meridian of a non-rotating sphere (U = 0), with
# accelerations. Schuler-tuned and with exact initial moments, the platform stays normal to
# the sphere (alpha = 0), as (1.10)-(1.20) predict; the library's MeridianScheme solves the
# single-axis form of the same case.
name: chapter1_meridian
description: Chapter I, meridian run with accelerations, non-rotating sphere, 6 h
duration: 21600
loop_rate: 100
output_interval: 10
earth: {U: 0.0}
route:
  type: legs
  start: {lat_deg: 0.0, lon_deg: 0.0, heading_deg: 0.0, speed: 0.0}
  jerk_max: 0.5
  legs:
    - {type: hold, duration: 600}
    - {type: speed_change, to_speed: 250.0, acceleration: 2.0}
    - {type: great_circle, duration: 6000}
    - {type: speed_change, to_speed: 100.0, acceleration: 1.0}
    - {type: great_circle, duration: 6000}
    - {type: speed_change, to_speed: 300.0, acceleration: 1.5}
    - {type: great_circle, duration: 8000}
