# correction_integrators: integrators 9, 10 and constant-moment devices 13, 14.
Header header                        # stamp = t_k
uint64 step
float64 t
float64 h
float64 N12                          # k * integral of theta, N m, at t_k
float64 N34                          # -k * integral of psi, N m, at t_k
StepPolynomial moments               # (N12, N34) over the step
float64 N3                           # constant moment of device 13, N m
float64 N4                           # constant moment of device 14, N m
float64 N56                          # 0: nothing torques the azimuth pair
