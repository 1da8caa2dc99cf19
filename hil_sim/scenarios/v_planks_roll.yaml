# V-shaped planks in roll direction: 30 deg under the left feet, 19 deg under the right feet;
# the legs are abducted so the ankles' +-15 deg roll ROM suffices.
name: v_planks_roll
seed: 1
duration_s: 5.0
terrain: {type: v_planks, direction: roll, slopes_deg: [30, 19], friction: 0.8}
start:
  posture: {bend_rad: 0.6, haa_left_rad: 0.2, haa_right_rad: 0.4}
controller: {mode: passive}
