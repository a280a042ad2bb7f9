# tracker_node / TrackerNodelet parameters: every one, with its default, range and meaning.
# Generated from the core's parameter tables (TrackerParams, ControllerParams,
# ForceFieldParams) by
# `rosrun pioneer_tracking tracker_node --print-params`; a test checks that this file is
# current. Load it into the node's private namespace (launch/tracker.launch does).

# scenario file: its trajectory and all its controller settings (then the controller/ keys below are not used). (string)
scenario: ""
# paper or default: replaces the scenario's controller.preset (the file's explicit controller keys still apply on top, as with pioneer_tracking_run --preset); "" keeps the file's. (string)
scenario_preset: ""
# KEY=VALUE assignments merged into the scenario file first, as pioneer_tracking_run --set does (e.g. ['avoidance.method=dwa', 'controller.k_x=0.8']). (list)
scenario_overrides: []
# frame of the trajectory (odometry is transformed via tf2). (string)
frame: odom
# the robot's frame (its laser transform via tf2). (string)
base_frame: base_link
# the scans' frame: until tf2 has its transform, the URDF's laser mount stands in for it. (string)
laser_frame: laser
# [Hz] the watchdog timer that catches stale odometry. (double)
timer_rate: 20
# [wall s] with a source that stamps scan and odometry alike (a simulator), an odometry whose same-stamp scan has not arrived yet waits this long for it (0: never). (double)
pair_wait: 0.1
# the URDF (footprint for the stop zone); the built-in Pioneer 3-DX when unset. (string)
robot_description_param: robot_description
# the robot's calibration file (calibrate_node; tracker.launch and robot.launch: ~/.ros/pioneer_tracking/calibration.yaml): when it exists, its theta and latency apply on top of the scenario's or the parameters' controller values (under the overlay); a file that cannot be used is refused with one line; "": none. (string)
calibration: ""
# the trajectory when no scenario is given (docs/scenario_format.md, `trajectory`)
trajectory: {type: circle, radius: 0.6, angular_rate: 0.6667157742618339, duration: 28.272251308900522}

# odometry older than this, or further apart than this, is stale: decelerate to zero. [s] range (0, 10]
odom_timeout: 0.3
# a laser scan older than this, or scans further apart than this (a dropped rate), is stale: blind, so decelerate to zero. [s] range (0, 10]
scan_timeout: 0.5
# without a fresh scan the robot does not move (never 'blind = free'). bool
require_scan: true
# a laser return this close ahead of the footprint's front caps u at 0. [m] range [0, 5]
stop_distance: 0.1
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
# after the trajectory's end, finished once the controlled point is this close. [m] range (0, 10]
finish_distance: 0.02
# ... and at most this fast (a robot catching up must not coast past the end). [m/s] range (0, 10]
finish_speed: 0.05
# after the trajectory's end, u is capped at sqrt(2 arrival_decel error) (0: off). [m/s^2] range [0, 10]
arrival_decel: 1
# ... or, not reversing, stopped just past it with the end this close behind. [m] range [0, 10]
finish_behind: 0.25
# ... or this long after the end (when an avoidance delayed the robot). [s] range [0, 3600]
finish_timeout: 60
# ... or once the error has not fallen (by 10 %, at least 5 mm) for this long after the end: hunting the end point, stop (0: off). [s] range [0, 3600]
finish_stall_time: 10
# footprint guard: a command whose arc would bring the footprint into a known return (seen or remembered) within this time is replaced (0: off). [s] range [0, 5]
guard_time: 0.3
# ... closer than this to the return (and closer than now). [m] range [0, 0.5]
guard_margin: 0.03
# ... by straight on without the turn, at the law's desired speed up to this (else the turn alone, else zero). [m/s] range [0, 1]
guard_creep: 0.1

controller:
  # paper or default: the base values the keys below override. (string)
  preset: default
  # the tracking law: linear_algebra (the paper's), or a baseline: kanayama (Kanayama et al. 1990), kanayama_dynamic (the same through eq. 7), pure_pursuit (Coulter 1992), nmpc (nonlinear MPC on eq. 1, Ipopt). one of linear_algebra, kanayama, kanayama_dynamic, pure_pursuit, nmpc
  method: linear_algebra
  # sample period To the law is designed for (the odometry period). [s] range (0, 1]
  period: 0.1
  # weight of the x error in the desired point, eq. (A13). range (0, 1)
  k_x: 0.8
  # weight of the y error in the desired point, eq. (A13). range (0, 1)
  k_y: 0.9
  # weight of the heading error, eq. (A14); 0 in the paper preset. range [0, 1)
  k_psi: 0.3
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
  # solve eq. (15) for the arc the point drives (B at the mid-interval heading, the chord's length) instead of the straight step at psi_k: removes the steady error on curves (false in the paper preset). bool
  mid_heading: true
  # solve eqs. (A13)-(15) from the state predicted one period ahead against x_ref(k+2), since the velocity of eq. (15) is reached only at k+1: removes the law's one-sample lag (false in the paper preset). bool
  predict_step: true
  # invert the exact one-period solution of the velocity rows of eq. (1) instead of their Euler step, eq. (7) (false in the paper preset). bool
  exact_inverse: true
  # identify theta online (instrumental-variable RLS); the law uses the estimate while it is trusted, the configured theta otherwise. bool
  adaptive: false
  # actuation latency to compensate: the law runs on the state predicted this far ahead (Smith predictor; 0: the paper's law). [s] range [0, 1]
  latency: 0
  # with predict_step: ask the velocity at k+1 for the change of eq. (15)'s velocities that the next command will make within [k+1, k+2] (false in the paper preset). bool
  velocity_ramp: false
  # estimate the actuation latency online (whole samples up to latency_max) from how the measured velocities answer the commands; latency is used until the data decide (false in the paper preset). bool
  estimate_latency: true
  # the largest latency estimate_latency considers. [s] range [0, 1]
  latency_max: 0.3
  # a limit cycle (over 30 % of the last 5 s of commands at a limit on the path, swinging through 20 u_max): theta1, theta2 halved (the third time: eq. 7 off) until the next start. bool
  limit_cycle_guard: true
  # with estimate_latency: estimate how fast the robot answers too (theta1, theta2 scaled 0.2x to 3.3x) and run the law on it. bool
  estimate_response: true
  # with estimate_latency: estimate the steady-state offset of each velocity row's response (the affine term of the response estimate) and compensate it in eq. (7) and the predictors; ignored with estimate_disturbance (false in the paper preset). bool
  estimate_offset: true
  # estimate_offset: the offset of each velocity row affine in its own velocity (c0 + c1 v, recursive least squares): a steady-state gain error is compensated at every speed (false in the paper preset). bool
  offset_slope: true
  # estimate_offset: the weight per sample with which the law's offset follows the observers' (smaller: slower, less noise). range (0, 1]
  offset_gain: 0.03
  # estimate eq. (3)'s uncertainty delta online (Remark 1 sets it to 0) from the miss of the predicted velocity, and compensate it: integral action against a plant that differs from theta (false in the paper preset). bool
  estimate_disturbance: false
  # gain per sample of the delta observer (smaller: slower, less noise). range (0, 1]
  disturbance_gain: 0.2
  # Kanayama (1990) K_x: gain of the along-track error in v (stable for any K_x, K_y, K_theta > 0). [1/s] range (0, 100]
  kanayama_k_x: 3
  # Kanayama (1990) K_y: gain of the cross-track error in omega. [1/m^2] range (0, 1000]
  kanayama_k_y: 16
  # Kanayama (1990) K_theta: gain of the heading error in omega (critical damping of the linearised loop: 2 sqrt(K_y)). [1/m] range (0, 100]
  kanayama_k_theta: 8
  # pure pursuit: the goal point is the reference this far ahead in time. [s] range (0, 10]
  pursuit_lookahead: 0.8
  # pure pursuit: speed = reference speed + this times the along-track error. [1/s] range [0, 100]
  pursuit_k_v: 2
  # nmpc: the prediction horizon N in sample periods. [samples] range [2, 50]
  nmpc_horizon: 15
  # nmpc: weight of the input-rate penalty (change of uc and a*omega_c per sample, squared) against the squared position error. [s^2] range [0, 100]
  nmpc_rate_weight: 0.001
  # nmpc: extra weight of the position error at the horizon's end. range [0, 1000]
  nmpc_terminal_weight: 1
  # nmpc: iteration cap of one solve; a solve that reaches it is not used (the safe command is sent and counted). range [1, 10000]
  nmpc_max_iterations: 100
  # nmpc: CPU-time budget of one solve (0: none); a solve over it is not used (the safe command is sent and counted). [s] range [0, 10]
  nmpc_time_budget: 0.05
  # nmpc: start each solve from the previous plan shifted by one sample (else from the last command held). bool
  nmpc_warm_start: true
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

# the modified force field (Section 4; the scenario's avoidance section when a scenario is given)
avoidance:
  # run the avoidance (false: the reference and the stop zone only). bool
  enabled: true
  # force_field (the paper's, Section 4), or a baseline: potential_field (Khatib 1986), dwa (Fox, Burgard, Thrun 1997). one of force_field, potential_field, dwa
  method: force_field
  # eq. (16) d: minimum contact-free distance, robot centre to a laser return. [m] range (0, 5]
  d: 0.3
  # eq. (16) D: the zone where the force field acts (> d). [m] range (0, 10]
  D: 0.7
  # eq. (16) c_f: coverage constant of the force field. range (0, 100]
  c_f: 0.99
  # eq. (17) rho, in (0, 1]. range (0, 1]
  rho: 0.467
  # eq. (18) sigma: speed scale of the modified desired point while avoiding. range (0, 1)
  sigma: 0.2
  # bound of |F| used as the rotation angle alpha (and its value at dist <= d). [rad] range (0, 3.141592653589793]
  alpha_max: 3.141592653589793
  # |F| rises linearly to alpha_max over the last guard_band before d, whatever the speed. [m] range [0, 5]
  guard_band: 0.1
  # the distn +-pi/2 escape from V-shaped obstacles (Fig. 10). bool
  escape: true
  # half-angle around the normal direction in which distn looks. [rad] range (0, 1.5707963267948966]
  escape_cone: 0.7853981633974483
  # cosine test: the desired point P_d is the reference this far ahead. [s] range [0, 60]
  t_look: 2
  # a return is in the way only this close to the straight path to P_d. [m] range (0, 10]
  way_width: 0.45
  # avoidance ends when every near return has cos(phi) >= this. range [-1, 1]
  release_cos: 0
  # returns within D + this keep an avoidance going. [m] range [0, 5]
  zone_hysteresis: 0.1
  # shortest avoidance. [s] range [0, 60]
  min_hold: 0.5
  # an obstacle this close to dead ahead keeps the side chosen (first: left). [rad] range [0, 1.5707963267948966]
  tie_angle: 0.08726646259971647
  # after avoiding, back on the trajectory when the error is below this. [m] range (0, 10]
  return_distance: 0.01
  # paced: after the trajectory's end, back on it once the error is below this (settled or not: nothing is counted after the end). [m] range (0, 10]
  end_distance: 0.05
  # moving obstacles: predicted distance (eq. 21) and passing behind them. bool
  dynamic: true
  # Tp of eq. (21): how far ahead a moving obstacle's distance is predicted. [s] range [0, 10]
  predict_time: 1
  # eq. (18): while the reference rests, P_d is approached at its last speed, at least this. [m/s] range [0, 5]
  min_speed: 0.1
  # paced: sigma_k a function of the force F_k (1 at F_k = 0), F_k from the current scan, ends at F_k = 0 and cos(phi) >= 0, catches up at up to u_max, gives way to movers coming at the robot; held: the earlier reading (sigma for the whole avoidance, as Table I and the V shape were reproduced). one of paced, held
  variant: paced
  # paced: sigma_k = 1 - (1 - sigma) min(1, F_k / sigma_force), F_k the force of eq. (16) as an angle. [rad] range (0, 3.141592653589793]
  sigma_force: 3.141592653589793
  # paced: only returns of the current scan within this bearing of the heading make the force F_k (pi: the whole scan). [rad] range (0, 3.141592653589793]
  force_cone: 3.141592653589793
  # paced: the returns remembered out of view make the force F_k too (false: the current scan only). bool
  force_memory: false
  # paced: the modified point makes up lost time toward x_d at up to this x u_max (Remark 8; 0: the reference's own step). range [0, 1]
  catch_up: 0.7
  # paced: ... but faster than the reference only while at most this far ahead of the robot along its way to x_d (a point behind or beside it always catches up). [m] range (0, 10]
  leash: 0.3
  # paced: give way to a mover whose predicted path meets the robot's. bool
  give_way: true
  # give way to a meeting predicted within this time. [s] range [0, 30]
  give_way_time: 5
  # ... a new meeting predicted in this many consecutive cycles (1: at once; a track's velocity glitches for a scan or two). range [1, 100]
  give_way_confirm: 1
  # giving way: lateral distance of the controlled point from the mover's centre. [m] range (0, 5]
  give_way_width: 0.55
  # giving way: only to a mover heading within this of straight at the robot's way (crossing movers are passed behind). [rad] range [0, 1.5707963267948966]
  give_way_angle: 0.5235987755982988
  # giving way without the room for it: wait as far aside as there is room (false: leave it to the force field). bool
  yield: false
  # giving way without the room for it: the modified point moves at most this fast. [m/s] range [0, 5]
  yield_speed: 0.05
  # giving way: the lane change to the side at most this far off the way. [rad] range (0, 1.5707963267948966)
  lane_angle: 0.5
  # giving way: no closer than this to a static return at the side. [m] range [0, 5]
  wall_margin: 0.35
  # paced: a mover crossing ahead - the modified point waits short of the band it sweeps until it has passed (passing behind it, Section 4.2). bool
  cross_hold: false
  # ... this far from that band (its radius + the body's half-width). [m] range [0, 2]
  cross_margin: 0.1
  # giving way where give_way_width and wall_margin do not fit: the body's edges at least this far from the mover and the wall (the free width shared in their proportion). [m] range [0, 1]
  give_way_clearance: 0.05
  obstacles:
    # consecutive laser returns further apart than this start a new cluster. [m] range (0, 5]
    cluster_gap: 0.15
    # ... or further apart than this many beam spacings at their range. range [0, 100]
    gap_beams: 3
    # segment fit: a return further than this from its segment splits it. [m] range (0, 1]
    split_distance: 0.04
    # a cluster with a fitted segment at least this long is a wall. [m] range (0, 100]
    wall_length: 0.8
    # laser returns further than this are not turned into obstacles. [m] range (0, 100]
    max_range: 4
    # returns that left the laser's field of view are remembered this long. [s] range [0, 60]
    memory_time: 3
    # ... while they are within this distance of the laser. [m] range [0, 100]
    memory_range: 1.5
  # which clusters move, and how fast (eq. 20)
  tracking:
    # association gate of a cluster to a track (plus max_speed x the time unseen). [m] range (0, 5]
    gate: 0.3
    # fastest obstacle the association expects. [m/s] range (0, 10]
    max_speed: 1.2
    # eq. (20) smoothed: least-squares slope of the centre over this window. [s] range (0, 10]
    window: 0.6
    # scans before a track's velocity is trusted. range [1, 1000]
    confirm: 4
    # a track is moving above this speed, static again below half of it. [m/s] range (0, 10]
    moving_speed: 0.15
    # a track not seen for this long is dropped. [s] range (0, 60]
    lost_time: 0.5
    # a cluster whose returns lie this close to its returns of a window ago is static. [m] range (0, 5]
    static_match: 0.03
    # only clusters this close to the laser are tracked (far ones: grazing pieces). [m] range (0, 100]
    range: 2.5
    # a track whose cluster radius changes more than this between scans restarts. [m] range (0, 10]
    size_jump: 0.1
    # clusters larger than this (and walls) are static, never tracked. [m] range (0, 10]
    compact_radius: 0.5
  # method potential_field: Khatib (1986)
  potential_field:
    # Khatib's eta: gain of the repulsion eta (1/rho - 1/rho0)/rho^2, per laser return. [m^3/s] range [0, 10]
    eta: 0.03
    # Khatib's rho0: returns further than this from the controlled point do not repel. [m] range (0, 5]
    rho0: 0.8
    # attraction k_att (x_ref(t) - p) toward the reference point. [1/s] range (0, 20]
    k_att: 1
    # weight of the reference's velocity in the attraction (0: Khatib's spring only). range [0, 2]
    feedforward: 1
    # heading controller: omega = k_heading wrap(atan2(F) - psi). [1/s] range (0, 50]
    k_heading: 3
    # bound of the repulsion's magnitude. [m/s] range (0, 100]
    max_repulsion: 2
  # method dwa: the dynamic window approach (Fox, Burgard, Thrun 1997)
  dwa:
    # linear velocity samples over the dynamic window (Fox et al. 1997). range [1, 50]
    v_samples: 3
    # angular velocity samples over the dynamic window. range [1, 200]
    omega_samples: 20
    # each sample is rolled out this long as a constant-(v, omega) arc. [s] range (0, 10]
    horizon: 1.7
    # poses along the arc checked for collision, this far apart (<= horizon). [s] range (0, 1]
    step: 0.1
    # the dynamic window: linear velocities reachable in one period at this rate. [m/s^2] range (0, 20]
    accel_linear: 1
    # the dynamic window: angular velocities reachable in one period at this rate. [rad/s^2] range (0, 50]
    accel_angular: 3
    # an arc is admissible when the footprint stays further than this from every return. [m] range [0, 1]
    margin: 0.05
    # objective weight: the arc's end close to x_ref(t + horizon). range [0, 100]
    w_goal: 1
    # objective weight: heading at the arc's end toward x_ref(t + horizon) (Fox). range [0, 100]
    w_heading: 0
    # objective weight: Fox's dist, the free length along the continued arc. range [0, 100]
    w_clearance: 1
    # objective weight: forward speed (Fox's velocity). range [0, 100]
    w_velocity: 0.05
    # Fox's dist: the arc is followed this far at most (the term saturates there). [m] range (0, 10]
    dist_max: 2
