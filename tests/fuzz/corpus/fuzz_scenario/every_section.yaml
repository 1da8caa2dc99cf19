name: s
seed: 18446744073709551615
duration_s: 1
terrain: {type: stones, stone_spacing_m: 0.2, stone_radius_m: [0.05, 0.1]}
start: {base_xy_m: [0, 1], posture: {bend_rad: 0.5}}
outputs: {candump: false}
feet: {images: imgs}
faults:
  - {bus: robot, kind: corrupt, probability: 0.1}
