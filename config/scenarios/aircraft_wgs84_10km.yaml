# An aircraft at 10 km above the WGS-84 ellipsoid, 250 m/s due East from 45 N, 2 h: the truth
# on the real Earth's shape and normal gravity (GeographicLib), the scheme as the seed tunes it,
# on the mean sphere (R = (2a + b)/3 = 6371008.77 m, j = mean normal gravity 9.7976 m/s^2,
# k = H g / R), with no compensation for the ellipsoid.
#
# Measured (simulate --library, 100 Hz): the position error (geodesic distance on the ellipsoid
# from the true geodetic position to the computed latitude and longitude read as geodetic)
# oscillates at the Schuler period (84 min): 21 708 m at its peak (sample at 2530 s), 19 475 m at
# the end; the platform's tilt peaks at 3.41e-3 rad (2 b / g). Why: on the seed's sphere
# the attraction is radial, so the pendulums at rest feel the horizontal part of the centripetal
# acceleration, U^2 R sin(phi) cos(phi), which the scheme needs (it is the change of the Earth
# rate the platform must follow); WGS-84's normal gravity already contains the centrifugal part
# and lies along the ellipsoid normal, so to the sphere-tuned scheme that part is missing: a
# constant horizontal accelerometer error b = U^2 R sin cos, which the Schuler loop answers with
# a tilt (b/g)(1 - cos nu t), a north-south position error of peak 2 M b / g = 22.07 km at
# t = pi/nu (about 2540 s; M the meridian radius). The ellipsoid's curvature (the platform
# turns at v/R where the vertical turns at v/N) adds 0.9 km across track, out of phase.
# test_wgs84 (Wgs84Scheme.UncompensatedErrorMatchesFirstOrderEstimate) checks this estimate.
name: aircraft_wgs84_10km
description: Aircraft, 10 km, 250 m/s due East from 45 N over WGS-84, 2 h, sphere-tuned scheme
duration: 7200           # s
loop_rate: 100           # Hz
output_interval: 10      # s
earth: {model: wgs84}
route:
  type: legs
  start: {lat_deg: 45.0, lon_deg: 10.0, heading_deg: 90.0, speed: 250.0, height_m: 10000.0}
  legs:
    - {type: great_circle, duration: 7200}
