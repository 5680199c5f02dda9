# A ship to watch in rviz (launch/view.launch): 2 h from the Gulf of Lion, turning often, with
# a heavy roll sway (10 deg) so that the gimbals visibly move while the platform stays level.
# Friction in the gimbal bearings: the power stabilisation holds the platform, and the gyro
# pairs precess against the friction torque (up to 0.48 deg, each pair's housings in opposite
# senses), which costs the navigation some metres over the 2 h (6.5 m). Otherwise ideal.
# Every key is documented in REFERENCE.yaml.
name: ship_watch
description: Ship, 12 m/s from 43 N 5 E, turns and a heavy roll sway, gimbal friction, 2 h, 50 Hz
duration: 7200           # s
loop_rate: 50            # Hz
output_interval: 10      # s between rows of results.csv
route:
  type: legs
  start: {lat_deg: 43.0, lon_deg: 5.0, heading_deg: 200.0, speed: 12.0}
  jerk_max: 0.05         # m/s^3
  sway: {roll_amplitude_deg: 10.0, roll_period: 12.0, pitch_amplitude_deg: 3.0, pitch_period: 8.0}
  legs:
    - {type: great_circle, duration: 600}
    - {type: turn, heading_change_deg: 90, rate_deg_s: 0.5}
    - {type: great_circle, duration: 900}
    - {type: turn, heading_change_deg: -135, rate_deg_s: 0.3}
    - {type: speed_change, to_speed: 8, acceleration: 0.05}
    - {type: great_circle, duration: 900}
    - {type: turn, heading_change_deg: 360, rate_deg_s: 0.4}
    - {type: speed_change, to_speed: 12, acceleration: 0.05}
    - {type: great_circle, duration: 1200}
    - {type: turn, heading_change_deg: 120, rate_deg_s: 0.5}
    - {type: great_circle, duration: 1500}
scheme:
  gyro:
    stabilisation:
      viscous_friction: 0.5     # N m s/rad: bearings of the gimbal axes
      coulomb_friction: 0.05    # N m
initial:
  platform_azimuth_deg: 0.0
navigation:
  form: direction_cosine
