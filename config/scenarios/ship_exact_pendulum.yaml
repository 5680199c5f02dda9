# The seed's approximation (2.27) made visible: the same ship as ship_45N_turns, with the
# pendulums at their exact equilibrium (atan2 of the true specific force) instead of the
# small-angle form (2.33). The scheme is no longer exact: tens of metres over 24 h.
name: ship_exact_pendulum
description: Ship with turns, exact pendulum equilibrium, 24 h
duration: 86400
loop_rate: 100
output_interval: 10
scheme:
  pendulum: {model: exact}
route:
  type: legs
  start: {lat_deg: 45.0, lon_deg: 10.0, heading_deg: 30.0, speed: 10.0}
  jerk_max: 0.05
  legs:
    - {type: great_circle, duration: 3000}
    - {type: turn, heading_change_deg: 90, rate_deg_s: 0.5}
    - {type: speed_change, to_speed: 6, acceleration: 0.05}
    - {type: great_circle, duration: 3000}
    - {type: turn, heading_change_deg: -90, rate_deg_s: 0.5}
    - {type: speed_change, to_speed: 10, acceleration: 0.05}
    - {type: great_circle, duration: 80000}
