# calibrate_node parameters: every one, with its default, range and meaning.
# Generated from the core's tables (ExcitationParams, CalibrationParams) by
# `rosrun pioneer_tracking calibrate_node --print-params`; a test checks that this file is
# current. launch/calibrate.launch loads it into the node's private namespace.

# where a trusted result is written (the tracker's calibration file); an untrusted one writes nothing there. (string)
output: ~/.ros/pioneer_tracking/calibration.yaml
# the run's log (CSV: t, u_c, omega_c, u_meas, omega_meas, x, y, psi, phase: 0 rest, 1 steps, 2 turning back, 3 stopping; pioneer_tracking_identify reads it); "": calibration_log.csv beside output. (string)
log: ""
# the theta the bounds refer to: nominal, laser or loaded (plausible: 0.3 to 3 x it). (string)
prior: nominal
# [s] the odometry period the latency is counted in. (double)
period: 0.1
# [s] after odometry and a scan have come, the robot stands this long (announced in the log) before it moves. (double)
start_delay: 3
# [m] a laser return this close ahead of the footprint's front stops the run. (double)
stop_distance: 0.3
# [m] the stop zone's extra width on each side. (double)
stop_margin: 0.05
# without scans the robot does not move, and a scan older than scan_timeout stops the run. (bool)
require_scan: true
# [s] a scan older than this stops the run. (double)
scan_timeout: 0.5
# [s] odometry older than this stops the run. (double)
odom_timeout: 0.3

# the latency decision and the trust (core/calibration.hpp)
# the largest actuation latency the calibration considers. [samples] range [0, 20]
latency_max: 5
# the latency is clear when its cost (the velocity changes its model leaves unexplained) is below this x every other candidate's. range (0, 1)
latency_margin: 0.7
# trusted only when each velocity row's model explains at least this fraction of the velocity changes. range [0, 1]
min_explained: 0.5

# the excitation: steps of (uc, omega_c), forward only, inside the box
excitation:
  # side of the square the robot's centre stays in: it begins at the start position and extends ahead of the robot, half of it to each side. [m] range [0.8, 10]
  box_size: 1.5
  # the turn back toward the box's centre starts this far inside its inner circle. [m] range [0.05, 2]
  edge: 0.35
  # ... for the robot's centre predicted this far ahead at its speed. [s] range [0, 5]
  lookahead: 0.8
  # how long the excitation drives (then the robot is stopped). [s] range [5, 600]
  duration: 90
  # at rest before the excitation and after it (stopping). [s] range [0, 10]
  rest: 1
  # the slowest forward speed commanded while moving (never reversing). [m/s] range [0.05, 0.6]
  u_min: 0.1
  # the fastest forward speed commanded (the paper's limit: 0.6 m/s). [m/s] range [0.05, 0.6]
  u_max: 0.35
  # the largest angular velocity commanded (the paper's limit: 60 deg/s). [rad/s] range [0.1, 1.0471975511965976]
  omega_max: 0.8
  # each step of the commands is held at least this long. [s] range [0.2, 10]
  hold_min: 0.8
  # ... and at most this long. [s] range [0.2, 10]
  hold_max: 2
  # the sequence of the steps. range [0, 1e+06]
  seed: 1
