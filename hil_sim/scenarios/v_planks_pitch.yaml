# Paper Fig. 5b / Fig. 7: V-shaped planks in pitch direction, 30 deg under the front feet and
# 19 deg under the hind feet. The hind shanks lean back so both ankles stay inside their ROM.
name: v_planks_pitch
seed: 1
duration_s: 5.0
terrain: {type: v_planks, direction: pitch, slopes_deg: [30, 19], friction: 0.8}
start:
  posture: {bend_rad: 0.6, shank_tilt_front_rad: 0.0, shank_tilt_hind_rad: 0.5}
controller: {mode: passive}
