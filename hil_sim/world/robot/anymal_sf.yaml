# ANYmal C with the sensorized feet of Valsecchi et al. (RA-L 2020): the one source of robot
# parameters. The bench builds its MuJoCo model from the URDF in example-robot-data plus this
# file (hil_sim/world/model/build_mjcf.py); the host's model reads the same file and puts its
# foot frame at the ankle centre (urdf frame <LEG>_FOOT + ankle_center_in_foot_frame_m).
# Frames: S shank (rigid with the URDF <LEG>_FOOT link, same axes), A ankle (after the pitch
# rotation about S's y), F foot (after the roll rotation about A's x; x forward, z up out of
# the sole). At zero ankle angles S, A and F coincide.
urdf:
  package: example-robot-data
  path: robots/anymal_c_simple_description/urdf/anymal.urdf   # under <cmeel.prefix>/share/
  legs: [LF, RF, LH, RH]
  joints: [HAA, HFE, KFE]          # joint name = <LEG>_<JOINT>
  foot_frame: FOOT                 # URDF link <LEG>_FOOT; its point-foot sphere is removed
  point_foot_geom_radius_m: 0.03   # the URDF sphere replaced by the sensorized foot

actuators:
  torque_limit_nm: 80.0            # every HAA/HFE/KFE drive, symmetric

foot:
  mass_kg: 0.314                   # whole module incl. cabling (paper, Sec. II-A)
  # Split of that mass over the three rigid parts (sums to mass_kg):
  shank_part_mass_kg: 0.100        # F/T sensor, shank PCB, upper yoke (rigid with the shank)
  cross_mass_kg: 0.030             # universal-joint cross (body A)
  sole_part_mass_kg: 0.184         # lower yoke, rim, foam, rubber sole, sole PCB (body F)
  ankle_center_in_foot_frame_m: [0.0, 0.0, 0.0225]   # ankle centre in URDF <LEG>_FOOT frame
  sole:
    size_m: [0.100, 0.060]         # length (x) x width (y), 60 cm^2
    thickness_m: 0.015             # rim + foam + rubber, modelled as one box
    bottom_below_ankle_m: 0.060    # ankle centre to the contact surface along -z of F
    friction_default: 0.8          # rubber on wood; scenarios override per terrain
  ankle:
    pitch_range_deg: [-25.0, 25.0] # ROM 50 deg pitch (paper)
    roll_range_deg: [-15.0, 15.0]  # ROM 30 deg roll
    # Return spring and damping of the Shore-A70 polyurethane tube around the joint.
    pitch_stiffness_nm_per_rad: 4.0
    roll_stiffness_nm_per_rad: 4.0
    pitch_damping_nms_per_rad: 0.05
    roll_damping_nms_per_rad: 0.05
    armature_kgm2: 0.0002          # reflected inertia of the yokes; also keeps 0.5 ms stable
  imu_sole_in_foot_m: [0.0, 0.0, -0.040]    # sole MPU-9250 in F, axes = F
  imu_shank_in_shank_m: [0.0, 0.0, 0.120]   # shank PCB MPU-9250 in S, axes = S
  ft_site: ankle_center            # F/T wrench reported at the ankle centre, in F

simulation:
  timestep_s: 0.0005               # physics step: 0.5 ms (5 steps per 400 Hz control tick)
  integrator: Euler               # semi-implicit; joint damping is integrated implicitly
  gravity_mps2: 9.80665
  friction_cone: pyramidal         # MuJoCo contact friction model (see build_mjcf.py)
  impratio: 1000                   # friction-to-normal impedance ratio: creep < 0.1 mm/s (build_mjcf.py)

# The robot's own proprioception on the robot bus (what a real ANYmal's computer reads; the
# controller's base state is estimated from these, host/src/estimation/).
# Torso IMU at the URDF link below, in that link's axes (robot bus frame TorsoImu, 400 Hz: the
# mean of the physics-rate samples over each 2.5 ms tick). Defaults: an industrial MEMS IMU of
# the kind ANYmal carries, the Xsens MTi 100-series (MTi-100 datasheet and MTi User Manual
# MT0605P, 5th generation, sensor specifications): gyro +-450 deg/s full scale, noise density
# 0.01 deg/s/sqrt(Hz), in-run bias stability 10 deg/h; accelerometer +-20 g (200 m/s^2),
# noise density 60 ug/sqrt(Hz), in-run bias stability 15 ug. The turn-on bias (drawn per seed)
# and the bias random walk (its rate chosen so that the bias wanders by about the in-run
# stability over 100 s) are this model's reading of those figures; quantisation is a 16-bit
# converter over the full scale.
torso_imu:
  link: imu_link
  gyro:
    noise_density_radps_per_sqrthz: 1.745e-4   # 0.01 deg/s/sqrt(Hz)
    turn_on_bias_sd_radps: 3.5e-3              # 0.2 deg/s
    bias_random_walk_radps_per_sqrts: 4.8e-6   # 10 deg/h (4.8e-5 rad/s) over 100 s
    full_scale_radps: 7.854                    # 450 deg/s
    lsb_radps: 2.4e-4                          # 2 * 450 deg/s / 2^16
  accel:
    noise_density_mps2_per_sqrthz: 5.9e-4      # 60 ug/sqrt(Hz)
    turn_on_bias_sd_mps2: 0.02                 # 2 mg
    bias_random_walk_mps2_per_sqrts: 1.5e-5    # 15 ug (1.5e-4 m/s^2) over 100 s
    full_scale_mps2: 196.13                    # 20 g
    lsb_mps2: 6.0e-3                           # 2 * 20 g / 2^16

# Joint encoders of the drives (robot bus JointState): the absolute encoder on the joint
# output quantises the position (18 bit per turn) and adds a little noise; the velocity is
# what the drive computes, the finite difference of successive encoder readings at the
# physics rate through a first-order low-pass (velocity_source: truth sends MuJoCo's velocity
# instead, for comparisons).
joint_encoders:
  position_lsb_rad: 2.397e-5                   # 2 pi / 2^18
  position_noise_sd_rad: 5.0e-6
  velocity_source: differentiated              # or truth
  velocity_filter_hz: 150.0
