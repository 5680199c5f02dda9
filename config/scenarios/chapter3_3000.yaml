# The seed's chapter III: a vehicle at a constant 3000 m/s on a non-rotating sphere, the
# platform tilted by 1e-4 rad at the start (45 deg to the track: both modes). The tilt
# oscillates in two undamped modes, sqrt(g/R) along the track and sqrt(j/R) across it,
# g = j - v^2/R (3.17), (3.27): periods 91.2 and 84.4 min. The scheme is tuned for this speed.
name: chapter3_3000
description: Chapter III, 3000 m/s, non-rotating sphere, 1e-4 rad initial tilt, 24 h
duration: 86400
loop_rate: 10
output_interval: 10
earth: {U: 0.0, j: 9.81}
scheme:
  g: 8.39734892481557    # j - v^2/R for v = 3000 m/s, R = 6371 km
route:
  type: legs
  start: {lat_deg: 20.0, lon_deg: 0.0, heading_deg: 50.0, speed: 3000.0}
  legs:
    - {type: great_circle, duration: 86400}
initial:
  platform_azimuth_deg: 15.0
  tilt_deg: [0.005642, 0.000995]   # 1e-4 rad, 10 deg from x_P: 45 deg to the track
