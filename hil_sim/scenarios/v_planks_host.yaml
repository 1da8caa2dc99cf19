# The default scenario of `make run`: V planks in pitch with the host controller in lockstep.
name: v_planks_host
seed: 1
duration_s: 10.0
terrain: {type: v_planks, direction: pitch, slopes_deg: [30, 19], friction: 0.8}
start:
  posture: {bend_rad: 0.6, shank_tilt_front_rad: 0.0, shank_tilt_hind_rad: 0.5}
controller: {mode: host, host_timeout_s: 10, kd_nms_per_rad: 8}
robot_bus:
  base_noise: {position_m: 0.0005, orientation_rad: 0.001, linear_velocity_mps: 0.005,
               angular_velocity_radps: 0.005}
