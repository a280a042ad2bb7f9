# The tracker's state after each control step (tracker_node, topic ~status).
Header header                        # stamp: the odometry's; frame_id: the trajectory's frame
string mode                          # waiting, tracking, stopping, stopped, finished
string fault                         # "" or why it is stopping (stale_odometry, stale_scan, ...)
float64 t_trajectory                 # [s] time since the trajectory started
geometry_msgs/Point reference        # x_ref(t) [m]
geometry_msgs/Point desired          # (xd, yd) of eq. (A13) [m]
geometry_msgs/Point controlled_point # the point a ahead of base_link [m]
float64 error                        # |reference - controlled_point| [m]
float64 u_cmd                        # command sent [m/s]
float64 omega_cmd                    # [rad/s]
float64 u_desired                    # ud of eq. (15) [m/s]
float64 omega_desired                # [rad/s]
bool saturated                       # a limit acted
bool obstacle_ahead                  # a laser return in the stop zone capped u at 0
uint64 rejected_odometry             # totals since start
uint64 rejected_scans
float64 period_jitter                # [s] |odometry interval - To| of this step
