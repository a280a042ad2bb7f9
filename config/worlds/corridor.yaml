# An L-shaped corridor 2.5 m wide (the paper's halls are at least that wide; its map is unknown,
# this one is ours), three boxes, and two other Pioneers driving up and down (Figs. 13-15: "3 boxes,
# 2 moving robots").
# Format: docs/scenario_format.md (the `world` section).
name: corridor
description: "L-shaped corridor 2.5 m wide, three boxes, two moving Pioneers"
obstacles:
  # the long leg along x: y in [-1.25, 1.25], x in [-2, 12]
  - {name: wall_south, type: segment, points: [[-2.0, -1.25], [13.25, -1.25]]}
  - {name: wall_north_1, type: segment, points: [[-2.0, 1.25], [10.75, 1.25]]}
  - {name: wall_west, type: segment, points: [[-2.0, -1.25], [-2.0, 1.25]]}
  # the short leg up along y: x in [10.75, 13.25], y up to 10
  - {name: wall_east, type: segment, points: [[13.25, -1.25], [13.25, 10.0]]}
  - {name: wall_north_2, type: segment, points: [[10.75, 1.25], [10.75, 10.0]]}
  - {name: wall_end, type: segment, points: [[10.75, 10.0], [13.25, 10.0]]}
  - {name: box_1, type: box, center: [5.0, 0.6], size: [0.5, 0.5]}
  - {name: box_2, type: box, center: [8.0, -0.7], size: [0.4, 0.4]}
  - {name: box_3, type: box, center: [12.6, 4.5], size: [0.4, 0.4]}
  - name: pioneer_2
    type: box
    center: [-0.0455, 0.0]
    size: [0.511, 0.425]
    path: {type: pingpong, points: [[11.4, 8.5], [11.4, 3.0]], speed: 0.3}
  - name: pioneer_3
    type: box
    center: [-0.0455, 0.0]
    size: [0.511, 0.425]
    path: {type: pingpong, points: [[1.0, 0.75], [4.0, 0.75]], speed: 0.2}
