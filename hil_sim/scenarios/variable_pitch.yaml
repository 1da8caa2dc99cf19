# Paper Fig. 8 / 12: the front plank of the V ramps up (1 deg/s from 19 deg) until the feet
# slip; summary.json gives each foot's slip onset and the plank slope then.
name: variable_pitch
seed: 1
duration_s: 20.0
terrain: {type: variable_pitch, direction: pitch, slopes_deg: [19, 19], ramp_rate_degps: 1.0,
          ramp_max_deg: 40.0, friction: 0.6}
start:
  posture: {bend_rad: 0.6, shank_tilt_front_rad: 0.2, shank_tilt_hind_rad: 0.3}
controller: {mode: passive}
