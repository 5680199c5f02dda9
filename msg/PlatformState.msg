# gyro_platform: the platform and its suspension at t_k, and its attitude over the step.
Header header                        # stamp = t_k, frame_id = inertial frame
uint64 step
float64 t
float64 h
geometry_msgs/Quaternion q_PtoI      # platform attitude, inertial
StepPolynomial rotvec_P              # C_PtoI(s) = C_PtoI(t_k) exp([rotvec(s) x]), rad
geometry_msgs/Vector3 omega_IP_P     # platform inertial rate, platform axes, rad/s
geometry_msgs/Vector3 precession     # delta, gamma, epsilon of the pairs 1-2, 3-4, 5-6, rad
geometry_msgs/Vector3 precession_rate  # rad/s
geometry_msgs/Vector3 gimbal         # q1, q2, q3: C_PtoB = Rx(q1) Ry(q2) Rz(q3), rad
geometry_msgs/Vector3 gimbal_rate    # rad/s
float64 gimbal_lock_margin           # |cos q2|: 0 at gimbal lock
bool gimbal_lock_warning
geometry_msgs/Vector3 motor_torque   # stabilising motors on the gimbal axes, N m
geometry_msgs/Vector3 friction_torque  # gimbal bearings, N m
bool motor_saturated
