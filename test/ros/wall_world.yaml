# Test world: one wall 3 m ahead of the robot (x = 3, y from -5 to 5); the analytic range of the
# beam at angle b from a laser at (0.02, 0) heading 0 is (3 - 0.02) / cos(b) while it hits the wall.
name: wall
description: "a wall at x = 3 m, for the simulator's scan test"
obstacles:
  - {name: wall, type: segment, points: [[3.0, -5.0], [3.0, 5.0]]}
