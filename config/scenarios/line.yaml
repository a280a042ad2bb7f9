# The paper's Fig. 6 set-up, static part: a straight line at u_ref 0.4 m/s with a box on it; the
# robot turns left, goes round it and returns to the line (the paper's second, moving obstacle
# comes with the moving-obstacle issue). Our choices (the paper gives no coordinates): the line
# from (0, 0) to (8, 0) m, a 0.4 m box centred 5 cm right of it at x = 3 m.
# Format reference: docs/scenario_format.md.
name: line
description: "Paper Fig. 6 (static part): line at 0.4 m/s, a box on it at x = 3 m"
trajectory:
  type: line
  start: [0.0, 0.0]
  end: [8.0, 0.0]
  speed: 0.4
duration: 40.0                       # the line takes 20 s; the rest is for the detour
robot:
  theta: auto
  a: 0.2
  u_max: 0.6
  omega_max: 1.0471975511965976      # 60 deg/s
  initial: {x: 0.0, y: 0.0, psi: 0.0, u: 0.0, omega: 0.0}
profile:
  name: ideal
controller:
  preset: default
  theta: nominal
  period: 0.1
world:
  name: line
  obstacles:
    - {name: box, type: box, center: [3.0, -0.05], size: [0.4, 0.4]}
