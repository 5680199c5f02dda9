# Example: the 24 h ship with turns at 10 Hz, a navigation-grade gyro and pendulum budget.
#   rosrun free_azimuth_ins campaign config/campaigns/ship_24h_gyro_budget.yaml --output /tmp/ship_mc
scenario: ../scenarios/ship_45N_turns.yaml
runs: 200
seed: 1
duration: 86400
loop_rate: 10
output_interval: 600
budget:
  scheme:
    gyro:
      random:
        drift_sigma_deg_h: [0.003, 0.003, 0.003]
        arw_deg_rt_h: [0.001, 0.001, 0.001]
        bias_instability_deg_h: [0.002, 0.002, 0.002]
        bias_instability_tau_s: [3600, 3600, 3600]
    pendulum:
      random:
        bias_sigma_arcsec: [2, 2]
        white_arcsec_rt_hz: [0.5, 0.5]
  initial:
    random:
      tilt_sigma_arcsec: [5, 5]
      azimuth_sigma_arcmin: 1.0
