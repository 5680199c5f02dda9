# One member (seed 1, run 3) of a random instrument-error budget on the ship with turns, 2 h:
# every random source of the blocks on (config/scenarios/REFERENCE.yaml, "random"), so that
# test/test_modes.py checks that the library, the composed suite and separate processes draw
# the same bits for the same member. A campaign of such members: scripts/campaign with
# config/campaigns/ship_24h_gyro_budget.yaml.
# Measured (simulate_library, 100 Hz): max position error 701 m, final 516 m, max tilt 5.7e-5 rad;
# the random constant drifts (0.003 deg/h, about R x drift x t = 670 m in 2 h) dominate.
name: ship_random_budget
description: Ship with turns, 2 h, one member of a random error budget (seed 1, run 3)
duration: 7200           # s
loop_rate: 100           # Hz
output_interval: 10      # s between rows of results.csv
route:
  type: legs
  start: {lat_deg: 45.0, lon_deg: 10.0, heading_deg: 30.0, speed: 10.0}
  jerk_max: 0.05         # m/s^3
  sway: {roll_amplitude_deg: 3.0, roll_period: 11.0, pitch_amplitude_deg: 1.0, pitch_period: 7.0}
  legs:
    - {type: great_circle, duration: 3000}
    - {type: turn, heading_change_deg: 90, rate_deg_s: 0.5}
    - {type: speed_change, to_speed: 6, acceleration: 0.05}
    - {type: great_circle, duration: 3000}
    - {type: turn, heading_change_deg: -90, rate_deg_s: 0.5}
    - {type: speed_change, to_speed: 10, acceleration: 0.05}
    - {type: great_circle, duration: 3000}
    - {type: turn, heading_change_deg: 90, rate_deg_s: 0.5}
    - {type: speed_change, to_speed: 6, acceleration: 0.05}
    - {type: great_circle, duration: 3000}
    - {type: turn, heading_change_deg: -90, rate_deg_s: 0.5}
    - {type: speed_change, to_speed: 10, acceleration: 0.05}
    - {type: great_circle, duration: 3000}
    - {type: turn, to_heading_deg: 210, rate_deg_s: 0.5}
    - {type: great_circle, duration: 20000}
    - {type: turn, heading_change_deg: 45, rate_deg_s: 0.3}
    - {type: great_circle, duration: 30000}
initial:
  platform_azimuth_deg: 0.0
  random:
    tilt_sigma_arcsec: [5.0, 5.0]
    azimuth_sigma_arcmin: 1.0
    position_sigma_m: [10.0, 10.0]
    velocity_sigma: [0.05, 0.05]
navigation:
  form: direction_cosine
random: {seed: 1, run: 3}
scheme:
  gyro:
    random:
      drift_sigma_deg_h: [0.003, 0.003, 0.003]
      arw_deg_rt_h: [0.001, 0.001, 0.001]
      bias_instability_deg_h: [0.002, 0.002, 0.002]
      bias_instability_tau_s: [3600, 3600, 3600]
      rrw_deg_h_rt_h: [0.0005, 0.0005, 0.0005]
  pendulum:
    random:
      bias_sigma_arcsec: [2.0, 2.0]
      white_arcsec_rt_hz: [0.5, 0.5]
      gm_sigma_arcsec: [1.0, 1.0]
      gm_tau_s: [60, 60]
  integrators:
    random:
      scale_factor_sigma_ppm: [50, 50]
      moment_sigma_ppm: [50, 50]
