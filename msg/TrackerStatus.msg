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
# The modified force field (Section 4; zeros and mode "disabled" when it is off)
string avoidance                     # disabled, free, avoiding, returning
bool excluded                        # avoiding or returning: not a tracking sample (Remark 6)
geometry_msgs/Point modified_reference # what the controller tracks now (x_ref, or xd_alpha of eq. 18)
geometry_msgs/Point obstacle         # nearest laser return (xb, yb) [m], when obstacle_near
bool obstacle_near                   # a return within D + zone_hysteresis
float64 obstacle_distance            # dist_k [m] (+inf: none)
float64 force                        # |F| of eq. (16), used as an angle [rad]
float64 alpha                        # alpha of eq. (19) plus the escape [rad]
int8 escape                          # +1 / -1: the distn escape added +pi/2 / -pi/2; 0: none
uint32 obstacle_clusters             # clusters in the latest scan
# Online identification of theta (controller/adaptive; zeros and false when it is off)
bool theta_adaptive                  # the identifier runs
bool theta_trusted                   # its estimate is in use (excited, within bounds)
float64[6] theta                     # theta1..theta6 in use by the law (the estimate, or the prior)
float64 theta1_error                 # relative standard errors of the estimate's theta1, theta2
float64 theta2_error
