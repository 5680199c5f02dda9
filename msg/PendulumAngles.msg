# pendulum_sensors: pendulums 7 (theta, swing about x) and 8 (psi, swing about y).
Header header                        # stamp = t_k, frame_id = platform frame
uint64 step
float64 t
float64 h
float64 theta                        # rad, at t_k
float64 psi                          # rad, at t_k
StepPolynomial angles                # (theta, psi) over the step
