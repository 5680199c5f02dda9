# A signal over one loop step [t_k, t_k + h] (include/free_azimuth_ins/step_poly.h):
#   x(s) = sum_j c_j s^j,  s = (t - t_k) / h in [0, 1],  j = 0..4
# This is what the blocks of the scheme hand on to each other once per step, so that the loop
# closes once per step without the first-order error of a zero-order hold.
float64 h              # step length, s
uint8 dim              # components of x (1..3)
float64[15] c          # c_j of component i at [j * 3 + i]; unused entries are 0
