# The paper's Fig. 11 set-up (simulated there with MobileSim): a circle of r = 7 m at 0.39 m/s
# (3.19 deg/s), the robot starting at x0 = (-0.25, -0.25) m; on the way one static obstacle, three
# moving ones, then one static and one moving. Our choices (the paper gives no positions): the
# circle centred at (0, 7) so that it starts at the origin; 0.4 m boxes at 25 and 250 degrees;
# people (0.4 m) walking 4 m back and forth across the circle at up to 0.3 m/s at 70, 130, 190 and
# 300 degrees. One lap: 112.9 s.
# Format reference: docs/scenario_format.md.
name: bigcircle
description: "Paper Fig. 11: circle r = 7 m at 0.39 m/s, 2 boxes and 4 people crossing"
trajectory:
  type: circle
  center: [0.0, 7.0]
  radius: 7.0
  angular_rate: 0.05571428571428571   # 0.39 m/s / 7 m = 3.19 deg/s
  phase: -1.5707963267948966
  duration: 112.7741817
duration: 160.0
robot:
  theta: auto
  a: 0.2
  u_max: 0.6
  omega_max: 1.0471975511965976
  initial: {x: -0.25, y: -0.25, psi: 0.0, u: 0.0, omega: 0.0}
profile:
  name: ideal
controller:
  preset: default
  theta: nominal
  period: 0.1
world:
  name: bigcircle
  obstacles:
    - {name: box_1, type: box, center: [2.958, 0.656], size: [0.40, 0.40]}
    - name: person_1
      type: circle
      radius: 0.2
      path: {type: pingpong, points: [[4.698, 5.290], [8.457, 3.922]], speed: 0.30, phase: 0.000}
    - name: person_2
      type: circle
      radius: 0.2
      path: {type: pingpong, points: [[3.830, 10.214], [6.894, 12.785]], speed: 0.30, phase: 1.500}
    - name: person_3
      type: circle
      radius: 0.2
      path: {type: pingpong, points: [[-0.868, 11.924], [-1.563, 15.863]], speed: 0.30, phase: 3.000}
    - {name: box_2, type: box, center: [-6.578, 9.394], size: [0.40, 0.40]}
    - name: person_4
      type: circle
      radius: 0.2
      path: {type: pingpong, points: [[-4.330, 4.500], [-7.794, 2.500]], speed: 0.30, phase: 0.800}
