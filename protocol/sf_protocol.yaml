# The sensorized-feet wire protocol: the one hand-written description of every frame on the
# foot bus and the robot bus. Everything else is generated from it by
# protocol/codegen/gen_protocol.py (`make protocol`) and checked in:
#   foot_bus.dbc                       the interchange file (cantools, SavvyCAN, can.viewer)
#   c/include/sf/protocol.h            C constants: types, nodes, ID layout, lengths, choices, scales
#   c/include/sf/protocol_codec.h, c/protocol_codec.c   C typed codec per message type (cantools)
#   cpp/include/sf/protocol.hpp        C++ constants and typed messages
#   python/sf_protocol/generated.py    Python constants and typed messages
# `make test` fails when a checked-in file differs from what this description generates.
# How to add a message: protocol/README.md ("Adding a message").
#
# Schema (checked by the generator; a wrong key or value is an error naming it):
#   constants: name -> number; usable in the scale/min/max expressions below.
#   choices:   name -> {value: label}; a signal's `choices:` names one set (C/C++/Python enums).
#   messages:  in ID order within each bus. Keys:
#     name, bus (foot|robot), length (bytes, a CAN FD DLC length), comment, rate_hz (nominal
#     rate; omitted = on event), sender, receivers (node names; `foot` = the foot of that
#     instance, `feet` = LF, RF, LH, RH),
#     and the ID: either `type` with `per_foot: true` (one DBC message Name_LF .. Name_RH with
#     ID (type << node_bits) | node), or `type` with `node: broadcast` (one message, ID
#     (type << node_bits) | broadcast), or a fixed `id`. `broadcast:` on a per-foot message
#     adds the all-feet instance Name_ALL, its comment = the message's + this text.
#   signals: E2eCounter and E2eCrc (protocol.e2e) come first in every message, then these,
#     each at the bit after the previous one unless `start` is given. Keys: name, bits,
#     signed, float, scale (number or expression), offset, min, max (default: the raw range,
#     or the choice values), unit, choices, comment, each (a list: one signal per item, `{}`
#     in name and comment replaced by the item).

protocol:
  version: "1.0"
  comment: "Sensorized-feet wire protocol: foot bus (feet <-> host) and robot bus (bench <-> host). CAN FD 1 Mbit/s nominal, 5 Mbit/s data. Semantics: protocol/README.md."
  node_bits: 4                  # CAN ID = (type << 4) | node
  nodes: {HOST: 0, LF: 1, RF: 2, LH: 3, RH: 4, ALL: 15}
  feet: [LF, RF, LH, RH]        # leg order everywhere: node = leg + 1
  dbc_nodes: [HOST, BENCH, LF, RF, LH, RH]
  brs: true                     # every frame: CAN FD with bit-rate switching
  e2e:                          # bytes 0..2 of every frame (protocol/README.md)
    - {name: E2eCounter, bits: 8, comment: "Rolling counter, +1 per frame of this ID, wraps 255 -> 0."}
    - {name: E2eCrc, bits: 16, comment: "CRC-16/CCITT-FALSE over id_lo, id_hi, byte 0, bytes 3..len-1 (protocol/README.md)."}

constants:
  g: 9.80665                    # m/s^2 per g (standard gravity)
  imu_accel_lsb_per_g: 2048     # MPU-9250 at +-16 g (ACCEL_FS_SEL 3)
  imu_gyro_lsb_per_dps: 16.4    # MPU-9250 at +-2000 dps (GYRO_FS_SEL 3), datasheet sensitivity

choices:
  contact: {0: swing, 1: stance, 2: unknown}
  hint: {0: none, 1: swing, 2: stance}
  node_id: {1: LF, 2: RF, 3: LH, 4: RH}
  foot_mode: {0: idle, 1: stream, 2: stream_raw}
  command: {0: nop, 1: set_mode, 2: tare, 3: reboot, 4: clear_faults}
  command_status: {0: ok, 1: refused_loaded, 2: bad_argument}
  param_op: {0: get, 1: set, 2: save}
  param_status: {0: ok, 1: unknown_id, 2: out_of_range, 3: read_only, 4: flash_error, 5: refused_loaded, 6: busy}
  fw_op: {0: begin, 1: commit, 2: abort, 3: install, 4: confirm}
  fw_state: {0: idle, 1: receiving, 2: verified, 3: error, 4: aborted, 5: erasing, 6: installing}
  fw_error: {0: none, 1: bad_offset, 2: too_large, 3: flash, 4: crc_mismatch, 5: not_started, 6: repeated, 7: wrong_board, 8: truncated, 9: not_application, 10: downgrade, 11: image_crc, 12: unconfirmed}
  image_phase: {0: idle, 1: installing, 2: trial, 3: confirmed, 4: reverting, 5: reverted, 6: bootloader}
  end_reason: {0: complete, 1: aborted}
  joint_mode: {0: torque, 1: damping}

messages:
  # ---------------------------------------------------------------- foot bus
  - name: TimeSync
    bus: foot
    type: 0x01
    node: broadcast
    sender: HOST
    receivers: [feet]
    length: 16
    rate_hz: 100
    comment: "Host time base, broadcast; feet stamp samples with it."
    signals:
      - {name: HostTime_us, bits: 64, unit: us, comment: "Host time at the start of this frame's transmission."}

  - name: FootState
    bus: foot
    type: 0x02
    per_foot: true
    sender: foot
    receivers: [HOST]
    length: 48
    rate_hz: 400
    comment: "Foot state at 400 Hz: filtered orientations, calibrated wrench at the ankle centre, contact, validity and faults."
    signals:
      - {name: SampleTime_us, bits: 32, unit: us, comment: "Sample time on the host time base (TimeSync), wraps every 71.6 min."}
      - {name: "SoleQuat_{}", each: [W, X, Y, Z], bits: 16, signed: true, scale: 1 / 32767, min: -1, max: 1,
         comment: "Sole orientation q_FW' (foot frame F in drifting world W') quaternion component {}, Hamilton, w first."}
      - {name: "ShankQuat_{}", each: [W, X, Y, Z], bits: 16, signed: true, scale: 1 / 32767, min: -1, max: 1,
         comment: "Shank orientation q_SW' from the shank IMU filter quaternion component {}, Hamilton, w first."}
      - {name: Force_X, bits: 16, signed: true, scale: 0.02, min: -600, max: 600, unit: N, comment: "Ankle force x in foot frame F."}
      - {name: Force_Y, bits: 16, signed: true, scale: 0.02, min: -600, max: 600, unit: N, comment: "Ankle force y in foot frame F."}
      - {name: Force_Z, bits: 16, signed: true, scale: 0.04, min: -1300, max: 1300, unit: N, comment: "Ankle force z in foot frame F (positive: ground pushes up)."}
      - {name: Torque_X, bits: 16, signed: true, scale: 0.001, min: -20, max: 20, unit: Nm, comment: "Ankle torque x in foot frame F."}
      - {name: Torque_Y, bits: 16, signed: true, scale: 0.001, min: -20, max: 20, unit: Nm, comment: "Ankle torque y in foot frame F."}
      - {name: Torque_Z, bits: 16, signed: true, scale: 0.001, min: -20, max: 20, unit: Nm, comment: "Ankle torque z in foot frame F."}
      - {name: Contact, bits: 2, choices: contact, comment: "Contact state from force hysteresis combined with the host hint."}
      - {name: ContactHint, bits: 2, choices: hint, comment: "Echo of the last host stance/swing hint."}
      - {name: OrientationValid, bits: 1, comment: "1: sole orientation converged and sole IMU healthy."}
      - {name: ShankValid, bits: 1, comment: "1: shank orientation valid."}
      - {name: WrenchValid, bits: 1, comment: "1: wrench from a healthy ADC frame."}
      - {name: AccelAccepted, bits: 1, comment: "1: the filter used the accelerometer this sample (||a|-1g| <= beta_a)."}
      - {name: Saturated_Fxy, bits: 1, comment: "Force x or y beyond 400 N sensor range."}
      - {name: Saturated_Fz, bits: 1, comment: "Force z beyond 1000 N sensor range."}
      - {name: Saturated_Torque, bits: 1, comment: "A torque beyond 10 Nm sensor range."}
      - {name: Fault_ImuSole, bits: 1, comment: "Sole IMU fault active."}
      - {name: Fault_ImuShank, bits: 1, comment: "Shank IMU fault active."}
      - {name: Fault_Adc, bits: 1, comment: "ADC fault active."}
      - {name: Fault_Config, bits: 1, comment: "Config page invalid: defaults in use."}
      - {name: Fault_Can, bits: 1, comment: "CAN TX overflow or RX loss since last heartbeat."}
      - {name: AdcSamples, bits: 4, comment: "ADC conversions averaged into this wrench (decimation)."}

  - name: ContactHint
    bus: foot
    type: 0x03
    node: broadcast
    sender: HOST
    receivers: [feet]
    length: 8
    rate_hz: 400
    comment: "Stance/swing hint from the gait schedule, broadcast."
    signals:
      - {name: "Hint_{}", each: [LF, RF, LH, RH], bits: 2, choices: hint, comment: "Hint for {}."}

  - name: RawImu
    bus: foot
    type: 0x04
    per_foot: true
    sender: foot
    receivers: [HOST]
    length: 48
    rate_hz: 1000
    comment: "Raw IMU samples of both MPU-9250s (diagnostics, on request up to 1 kHz)."
    signals:
      - {name: SampleTime_us, bits: 32, unit: us, comment: "Sample time on the host time base."}
      - {name: "SoleAccel_{}", each: [X, Y, Z], bits: 16, signed: true, scale: g / imu_accel_lsb_per_g, unit: "m/s^2", comment: "Sole IMU raw accelerometer {} (+-16 g range)."}
      - {name: "ShankAccel_{}", each: [X, Y, Z], bits: 16, signed: true, scale: g / imu_accel_lsb_per_g, unit: "m/s^2", comment: "Shank IMU raw accelerometer {} (+-16 g range)."}
      - {name: "SoleGyro_{}", each: [X, Y, Z], bits: 16, signed: true, scale: pi / 180 / imu_gyro_lsb_per_dps, unit: rad/s, comment: "Sole IMU raw gyro {} (+-2000 dps range)."}
      - {name: "ShankGyro_{}", each: [X, Y, Z], bits: 16, signed: true, scale: pi / 180 / imu_gyro_lsb_per_dps, unit: rad/s, comment: "Shank IMU raw gyro {} (+-2000 dps range)."}
      - {name: SoleTemp, bits: 16, signed: true, scale: 0.01, min: -100, max: 150, unit: degC, comment: "Sole IMU die temperature."}
      - {name: ShankTemp, bits: 16, signed: true, scale: 0.01, min: -100, max: 150, unit: degC, comment: "Shank IMU die temperature."}

  - name: RawAdc
    bus: foot
    type: 0x05
    per_foot: true
    sender: foot
    receivers: [HOST]
    length: 32
    rate_hz: 400
    comment: "Raw ADS131M06 bridge codes and status word (diagnostics, on request)."
    signals:
      - {name: SampleTime_us, bits: 32, unit: us, comment: "Sample time on the host time base."}
      - {name: "Bridge{}", each: [0, 1, 2, 3, 4, 5], bits: 24, signed: true, unit: LSB, comment: "Bridge channel {} raw 24-bit code."}
      - {name: AdcStatus, bits: 16, comment: "ADS131M06 STATUS word of this conversion."}

  - name: Heartbeat
    bus: foot
    type: 0x06
    per_foot: true
    sender: foot
    receivers: [HOST]
    length: 48
    rate_hz: 10
    comment: "Status at 10 Hz: version, uptime, loop timing, health counters."
    signals:
      - {name: FwVersionMajor, bits: 8}
      - {name: FwVersionMinor, bits: 8}
      - {name: FwVersionPatch, bits: 8}
      - {name: NodeId, bits: 4, choices: node_id, comment: "Node ID from the config page."}
      - {name: Mode, bits: 4, choices: foot_mode, comment: "Streaming mode."}
      - {name: Uptime_ms, bits: 32, unit: ms, comment: "Time since reset."}
      - {name: TickCyclesMean, bits: 16, unit: cycles, comment: "Mean CPU cycles per 1 ms tick over the last 100 ticks (DWT)."}
      - {name: TickCyclesMax, bits: 16, unit: cycles, comment: "Max CPU cycles per tick over the last 100 ticks, saturating."}
      # The seven saturating fault counters, in this order (host: FootDriver counters).
      - {name: ImuSoleFaults, bits: 16, comment: "Sole IMU fault events since reset (saturating)."}
      - {name: ImuShankFaults, bits: 16, comment: "Shank IMU fault events since reset."}
      - {name: AdcCrcErrors, bits: 16, comment: "ADC output-frame CRC errors."}
      - {name: AdcStatusErrors, bits: 16, comment: "ADC STATUS errors (input CRC fail, reset, missed DRDY)."}
      - {name: CanRxLost, bits: 16, comment: "FDCAN RX FIFO messages lost."}
      - {name: CanTxDropped, bits: 16, comment: "Frames dropped with the TX queue full."}
      - {name: Reinits, bits: 16, comment: "Sensor re-initialisations after failed health checks."}
      - {name: Reboots, bits: 8, comment: "Watchdog resets seen (from RCC reset flags)."}
      - {name: ConfigValid, bits: 1, comment: "1: config page valid; 0: defaults in use."}
      - {name: ImuSoleOk, bits: 1, comment: "Sole IMU identified and healthy."}
      - {name: ImuShankOk, bits: 1, comment: "Shank IMU identified and healthy."}
      - {name: AdcOk, bits: 1, comment: "ADC identified and healthy."}
      - {name: StateRate_hz, bits: 16, unit: Hz, comment: "Current foot state rate."}
      - {name: BuildId, bits: 32, start: 264, comment: "Build ID of the running image (its descriptor: first 4 bytes of the image SHA-256); in the bootloader (ImagePhase bootloader) the CRC-32 of the bootloader's own flash image (boot.bin)."}
      - {name: ImagePhase, bits: 3, choices: image_phase, comment: "Install journal phase of the running image: trial = new image not confirmed yet; bootloader = no application runs, the bootloader answers (FwUpdate* into the staging slot)."}
      - {name: LastCommand, bits: 4, start: 352, choices: command, comment: "The last FootCommand acted on or refused (0: none since reset)."}
      - {name: LastCommandStatus, bits: 4, choices: command_status, comment: "Outcome of LastCommand: ok, refused_loaded (tare with the foot loaded: in stance or hinted stance), bad_argument."}
      - {name: CommandsRefused, bits: 8, comment: "FootCommands refused since reset (saturating)."}
      - {name: ConfigPageB, bits: 1, comment: "1: the config in use came from config page B (page A bad or older); with ConfigValid 0 the defaults are in use."}

  - name: FootCommand
    bus: foot
    type: 0x07
    per_foot: true
    broadcast: " Broadcast to every foot."
    sender: HOST
    receivers: [foot]
    length: 16
    comment: "Command to one foot (node ID) or all (0x07F)."
    signals:
      - {name: Command, bits: 8, choices: command}
      - {name: Mode, bits: 8, choices: foot_mode, comment: "With set_mode."}
      - {name: StateRate_hz, bits: 16, max: 1000, unit: Hz, comment: "With set_mode: foot state rate, divides 1000 or 400 (0: keep)."}
      - {name: RawRate_hz, bits: 16, max: 1000, unit: Hz, comment: "With set_mode: raw diagnostics rate (0: off)."}

  - name: ParamRequest
    bus: foot
    type: 0x08
    per_foot: true
    sender: HOST
    receivers: [foot]
    length: 16
    comment: "Parameter get/set/save."
    signals:
      - {name: Op, bits: 8, choices: param_op}
      - {name: ParamId, bits: 16, comment: "Parameter ID, see protocol/README.md."}
      - {name: Value, bits: 32, float: true, min: -3.4e+38, max: 3.4e+38, comment: "Value for set (IEEE 754 float32)."}

  - name: ParamReply
    bus: foot
    type: 0x09
    per_foot: true
    sender: foot
    receivers: [HOST]
    length: 16
    comment: "Reply to ParamRequest."
    signals:
      - {name: Op, bits: 8, choices: param_op}
      - {name: ParamId, bits: 16}
      - {name: Value, bits: 32, float: true, min: -3.4e+38, max: 3.4e+38, comment: "Current value after the operation."}
      - {name: Status, bits: 8, choices: param_status, comment: "refused_loaded: a calibration set (0x0100-0x0135) or a save while the foot is loaded (stance or hinted stance); busy: a save while the flash is erasing (update begin, another save). A save is answered when the page is written (~25 ms)."}

  - name: FwUpdateControl
    bus: foot
    type: 0x0A
    per_foot: true
    sender: HOST
    receivers: [foot]
    length: 16
    comment: "Firmware update: begin (erase staging in the background), commit (verify CRC-32 and the image descriptor), abort, install (journal the request and reboot into the bootloader), confirm (keep the new image)."
    signals:
      - {name: Op, bits: 8, choices: fw_op}
      - {name: ImageSize, bits: 32, unit: B}
      - {name: ImageCrc32, bits: 32, comment: "CRC-32 (IEEE) of the whole image."}
      - {name: AllowDowngrade, bits: 1, comment: "begin: accept an image older than the running version."}

  - name: FwUpdateData
    bus: foot
    type: 0x0B
    per_foot: true
    sender: HOST
    receivers: [foot]
    length: 64
    comment: "Firmware update data chunk of up to 48 bytes at Offset."
    signals:
      - {name: Offset, bits: 32, unit: B}
      - {name: Length, bits: 8, max: 48, unit: B}
      - {name: Data0, bits: 64, comment: "Image bytes 0..7 of the chunk, little-endian."}
      - {name: Data1, bits: 64, comment: "Image bytes 8..15 of the chunk, little-endian."}
      - {name: Data2, bits: 64, comment: "Image bytes 16..23 of the chunk, little-endian."}
      - {name: Data3, bits: 64, comment: "Image bytes 24..31 of the chunk, little-endian."}
      - {name: Data4, bits: 64, comment: "Image bytes 32..39 of the chunk, little-endian."}
      - {name: Data5, bits: 64, comment: "Image bytes 40..47 of the chunk, little-endian."}

  - name: FwUpdateStatus
    bus: foot
    type: 0x0C
    per_foot: true
    sender: foot
    receivers: [HOST]
    length: 16
    comment: "Firmware update progress."
    signals:
      - {name: State, bits: 8, choices: fw_state, comment: "erasing: begin accepted, the staging area is being erased one page at a time in the background (FootState keeps streaming); receiving once it is erased."}
      - {name: NextOffset, bits: 32, unit: B}
      - {name: Error, bits: 8, choices: fw_error}

  # ---------------------------------------------------------------- robot bus (bench only)
  # IDs above the foot bus's, so one DBC serves both buses.
  - name: LockstepSync
    bus: robot
    id: 0x200
    sender: BENCH
    receivers: [HOST]
    length: 16
    rate_hz: 400
    comment: "Bench -> host: all state frames of this control tick are out; compute."
    signals:
      - {name: Tick, bits: 32}
      - {name: SimTime_us, bits: 64, unit: us}

  - name: LockstepDone
    bus: robot
    id: 0x201
    sender: HOST
    receivers: [BENCH]
    length: 8
    rate_hz: 400
    comment: "Host -> bench: commands for Tick sent."
    signals:
      - {name: Tick, bits: 32}

  - name: LockstepEnd
    bus: robot
    id: 0x202
    sender: BENCH
    receivers: [HOST]
    length: 8
    rate_hz: 0
    comment: "Bench -> host: the run is over (sent once, after the last tick, before the bench closes its buses)."
    signals:
      - {name: Tick, bits: 32, comment: "The last control tick of the run."}
      - {name: Reason, bits: 8, choices: end_reason}

  - name: JointTorqueCmd
    bus: robot
    type: 0x21
    per_foot: true
    sender: HOST
    receivers: [BENCH]
    length: 16
    rate_hz: 400
    comment: "Torque command for the {foot} leg."
    signals:
      - {name: Tick, bits: 32}
      - {name: "Torque_{}", each: [HAA, HFE, KFE], bits: 16, signed: true, scale: 0.01, min: -80, max: 80, unit: Nm}
      - {name: Mode, bits: 8, choices: joint_mode}

  - name: JointState
    bus: robot
    type: 0x22
    per_foot: true
    sender: BENCH
    receivers: [HOST]
    length: 32
    rate_hz: 400
    comment: "Measured joint state of the {foot} leg."
    signals:
      - {name: Tick, bits: 32}
      - {name: "Position_{}", each: [HAA, HFE, KFE], bits: 32, signed: true, scale: 1e-6, min: -3 * pi, max: 3 * pi, unit: rad, comment: "Joint angle {}; the range is the URDF's HFE/KFE limits (+-3 pi), so a fallen robot's angles still decode."}
      - {name: "Velocity_{}", each: [HAA, HFE, KFE], bits: 16, signed: true, scale: 0.001, min: -32, max: 32, unit: rad/s}
      - {name: "Torque_{}", each: [HAA, HFE, KFE], bits: 16, signed: true, scale: 0.01, min: -300, max: 300, unit: Nm}

  - name: BaseStatePose
    bus: robot
    id: 0x230
    sender: BENCH
    receivers: [HOST]
    length: 32
    rate_hz: 400
    comment: "Estimated base pose in world frame W."
    signals:
      - {name: Tick, bits: 32}
      - {name: "Position_{}", each: [X, Y, Z], bits: 32, signed: true, scale: 1e-5, min: -20000, max: 20000, unit: m}
      - {name: "Quat_{}", each: [W, X, Y, Z], bits: 16, signed: true, scale: 1 / 32767, min: -1, max: 1, comment: "Base orientation q_BW quaternion component {}, Hamilton, w first."}

  - name: BaseStateTwist
    bus: robot
    id: 0x231
    sender: BENCH
    receivers: [HOST]
    length: 24
    rate_hz: 400
    comment: "Estimated base twist: linear velocity in W, angular in base frame B."
    signals:
      - {name: Tick, bits: 32}
      - {name: "LinVel_{}", each: [X, Y, Z], bits: 16, signed: true, scale: 0.001, min: -32, max: 32, unit: m/s}
      - {name: "AngVel_{}", each: [X, Y, Z], bits: 16, signed: true, scale: 0.001, min: -32, max: 32, unit: rad/s}

  - name: TorsoImu
    bus: robot
    id: 0x232
    sender: BENCH
    receivers: [HOST]
    length: 32
    rate_hz: 400
    comment: "Torso IMU at the URDF imu_link: angular rate and specific force, one sample per 400 Hz tick."
    signals:
      - {name: Tick, bits: 32}
      - {name: "AngRate_{}", each: [X, Y, Z], bits: 32, signed: true, scale: 1e-6, min: -20, max: 20, unit: rad/s, comment: "Angular rate of imu_link about its {} axis, mean over the tick."}
      - {name: "SpecForce_{}", each: [X, Y, Z], bits: 32, signed: true, scale: 1e-5, min: -400, max: 400, unit: m/s^2, comment: "Specific force (acceleration minus gravity) at imu_link along its {} axis, mean over the tick."}
      - {name: Saturated_Gyro, bits: 1, comment: "A gyro axis hit its full-scale range during the tick."}
      - {name: Saturated_Accel, bits: 1, comment: "An accelerometer axis hit its full-scale range during the tick."}
      - {name: DeviceError, bits: 1, comment: "The IMU reports an internal error; the sample is not to be used."}
