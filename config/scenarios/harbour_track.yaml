# A recorded track: a ship leaving harbour from 59.905 N 10.73 E, logged at 1 Hz for 30 min
# with GPS-like noise (2 m East/North, test/fixtures/harbour_track.csv, written by
# scripts/make_track_fixture.py): at rest for 60 s, a run-up to 8 m/s, three turns. The track is
# smoothed (10 s) into a twice-differentiable route; its heights are read and reported, not used
# (the scheme runs on the sphere). The ideal scheme follows the smoothed route as exactly as
# any other: what is left is the loop's rounding floor.
name: harbour_track
description: Recorded harbour departure (1 Hz track file, smoothed), 30 min
duration: 1800
loop_rate: 100
output_interval: 5
route:
  type: track_file
  file: ../../test/fixtures/harbour_track.csv   # relative to this file's directory
  smoothing_time: 10        # s: the 2 m noise at 1 Hz would otherwise be followed as motion
  max_speed: 30             # m/s: a ship; a faster step between samples is a position jump
  sway: {roll_amplitude_deg: 2.0, roll_period: 9.0, pitch_amplitude_deg: 0.5, pitch_period: 6.0}
