# Alignment and instrument errors on the ship: the platform starts 20 arcsec off level and
# the computer believes an azimuth 1 arcmin off; the gyros drift 0.01 deg/h; the z pair drifts
# too, so the platform is no longer free in azimuth. Schuler and 24 h oscillations result.
name: ship_alignment_errors
description: Ship, initial tilt and azimuth errors, gyro drift, 24 h
duration: 86400
loop_rate: 100
output_interval: 10
scheme:
  gyro:
    drift_deg_h: [0.01, -0.01, 0.005]
route:
  type: legs
  start: {lat_deg: 45.0, lon_deg: 10.0, heading_deg: 30.0, speed: 10.0}
  legs:
    - {type: great_circle, duration: 86400}
initial:
  tilt_deg: [0.005556, -0.005556]   # 20 arcsec about x and y
  azimuth_error_deg: 0.016667       # 1 arcmin
