#include "pioneer_tracking/ros/reconfigure.hpp"

namespace pioneer_tracking {

LiveParams<ControllerParams> liveParams(const ControllerParams*) {
  static const std::vector<std::string> names = {"method",
                                                 "k_x",
                                                 "k_y",
                                                 "k_psi",
                                                 "k_u",
                                                 "k_omega",
                                                 "u_max",
                                                 "omega_max",
                                                 "allow_reverse",
                                                 "kanayama_k_x",
                                                 "kanayama_k_y",
                                                 "kanayama_k_theta",
                                                 "pursuit_lookahead",
                                                 "pursuit_k_v",
                                                 "nmpc_horizon",
                                                 "nmpc_rate_weight",
                                                 "nmpc_terminal_weight",
                                                 "nmpc_max_iterations",
                                                 "nmpc_time_budget"};
  return {ControllerParams::params(), names};
}

LiveParams<TrackerParams> liveParams(const TrackerParams*) {
  static const std::vector<std::string> names = {"stop_distance", "stop_margin",  "decel_linear",
                                                 "decel_angular", "odom_timeout", "scan_timeout"};
  return {TrackerParams::params(), names};
}

LiveParams<ForceFieldParams> liveParams(const ForceFieldParams*) {
  static const std::vector<std::string> names = {
      "enabled", "d", "D", "c_f", "rho", "sigma", "alpha_max", "escape", "t_look", "guard_band"};
  return {ForceFieldParams::params(), names};
}

}  // namespace pioneer_tracking
