# footd on the robot: the feet on SocketCAN can0 (CAN FD, 1/5 Mbit/s), the robot bus on can1,
# the loop paced by the wall clock at 400 Hz.
robot_params: ../../hil_sim/world/robot/anymal_sf.yaml
links:
  foot_bus: {type: socketcan, interface: can0}
  robot_bus: {type: socketcan, interface: can1}
loop:
  clock: wall
controller:
  mode: terrain_aware
  gamma: 0.25
standing:
  height_m: 0.46
  stand_up_s: 3.0
log:
  file: /var/log/footd.log
  health_period_s: 1.0
