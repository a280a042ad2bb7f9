# simulator_node parameters: every one, with its default, allowed values and meaning.
# Generated from the node's parameter table (src/ros/simulator_params.cpp) by
# `rosrun pioneer_tracking simulator_node --print-params`; a test checks that this file is
# current. It can be loaded into the node's private namespace (rosparam load); the
# commented entries have no default (set them or leave them out).

# a scenario file: plant theta, profile, laser, robot behaviour, seed, initial state, world ("": the built-in defaults, no trajectory). (string)
scenario: ""
# KEY=VALUE assignments merged into every scenario file first, as pioneer_tracking_run --set does. (list of strings)
scenario_overrides: []
# a world file (config/worlds/*.yaml): replaces the scenario's world. (string)
world: ""
# realtime, factor (x rate_factor), fast (as fast as it can) or lockstep (each step waits for every robot's command). (string; one of realtime, factor, fast, lockstep)
pace: lockstep
# the speed-up of pace factor. (double; > 0)
rate_factor: 10
# lockstep: how long to wait for the controllers' commands before stepping on. [wall s] (double; > 0)
lockstep_timeout: 1
# lockstep: how long to hold t = 0 for the controllers to connect. [wall s] (double)
startup_timeout: 30
# sim time to run, then exit (0: forever; -1: the scenario's duration from the tracker's trajectory start). [s] (double; >= 0, or -1)
duration: 0
# replaces the scenario's realism profile ("": keep). (string; one of ideal, lab, lab_jitter, driver or empty)
profile: ""
# replaces the scenario's plant theta ("": keep). (string; one of nominal, laser, loaded or empty)
plant: ""
# replaces the scenario's controller.preset (reported in summary.json). (string; one of paper, default or empty)
scenario_preset: ""
# replaces the scenario's noise seed when >= 0 (-1: keep). (int)
seed: -1
# the world's frame (no leading /). (string)
map_frame: map
# the odometry's frame (with robots: prefixed by the robot's namespace). (string)
odom_frame: odom
# the robot's frame (prefixed like odom_frame). (string)
base_frame: base_link
# the scans' frame (prefixed like odom_frame). (string)
laser_frame: laser
# where the URDF is (required: footprint, laser mount and wheels come from it; with robots: under each robot's namespace). (string)
robot_description_param: robot_description
# at the end write truth.csv (the runner's log.csv columns, t from the tracker's trajectory start) and summary.json there (with robots: one folder per robot; "": none). (string)
results_dir: ""
# where the tracker says when its trajectory started (per robot, under its namespace): the results are judged from there. (string)
trajectory_start_topic: tracker/trajectory_start
# robot namespaces, e.g. [robot_0, robot_1]: several robots in one world ([]: one robot with the names above). (list of strings; a list of robot namespaces)
robots: []
# lockstep: topics that must have a subscriber for every robot before t = 0. (list of strings; a list of base_pose_ground_truth, scan, RosAria/pose, collisions, obstacles)
wait_for: []
# of base_link in the map frame: replaces the scenario's initial state (unset: the scenario's; not with robots). (not set by default)
# initial_pose: [x, y, yaw]
# with robots: each robot's scenario file (required; the first robot's gives the world, profile and seed). (not set by default)
# ROBOT/scenario: FILE
# with robots: each robot's optional initial pose. (not set by default)
# ROBOT/initial_pose: [x, y, yaw]
