# An open-plan office 12 m x 8 m (ours: the paper's office of Figs. 16-17 is not given): desks
# along the walls, a column, and three people walking — one up and down an aisle, one round a
# loop between the desks, one crossing the room — at most 0.3 m/s (80 % of the office's u_max of
# 0.4 m/s is 0.32: assumption A3).
# Format: docs/scenario_format.md (the `world` section).
name: office
description: "12 x 8 m open-plan office: desks, a column, three walking people"
obstacles:
  - {name: wall_south, type: segment, points: [[-6.0, -4.0], [6.0, -4.0]]}
  - {name: wall_east, type: segment, points: [[6.0, -4.0], [6.0, 4.0]]}
  - {name: wall_north, type: segment, points: [[6.0, 4.0], [-6.0, 4.0]]}
  - {name: wall_west, type: segment, points: [[-6.0, 4.0], [-6.0, -4.0]]}
  - {name: desk_1, type: box, center: [-4.0, 3.4], size: [1.6, 0.8]}
  - {name: desk_2, type: box, center: [0.0, 3.4], size: [1.6, 0.8]}
  - {name: desk_3, type: box, center: [4.0, -3.4], size: [1.6, 0.8]}
  - {name: desk_4, type: box, center: [0.0, -3.4], size: [1.6, 0.8]}
  - {name: column, type: circle, center: [0.0, 0.0], radius: 0.3}
  - name: person_aisle
    type: circle
    radius: 0.22
    path: {type: pingpong, points: [[2.0, -3.5], [2.0, 3.5]], speed: 0.3, phase: 5.909}
  - name: person_loop
    type: circle
    radius: 0.22
    path: {type: loop, points: [[-5.2, -3.2], [-5.2, 0.5], [-2.5, 0.5], [-2.5, -3.2]], speed: 0.25}
  - name: person_crossing
    type: circle
    radius: 0.22
    path: {type: pingpong, points: [[-1.5, 3.0], [1.5, -3.0]], speed: 0.25, phase: 2.0}
