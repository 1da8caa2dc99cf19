# Paper Fig. 7 (blocks in pitch): the 15 cm blocks under the front feet (LF, RF). The base
# starts pitched to the feet's plane; the hind shanks lean back so the hind feet stay behind
# the CoM (upright shanks put them 20 cm forward and the robot tips over backwards).
name: blocks_front
seed: 1
duration_s: 5.0
terrain: {type: blocks, block_height_m: 0.15, side: front, friction: 0.8}
start:
  posture: {bend_rad: 0.6, shank_tilt_front_rad: 0.0, shank_tilt_hind_rad: 0.3}
controller: {mode: passive}
