# nav_error_monitor: the computed solution against the truth at t_k (every output sample).
Header header
uint64 step
float64 t
float64 lat_true                     # rad
float64 lon_true                     # rad
float64 azimuth_true                 # rad
float64 position_error               # m, great circle on the sphere
float64 tilt                         # rad, platform normal to the true vertical
float64 alpha                        # rad, platform's angles to the local level (seed Fig. 4)
float64 beta                         # rad
float64 azimuth_error                # rad, computed minus true
