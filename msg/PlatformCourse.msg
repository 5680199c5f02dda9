# nav_error_monitor -> navigation_computer in the known-course form: the platform azimuth
# "known from elsewhere" over the step (from the true platform attitude and position).
Header header
uint64 step
float64 t
float64 h
StepPolynomial azimuth               # rad, unwrapped
