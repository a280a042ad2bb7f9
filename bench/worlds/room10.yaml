# Benchmark world: the room with 10 people walking back and forth (scripts/bench_sim_node.sh).
name: room10
description: "10 x 8 m room, 3 boxes, 10 moving people"
obstacles:
  - {name: wall_0, type: segment, points: [[-5, -4], [5, -4]]}
  - {name: wall_1, type: segment, points: [[5, -4], [5, 4]]}
  - {name: wall_2, type: segment, points: [[5, 4], [-5, 4]]}
  - {name: wall_3, type: segment, points: [[-5, 4], [-5, -4]]}
  - {name: box_0, type: box, center: [-3, 2.5], size: [0.5, 0.5]}
  - {name: box_1, type: box, center: [0, 2.5], size: [0.5, 0.5]}
  - {name: box_2, type: box, center: [3, 2.5], size: [0.5, 0.5]}
  - {name: person_0, type: circle, radius: 0.25, path: {type: pingpong, points: [[-4.0, -3.50], [4.0, -3.50]], speed: 0.30}}
  - {name: person_1, type: circle, radius: 0.25, path: {type: pingpong, points: [[-4.0, -2.80], [4.0, -2.80]], speed: 0.32}}
  - {name: person_2, type: circle, radius: 0.25, path: {type: pingpong, points: [[-4.0, -2.10], [4.0, -2.10]], speed: 0.34}}
  - {name: person_3, type: circle, radius: 0.25, path: {type: pingpong, points: [[-4.0, -1.40], [4.0, -1.40]], speed: 0.36}}
  - {name: person_4, type: circle, radius: 0.25, path: {type: pingpong, points: [[-4.0, -0.70], [4.0, -0.70]], speed: 0.38}}
  - {name: person_5, type: circle, radius: 0.25, path: {type: pingpong, points: [[-4.0, 0.00], [4.0, 0.00]], speed: 0.40}}
  - {name: person_6, type: circle, radius: 0.25, path: {type: pingpong, points: [[-4.0, 0.70], [4.0, 0.70]], speed: 0.42}}
  - {name: person_7, type: circle, radius: 0.25, path: {type: pingpong, points: [[-4.0, 1.40], [4.0, 1.40]], speed: 0.44}}
  - {name: person_8, type: circle, radius: 0.25, path: {type: pingpong, points: [[-4.0, 2.10], [4.0, 2.10]], speed: 0.46}}
  - {name: person_9, type: circle, radius: 0.25, path: {type: pingpong, points: [[-4.0, 2.80], [4.0, 2.80]], speed: 0.48}}
