# Two robots side by side, robot_1 (sim.launch scenario_set:=two_robots; docs/multi_robot.md):
# the circle of robot_0.yaml moved 2.4 m to the +x side (centre (2.4, 0), starting there), in
# phase with robot_0's: see robot_0.yaml. Its world, profile and seed are those of robot_0.yaml
# (the simulator refuses a pair whose profiles differ, or a second world). Its trajectory is in
# robot_1/odom, which starts where map has it: the coordinates are the world's.
name: two_robots_1
description: "Two robots: circle r = 0.6 m around (2.4, 0), 2.4 m beside robot_0's"
trajectory:
  type: circle
  center: [2.4, 0.0]
  radius: 0.6
  angular_rate: 0.6667157742618339   # 38.2 deg/s
  phase: 0.0
  duration: 28.272251308900522       # three laps
robot:
  theta: auto
  a: 0.2
  u_max: 0.6
  omega_max: 1.0471975511965976      # 60 deg/s
  initial: {x: 2.4, y: 0.0, psi: 0.0, u: 0.0, omega: 0.0}
profile:
  name: lab
controller:
  preset: default      # never reverses; the paper's law as printed: --preset paper / preset:=paper
  theta: nominal
  period: 0.1
  # The two-robot rostest replays this run in-process with the law alone (no TrackerCore); with
  # the latency estimator on, that replica and the ROS loop adopt the latency at different
  # samples and part by 46 mm (the single-robot loop tests, runner against ROS through
  # TrackerCore, agree with it on). Off here until the replica runs the tracker core.
  estimate_latency: false
metrics:
  reach_threshold: 0.05
