# footd against the HIL bench: both buses are Unix sockets in the bench's run folder, and the
# loop runs in lockstep with the bench (one tick per LockstepSync). Start the bench first.
robot_params: ../../hil_sim/world/robot/anymal_sf.yaml   # shared with the bench's MuJoCo model
links:
  bench_dir: /tmp/sf_bench          # <run_dir>/foot_bus.sock and <run_dir>/robot_bus.sock
loop:
  clock: lockstep
  sync_timeout_s: 10.0
controller:
  mode: terrain_aware               # or standard; SIGUSR1 / SIGUSR2 switch at run time
  gamma: 0.25
  mu: 0.5
  lambda_min_n: 5.0
  torque_limit_nm: 80.0
  solver: eiquadprog
standing:
  height_m: 0.46
  stand_up_s: 2.0
feet:
  stale_after_ms: 20
  state_rate_hz: 400
failsafe:
  hold_ticks: 10
  recover_ticks: 40
log:
  health_period_s: 1.0
