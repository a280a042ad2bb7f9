# tracker_node / TrackerNodelet parameters: every one, with its default, range and meaning.
# Generated from the core's parameter tables (TrackerParams, ControllerParams) by
# `rosrun pioneer_tracking tracker_node --print-params`; a test checks that this file is
# current. Load it into the node's private namespace (launch/tracker.launch does).

# scenario file: its trajectory and all its controller settings (then the controller/ keys below are not used). (string)
scenario: ""
# frame of the trajectory (odometry is transformed via tf2). (string)
frame: odom
# the robot's frame (its laser transform via tf2). (string)
base_frame: base_link
# the scans' frame: until tf2 has its transform, the URDF's laser mount stands in for it. (string)
laser_frame: laser
# [Hz] the watchdog timer that catches stale odometry. (double)
timer_rate: 20
# the URDF (footprint for the stop zone); the built-in Pioneer 3-DX when unset. (string)
robot_description_param: robot_description
# the trajectory when no scenario is given (docs/scenario_format.md, `trajectory`)
trajectory: {type: circle, radius: 0.6, angular_rate: 0.6667157742618339, duration: 28.272251308900522}

# odometry older than this is stale: decelerate to zero. [s] range (0, 10]
odom_timeout: 0.3
# a laser scan older than this is stale: blind, so decelerate to zero. [s] range (0, 10]
scan_timeout: 0.5
# without a fresh scan the robot does not move (never 'blind = free'). bool
require_scan: true
# a laser return this close ahead of the footprint's front caps u at 0. [m] range [0, 5]
stop_distance: 0.3
# extra width of the stop zone on each side of the footprint. [m] range [0, 1]
stop_margin: 0.05
# odometry implying a faster jump between two messages is rejected. [m/s] range (0, 100]
max_jump_speed: 2.2
# ramp of the linear command to zero on a fault. [m/s^2] range (0, 10]
decel_linear: 2
# ramp of the angular command to zero on a fault. [rad/s^2] range (0, 50]
decel_angular: 4
# start the trajectory at the first valid odometry (else wait for ~start). bool
start_on_odometry: true
# shift the trajectory so that it starts at the robot's controlled point. bool
anchor_at_robot: false

controller:
  # paper or default: the base values the keys below override. (string)
  preset: default
  # sample period To the law is designed for (the odometry period). [s] range (0, 1]
  period: 0.1
  # weight of the x error in the desired point, eq. (A13). range (0, 1)
  k_x: 0.9
  # weight of the y error in the desired point, eq. (A13). range (0, 1)
  k_y: 0.9
  # weight of the heading error, eq. (A14); 0 in the paper preset. range [0, 1)
  k_psi: 0
  # scale of the desired linear velocity, eq. (15); < 1 leaves a lag. range (0, 1]
  k_u: 1
  # scale of the desired angular velocity, eq. (15). range (0, 1]
  k_omega: 1
  # limit on |u| and |uc| (A2); the Pioneer 3-DX's absolute maximum is 2.2 m/s. [m/s] range (0, 2.2]
  u_max: 0.6
  # limit on |omega| and |omega_c| (A2); absolute maximum 500 deg/s. [rad/s] range (0, 8.726646259971647]
  omega_max: 1.0471975511965976
  # allow negative linear commands (the LMS200 sees only forward). bool
  allow_reverse: false
  # skip the dynamic compensation of eq. (7) (kinematic baseline). bool
  kinematic_only: false
  model:
    # distance of the controlled point ahead of the wheel-axle centre. [m] range (0, 1]
    a: 0.2
    # theta1 of eq. (1): inertia of the linear velocity loop. [s] range (0, +inf)
    theta1: 0.24089
    # theta2 of eq. (1): inertia of the angular velocity loop. [s] range (0, +inf)
    theta2: 0.2424
    # theta3 of eq. (1): centripetal term omega^2 in the u row. [s*m/rad^2] range any finite value
    theta3: -0.00093603
    # theta4 of eq. (1): damping of u. range any finite value
    theta4: 0.99629
    # theta5 of eq. (1): coupling u*omega in the omega row. [s/m] range any finite value
    theta5: -0.0037256
    # theta6 of eq. (1): damping of omega. range any finite value
    theta6: 1.0915
