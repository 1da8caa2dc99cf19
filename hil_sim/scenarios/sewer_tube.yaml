# Paper Fig. 5c: a concrete sewer tube, 1 m inner diameter, 3 m long; ANYmal inside, along it.
name: sewer_tube
seed: 1
duration_s: 5.0
terrain: {type: sewer_tube, tube_diameter_m: 1.0, tube_length_m: 3.0, friction: 0.7}
start:
  posture: {bend_rad: 0.6, haa_left_rad: -0.15, haa_right_rad: -0.15}
controller: {mode: passive}
