# A 10 m x 8 m room with a pillar, two boxes, and a person walking back and forth.
# Format: docs/scenario_format.md (the `world` section).
name: room
description: "10 x 8 m room: 4 walls, a pillar, 2 boxes, one walking person"
obstacles:
  - {name: wall_south, type: segment, points: [[-5.0, -4.0], [5.0, -4.0]]}
  - {name: wall_east, type: segment, points: [[5.0, -4.0], [5.0, 4.0]]}
  - {name: wall_north, type: segment, points: [[5.0, 4.0], [-5.0, 4.0]]}
  - {name: wall_west, type: segment, points: [[-5.0, 4.0], [-5.0, -4.0]]}
  - {name: pillar, type: circle, center: [2.5, 2.0], radius: 0.2}
  - {name: box_1, type: box, center: [-2.5, 2.5], size: [0.6, 0.4], yaw: 0.3}
  - {name: box_2, type: box, center: [3.0, -2.5], size: [0.5, 0.5]}
  - name: person_1
    type: circle
    radius: 0.25
    path: {type: pingpong, points: [[-3.0, -1.5], [3.0, -1.5]], speed: 0.4}
