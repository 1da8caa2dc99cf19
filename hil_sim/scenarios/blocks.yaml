# Paper Fig. 5a / Fig. 7 (blocks in roll): 15 cm blocks under the left feet (LF, LH).
name: blocks
seed: 1
duration_s: 5.0
terrain: {type: blocks, block_height_m: 0.15, friction: 0.8}
start:
  posture: {bend_rad: 0.6}
controller: {mode: passive}
