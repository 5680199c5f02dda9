# navigation_computer: latitude, longitude and platform azimuth at t (= t_step).
Header header                        # stamp = t, frame_id = Earth frame
uint64 step
float64 t
float64 lat                          # rad
float64 lon                          # rad
float64 azimuth                      # of the platform's y axis, from North toward East, rad
float64[9] C_PtoE                    # the platform as the computer believes it, row-major
string form                          # direction_cosine | seed | known_course
string status                        # ok | near_pole | reinitialised | invalid
bool valid
