"""Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.

The protocol's constants for Python: message types, nodes, the ID layout, choices as
IntEnums, scales; one typed message per type (a dataclass) over cantools' signal dicts.
"""
import dataclasses
import enum

NODE_BITS = 4
NODE_MASK = 0xF
FEET = ('LF', 'RF', 'LH', 'RH')
BRS = True


def can_id(msg_type, node):
    """CAN ID = (type << NODE_BITS) | node."""
    return (int(msg_type) << NODE_BITS) | int(node)


def split_id(can_id):
    """(type, node) of a CAN ID."""
    return can_id >> NODE_BITS, can_id & NODE_MASK


class Node(enum.IntEnum):
    HOST = 0
    LF = 1
    RF = 2
    LH = 3
    RH = 4
    ALL = 15


class MsgType(enum.IntEnum):
    TimeSync = 0x01
    FootState = 0x02
    ContactHint = 0x03
    RawImu = 0x04
    RawAdc = 0x05
    Heartbeat = 0x06
    FootCommand = 0x07
    ParamRequest = 0x08
    ParamReply = 0x09
    FwUpdateControl = 0x0A
    FwUpdateData = 0x0B
    FwUpdateStatus = 0x0C
    JointTorqueCmd = 0x21
    JointState = 0x22


CONSTANTS = {'g': 9.80665, 'imu_accel_lsb_per_g': 2048.0, 'imu_gyro_lsb_per_dps': 16.4}


class Contact(enum.IntEnum):
    SWING = 0
    STANCE = 1
    UNKNOWN = 2


class Hint(enum.IntEnum):
    NONE = 0
    SWING = 1
    STANCE = 2


class NodeId(enum.IntEnum):
    LF = 1
    RF = 2
    LH = 3
    RH = 4


class FootMode(enum.IntEnum):
    IDLE = 0
    STREAM = 1
    STREAM_RAW = 2


class Command(enum.IntEnum):
    NOP = 0
    SET_MODE = 1
    TARE = 2
    REBOOT = 3
    CLEAR_FAULTS = 4


class CommandStatus(enum.IntEnum):
    OK = 0
    REFUSED_LOADED = 1
    BAD_ARGUMENT = 2


class ParamOp(enum.IntEnum):
    GET = 0
    SET = 1
    SAVE = 2


class ParamStatus(enum.IntEnum):
    OK = 0
    UNKNOWN_ID = 1
    OUT_OF_RANGE = 2
    READ_ONLY = 3
    FLASH_ERROR = 4
    REFUSED_LOADED = 5
    BUSY = 6


class FwOp(enum.IntEnum):
    BEGIN = 0
    COMMIT = 1
    ABORT = 2
    INSTALL = 3
    CONFIRM = 4


class FwState(enum.IntEnum):
    IDLE = 0
    RECEIVING = 1
    VERIFIED = 2
    ERROR = 3
    ABORTED = 4
    ERASING = 5
    INSTALLING = 6


class FwError(enum.IntEnum):
    NONE = 0
    BAD_OFFSET = 1
    TOO_LARGE = 2
    FLASH = 3
    CRC_MISMATCH = 4
    NOT_STARTED = 5
    REPEATED = 6
    WRONG_BOARD = 7
    TRUNCATED = 8
    NOT_APPLICATION = 9
    DOWNGRADE = 10
    IMAGE_CRC = 11
    UNCONFIRMED = 12


class ImagePhase(enum.IntEnum):
    IDLE = 0
    INSTALLING = 1
    TRIAL = 2
    CONFIRMED = 3
    REVERTING = 4
    REVERTED = 5
    BOOTLOADER = 6


class EndReason(enum.IntEnum):
    COMPLETE = 0
    ABORTED = 1


class JointMode(enum.IntEnum):
    TORQUE = 0
    DAMPING = 1


# (message type name, signal name) -> (scale, offset, minimum, maximum) of scaled signals.
SCALES = {
    ('FootState', 'SoleQuat_W'): (3.051850947599719e-05, 0.0, -1.0, 1.0),
    ('FootState', 'SoleQuat_X'): (3.051850947599719e-05, 0.0, -1.0, 1.0),
    ('FootState', 'SoleQuat_Y'): (3.051850947599719e-05, 0.0, -1.0, 1.0),
    ('FootState', 'SoleQuat_Z'): (3.051850947599719e-05, 0.0, -1.0, 1.0),
    ('FootState', 'ShankQuat_W'): (3.051850947599719e-05, 0.0, -1.0, 1.0),
    ('FootState', 'ShankQuat_X'): (3.051850947599719e-05, 0.0, -1.0, 1.0),
    ('FootState', 'ShankQuat_Y'): (3.051850947599719e-05, 0.0, -1.0, 1.0),
    ('FootState', 'ShankQuat_Z'): (3.051850947599719e-05, 0.0, -1.0, 1.0),
    ('FootState', 'Force_X'): (0.02, 0.0, -600.0, 600.0),
    ('FootState', 'Force_Y'): (0.02, 0.0, -600.0, 600.0),
    ('FootState', 'Force_Z'): (0.04, 0.0, -1300.0, 1300.0),
    ('FootState', 'Torque_X'): (0.001, 0.0, -20.0, 20.0),
    ('FootState', 'Torque_Y'): (0.001, 0.0, -20.0, 20.0),
    ('FootState', 'Torque_Z'): (0.001, 0.0, -20.0, 20.0),
    ('RawImu', 'SoleAccel_X'): (0.0047884033203125, 0.0, -156.9064, 156.9016115966797),
    ('RawImu', 'SoleAccel_Y'): (0.0047884033203125, 0.0, -156.9064, 156.9016115966797),
    ('RawImu', 'SoleAccel_Z'): (0.0047884033203125, 0.0, -156.9064, 156.9016115966797),
    ('RawImu', 'ShankAccel_X'): (0.0047884033203125, 0.0, -156.9064, 156.9016115966797),
    ('RawImu', 'ShankAccel_Y'): (0.0047884033203125, 0.0, -156.9064, 156.9016115966797),
    ('RawImu', 'ShankAccel_Z'): (0.0047884033203125, 0.0, -156.9064, 156.9016115966797),
    ('RawImu', 'SoleGyro_X'): (0.0010642251536550791, 0.0, -34.87252983496963, 34.87146560981598),
    ('RawImu', 'SoleGyro_Y'): (0.0010642251536550791, 0.0, -34.87252983496963, 34.87146560981598),
    ('RawImu', 'SoleGyro_Z'): (0.0010642251536550791, 0.0, -34.87252983496963, 34.87146560981598),
    ('RawImu', 'ShankGyro_X'): (0.0010642251536550791, 0.0, -34.87252983496963, 34.87146560981598),
    ('RawImu', 'ShankGyro_Y'): (0.0010642251536550791, 0.0, -34.87252983496963, 34.87146560981598),
    ('RawImu', 'ShankGyro_Z'): (0.0010642251536550791, 0.0, -34.87252983496963, 34.87146560981598),
    ('RawImu', 'SoleTemp'): (0.01, 0.0, -100.0, 150.0),
    ('RawImu', 'ShankTemp'): (0.01, 0.0, -100.0, 150.0),
    ('JointTorqueCmd', 'Torque_HAA'): (0.01, 0.0, -80.0, 80.0),
    ('JointTorqueCmd', 'Torque_HFE'): (0.01, 0.0, -80.0, 80.0),
    ('JointTorqueCmd', 'Torque_KFE'): (0.01, 0.0, -80.0, 80.0),
    ('JointState', 'Position_HAA'): (1e-06, 0.0, -9.42477796076938, 9.42477796076938),
    ('JointState', 'Position_HFE'): (1e-06, 0.0, -9.42477796076938, 9.42477796076938),
    ('JointState', 'Position_KFE'): (1e-06, 0.0, -9.42477796076938, 9.42477796076938),
    ('JointState', 'Velocity_HAA'): (0.001, 0.0, -32.0, 32.0),
    ('JointState', 'Velocity_HFE'): (0.001, 0.0, -32.0, 32.0),
    ('JointState', 'Velocity_KFE'): (0.001, 0.0, -32.0, 32.0),
    ('JointState', 'Torque_HAA'): (0.01, 0.0, -300.0, 300.0),
    ('JointState', 'Torque_HFE'): (0.01, 0.0, -300.0, 300.0),
    ('JointState', 'Torque_KFE'): (0.01, 0.0, -300.0, 300.0),
    ('BaseStatePose', 'Position_X'): (1e-05, 0.0, -20000.0, 20000.0),
    ('BaseStatePose', 'Position_Y'): (1e-05, 0.0, -20000.0, 20000.0),
    ('BaseStatePose', 'Position_Z'): (1e-05, 0.0, -20000.0, 20000.0),
    ('BaseStatePose', 'Quat_W'): (3.051850947599719e-05, 0.0, -1.0, 1.0),
    ('BaseStatePose', 'Quat_X'): (3.051850947599719e-05, 0.0, -1.0, 1.0),
    ('BaseStatePose', 'Quat_Y'): (3.051850947599719e-05, 0.0, -1.0, 1.0),
    ('BaseStatePose', 'Quat_Z'): (3.051850947599719e-05, 0.0, -1.0, 1.0),
    ('BaseStateTwist', 'LinVel_X'): (0.001, 0.0, -32.0, 32.0),
    ('BaseStateTwist', 'LinVel_Y'): (0.001, 0.0, -32.0, 32.0),
    ('BaseStateTwist', 'LinVel_Z'): (0.001, 0.0, -32.0, 32.0),
    ('BaseStateTwist', 'AngVel_X'): (0.001, 0.0, -32.0, 32.0),
    ('BaseStateTwist', 'AngVel_Y'): (0.001, 0.0, -32.0, 32.0),
    ('BaseStateTwist', 'AngVel_Z'): (0.001, 0.0, -32.0, 32.0),
    ('TorsoImu', 'AngRate_X'): (1e-06, 0.0, -20.0, 20.0),
    ('TorsoImu', 'AngRate_Y'): (1e-06, 0.0, -20.0, 20.0),
    ('TorsoImu', 'AngRate_Z'): (1e-06, 0.0, -20.0, 20.0),
    ('TorsoImu', 'SpecForce_X'): (1e-05, 0.0, -400.0, 400.0),
    ('TorsoImu', 'SpecForce_Y'): (1e-05, 0.0, -400.0, 400.0),
    ('TorsoImu', 'SpecForce_Z'): (1e-05, 0.0, -400.0, 400.0),
}


class Message:
    """Base of the typed messages: fields in signal order (SIGNALS, _TYPES)."""
    SIGNALS = ()
    _TYPES = ()

    @classmethod
    def from_signals(cls, values):
        """From a cantools signal dict (decode_choices=False)."""
        return cls(*(t(values[n]) for t, n in zip(cls._TYPES, cls.SIGNALS)))

    def to_signals(self):
        """To a cantools signal dict (E2E signals 0)."""
        out = {'E2eCounter': 0, 'E2eCrc': 0}
        for n, f in zip(self.SIGNALS, dataclasses.fields(self)):
            v = getattr(self, f.name)
            out[n] = v if isinstance(v, float) else int(v)
        return out


@dataclasses.dataclass
class TimeSync(Message):
    """Host time base, broadcast; feet stamp samples with it."""
    host_time_us: int = 0
    NAME = 'TimeSync'
    ID = 0x01F
    BYTES = 16
    RATE_HZ = 100  # nominal; 0 = on event
    BUS = 'foot'
    SIGNALS = ('HostTime_us',)
    _TYPES = (int,)


@dataclasses.dataclass
class FootState(Message):
    """Foot state at 400 Hz: filtered orientations, calibrated wrench at the ankle centre, contact, validity and faults."""
    sample_time_us: int = 0
    sole_quat_w: float = 0.0
    sole_quat_x: float = 0.0
    sole_quat_y: float = 0.0
    sole_quat_z: float = 0.0
    shank_quat_w: float = 0.0
    shank_quat_x: float = 0.0
    shank_quat_y: float = 0.0
    shank_quat_z: float = 0.0
    force_x: float = 0.0
    force_y: float = 0.0
    force_z: float = 0.0
    torque_x: float = 0.0
    torque_y: float = 0.0
    torque_z: float = 0.0
    contact: Contact = Contact.SWING
    contact_hint: Hint = Hint.NONE
    orientation_valid: bool = False
    shank_valid: bool = False
    wrench_valid: bool = False
    accel_accepted: bool = False
    saturated_fxy: bool = False
    saturated_fz: bool = False
    saturated_torque: bool = False
    fault_imu_sole: bool = False
    fault_imu_shank: bool = False
    fault_adc: bool = False
    fault_config: bool = False
    fault_can: bool = False
    adc_samples: int = 0
    NAME = 'FootState'
    FOOT_NAMES = ('FootState_LF', 'FootState_RF', 'FootState_LH', 'FootState_RH',)  # leg order
    TYPE = MsgType.FootState
    BYTES = 48
    RATE_HZ = 400  # nominal; 0 = on event
    BUS = 'foot'
    SIGNALS = ('SampleTime_us', 'SoleQuat_W', 'SoleQuat_X', 'SoleQuat_Y', 'SoleQuat_Z', 'ShankQuat_W', 'ShankQuat_X', 'ShankQuat_Y', 'ShankQuat_Z', 'Force_X', 'Force_Y', 'Force_Z', 'Torque_X', 'Torque_Y', 'Torque_Z', 'Contact', 'ContactHint', 'OrientationValid', 'ShankValid', 'WrenchValid', 'AccelAccepted', 'Saturated_Fxy', 'Saturated_Fz', 'Saturated_Torque', 'Fault_ImuSole', 'Fault_ImuShank', 'Fault_Adc', 'Fault_Config', 'Fault_Can', 'AdcSamples',)
    _TYPES = (int, float, float, float, float, float, float, float, float, float, float, float, float, float, float, Contact, Hint, bool, bool, bool, bool, bool, bool, bool, bool, bool, bool, bool, bool, int,)

    @staticmethod
    def id(node):
        return can_id(MsgType.FootState, node)


@dataclasses.dataclass
class ContactHint(Message):
    """Stance/swing hint from the gait schedule, broadcast."""
    hint_lf: Hint = Hint.NONE
    hint_rf: Hint = Hint.NONE
    hint_lh: Hint = Hint.NONE
    hint_rh: Hint = Hint.NONE
    NAME = 'ContactHint'
    ID = 0x03F
    BYTES = 8
    RATE_HZ = 400  # nominal; 0 = on event
    BUS = 'foot'
    SIGNALS = ('Hint_LF', 'Hint_RF', 'Hint_LH', 'Hint_RH',)
    _TYPES = (Hint, Hint, Hint, Hint,)


@dataclasses.dataclass
class RawImu(Message):
    """Raw IMU samples of both MPU-9250s (diagnostics, on request up to 1 kHz)."""
    sample_time_us: int = 0
    sole_accel_x: float = 0.0
    sole_accel_y: float = 0.0
    sole_accel_z: float = 0.0
    shank_accel_x: float = 0.0
    shank_accel_y: float = 0.0
    shank_accel_z: float = 0.0
    sole_gyro_x: float = 0.0
    sole_gyro_y: float = 0.0
    sole_gyro_z: float = 0.0
    shank_gyro_x: float = 0.0
    shank_gyro_y: float = 0.0
    shank_gyro_z: float = 0.0
    sole_temp: float = 0.0
    shank_temp: float = 0.0
    NAME = 'RawImu'
    FOOT_NAMES = ('RawImu_LF', 'RawImu_RF', 'RawImu_LH', 'RawImu_RH',)  # leg order
    TYPE = MsgType.RawImu
    BYTES = 48
    RATE_HZ = 1000  # nominal; 0 = on event
    BUS = 'foot'
    SIGNALS = ('SampleTime_us', 'SoleAccel_X', 'SoleAccel_Y', 'SoleAccel_Z', 'ShankAccel_X', 'ShankAccel_Y', 'ShankAccel_Z', 'SoleGyro_X', 'SoleGyro_Y', 'SoleGyro_Z', 'ShankGyro_X', 'ShankGyro_Y', 'ShankGyro_Z', 'SoleTemp', 'ShankTemp',)
    _TYPES = (int, float, float, float, float, float, float, float, float, float, float, float, float, float, float,)

    @staticmethod
    def id(node):
        return can_id(MsgType.RawImu, node)


@dataclasses.dataclass
class RawAdc(Message):
    """Raw ADS131M06 bridge codes and status word (diagnostics, on request)."""
    sample_time_us: int = 0
    bridge0: int = 0
    bridge1: int = 0
    bridge2: int = 0
    bridge3: int = 0
    bridge4: int = 0
    bridge5: int = 0
    adc_status: int = 0
    NAME = 'RawAdc'
    FOOT_NAMES = ('RawAdc_LF', 'RawAdc_RF', 'RawAdc_LH', 'RawAdc_RH',)  # leg order
    TYPE = MsgType.RawAdc
    BYTES = 32
    RATE_HZ = 400  # nominal; 0 = on event
    BUS = 'foot'
    SIGNALS = ('SampleTime_us', 'Bridge0', 'Bridge1', 'Bridge2', 'Bridge3', 'Bridge4', 'Bridge5', 'AdcStatus',)
    _TYPES = (int, int, int, int, int, int, int, int,)

    @staticmethod
    def id(node):
        return can_id(MsgType.RawAdc, node)


@dataclasses.dataclass
class Heartbeat(Message):
    """Status at 10 Hz: version, uptime, loop timing, health counters."""
    fw_version_major: int = 0
    fw_version_minor: int = 0
    fw_version_patch: int = 0
    node_id: NodeId = NodeId.LF
    mode: FootMode = FootMode.IDLE
    uptime_ms: int = 0
    tick_cycles_mean: int = 0
    tick_cycles_max: int = 0
    imu_sole_faults: int = 0
    imu_shank_faults: int = 0
    adc_crc_errors: int = 0
    adc_status_errors: int = 0
    can_rx_lost: int = 0
    can_tx_dropped: int = 0
    reinits: int = 0
    reboots: int = 0
    config_valid: bool = False
    imu_sole_ok: bool = False
    imu_shank_ok: bool = False
    adc_ok: bool = False
    state_rate_hz: int = 0
    build_id: int = 0
    image_phase: ImagePhase = ImagePhase.IDLE
    last_command: Command = Command.NOP
    last_command_status: CommandStatus = CommandStatus.OK
    commands_refused: int = 0
    config_page_b: bool = False
    NAME = 'Heartbeat'
    FOOT_NAMES = ('Heartbeat_LF', 'Heartbeat_RF', 'Heartbeat_LH', 'Heartbeat_RH',)  # leg order
    TYPE = MsgType.Heartbeat
    BYTES = 48
    RATE_HZ = 10  # nominal; 0 = on event
    BUS = 'foot'
    SIGNALS = ('FwVersionMajor', 'FwVersionMinor', 'FwVersionPatch', 'NodeId', 'Mode', 'Uptime_ms', 'TickCyclesMean', 'TickCyclesMax', 'ImuSoleFaults', 'ImuShankFaults', 'AdcCrcErrors', 'AdcStatusErrors', 'CanRxLost', 'CanTxDropped', 'Reinits', 'Reboots', 'ConfigValid', 'ImuSoleOk', 'ImuShankOk', 'AdcOk', 'StateRate_hz', 'BuildId', 'ImagePhase', 'LastCommand', 'LastCommandStatus', 'CommandsRefused', 'ConfigPageB',)
    _TYPES = (int, int, int, NodeId, FootMode, int, int, int, int, int, int, int, int, int, int, int, bool, bool, bool, bool, int, int, ImagePhase, Command, CommandStatus, int, bool,)

    @staticmethod
    def id(node):
        return can_id(MsgType.Heartbeat, node)


@dataclasses.dataclass
class FootCommand(Message):
    """Command to one foot (node ID) or all (0x07F)."""
    command: Command = Command.NOP
    mode: FootMode = FootMode.IDLE
    state_rate_hz: int = 0
    raw_rate_hz: int = 0
    NAME = 'FootCommand'
    FOOT_NAMES = ('FootCommand_LF', 'FootCommand_RF', 'FootCommand_LH', 'FootCommand_RH',)  # leg order
    TYPE = MsgType.FootCommand
    BYTES = 16
    RATE_HZ = 0  # nominal; 0 = on event
    BUS = 'foot'
    SIGNALS = ('Command', 'Mode', 'StateRate_hz', 'RawRate_hz',)
    _TYPES = (Command, FootMode, int, int,)

    @staticmethod
    def id(node):
        return can_id(MsgType.FootCommand, node)


@dataclasses.dataclass
class ParamRequest(Message):
    """Parameter get/set/save."""
    op: ParamOp = ParamOp.GET
    param_id: int = 0
    value: float = 0.0
    NAME = 'ParamRequest'
    FOOT_NAMES = ('ParamRequest_LF', 'ParamRequest_RF', 'ParamRequest_LH', 'ParamRequest_RH',)  # leg order
    TYPE = MsgType.ParamRequest
    BYTES = 16
    RATE_HZ = 0  # nominal; 0 = on event
    BUS = 'foot'
    SIGNALS = ('Op', 'ParamId', 'Value',)
    _TYPES = (ParamOp, int, float,)

    @staticmethod
    def id(node):
        return can_id(MsgType.ParamRequest, node)


@dataclasses.dataclass
class ParamReply(Message):
    """Reply to ParamRequest."""
    op: ParamOp = ParamOp.GET
    param_id: int = 0
    value: float = 0.0
    status: ParamStatus = ParamStatus.OK
    NAME = 'ParamReply'
    FOOT_NAMES = ('ParamReply_LF', 'ParamReply_RF', 'ParamReply_LH', 'ParamReply_RH',)  # leg order
    TYPE = MsgType.ParamReply
    BYTES = 16
    RATE_HZ = 0  # nominal; 0 = on event
    BUS = 'foot'
    SIGNALS = ('Op', 'ParamId', 'Value', 'Status',)
    _TYPES = (ParamOp, int, float, ParamStatus,)

    @staticmethod
    def id(node):
        return can_id(MsgType.ParamReply, node)


@dataclasses.dataclass
class FwUpdateControl(Message):
    """Firmware update: begin (erase staging in the background), commit (verify CRC-32 and the image descriptor), abort, install (journal the request and reboot into the bootloader), confirm (keep the new image)."""
    op: FwOp = FwOp.BEGIN
    image_size: int = 0
    image_crc32: int = 0
    allow_downgrade: bool = False
    NAME = 'FwUpdateControl'
    FOOT_NAMES = ('FwUpdateControl_LF', 'FwUpdateControl_RF', 'FwUpdateControl_LH', 'FwUpdateControl_RH',)  # leg order
    TYPE = MsgType.FwUpdateControl
    BYTES = 16
    RATE_HZ = 0  # nominal; 0 = on event
    BUS = 'foot'
    SIGNALS = ('Op', 'ImageSize', 'ImageCrc32', 'AllowDowngrade',)
    _TYPES = (FwOp, int, int, bool,)

    @staticmethod
    def id(node):
        return can_id(MsgType.FwUpdateControl, node)


@dataclasses.dataclass
class FwUpdateData(Message):
    """Firmware update data chunk of up to 48 bytes at Offset."""
    offset: int = 0
    length: int = 0
    data0: int = 0
    data1: int = 0
    data2: int = 0
    data3: int = 0
    data4: int = 0
    data5: int = 0
    NAME = 'FwUpdateData'
    FOOT_NAMES = ('FwUpdateData_LF', 'FwUpdateData_RF', 'FwUpdateData_LH', 'FwUpdateData_RH',)  # leg order
    TYPE = MsgType.FwUpdateData
    BYTES = 64
    RATE_HZ = 0  # nominal; 0 = on event
    BUS = 'foot'
    SIGNALS = ('Offset', 'Length', 'Data0', 'Data1', 'Data2', 'Data3', 'Data4', 'Data5',)
    _TYPES = (int, int, int, int, int, int, int, int,)

    @staticmethod
    def id(node):
        return can_id(MsgType.FwUpdateData, node)


@dataclasses.dataclass
class FwUpdateStatus(Message):
    """Firmware update progress."""
    state: FwState = FwState.IDLE
    next_offset: int = 0
    error: FwError = FwError.NONE
    NAME = 'FwUpdateStatus'
    FOOT_NAMES = ('FwUpdateStatus_LF', 'FwUpdateStatus_RF', 'FwUpdateStatus_LH', 'FwUpdateStatus_RH',)  # leg order
    TYPE = MsgType.FwUpdateStatus
    BYTES = 16
    RATE_HZ = 0  # nominal; 0 = on event
    BUS = 'foot'
    SIGNALS = ('State', 'NextOffset', 'Error',)
    _TYPES = (FwState, int, FwError,)

    @staticmethod
    def id(node):
        return can_id(MsgType.FwUpdateStatus, node)


@dataclasses.dataclass
class LockstepSync(Message):
    """Bench -> host: all state frames of this control tick are out; compute."""
    tick: int = 0
    sim_time_us: int = 0
    NAME = 'LockstepSync'
    ID = 0x200
    BYTES = 16
    RATE_HZ = 400  # nominal; 0 = on event
    BUS = 'robot'
    SIGNALS = ('Tick', 'SimTime_us',)
    _TYPES = (int, int,)


@dataclasses.dataclass
class LockstepDone(Message):
    """Host -> bench: commands for Tick sent."""
    tick: int = 0
    NAME = 'LockstepDone'
    ID = 0x201
    BYTES = 8
    RATE_HZ = 400  # nominal; 0 = on event
    BUS = 'robot'
    SIGNALS = ('Tick',)
    _TYPES = (int,)


@dataclasses.dataclass
class LockstepEnd(Message):
    """Bench -> host: the run is over (sent once, after the last tick, before the bench closes its buses)."""
    tick: int = 0
    reason: EndReason = EndReason.COMPLETE
    NAME = 'LockstepEnd'
    ID = 0x202
    BYTES = 8
    RATE_HZ = 0  # nominal; 0 = on event
    BUS = 'robot'
    SIGNALS = ('Tick', 'Reason',)
    _TYPES = (int, EndReason,)


@dataclasses.dataclass
class JointTorqueCmd(Message):
    """Torque command for the <foot> leg."""
    tick: int = 0
    torque_haa: float = 0.0
    torque_hfe: float = 0.0
    torque_kfe: float = 0.0
    mode: JointMode = JointMode.TORQUE
    NAME = 'JointTorqueCmd'
    FOOT_NAMES = ('JointTorqueCmd_LF', 'JointTorqueCmd_RF', 'JointTorqueCmd_LH', 'JointTorqueCmd_RH',)  # leg order
    TYPE = MsgType.JointTorqueCmd
    BYTES = 16
    RATE_HZ = 400  # nominal; 0 = on event
    BUS = 'robot'
    SIGNALS = ('Tick', 'Torque_HAA', 'Torque_HFE', 'Torque_KFE', 'Mode',)
    _TYPES = (int, float, float, float, JointMode,)

    @staticmethod
    def id(node):
        return can_id(MsgType.JointTorqueCmd, node)


@dataclasses.dataclass
class JointState(Message):
    """Measured joint state of the <foot> leg."""
    tick: int = 0
    position_haa: float = 0.0
    position_hfe: float = 0.0
    position_kfe: float = 0.0
    velocity_haa: float = 0.0
    velocity_hfe: float = 0.0
    velocity_kfe: float = 0.0
    torque_haa: float = 0.0
    torque_hfe: float = 0.0
    torque_kfe: float = 0.0
    NAME = 'JointState'
    FOOT_NAMES = ('JointState_LF', 'JointState_RF', 'JointState_LH', 'JointState_RH',)  # leg order
    TYPE = MsgType.JointState
    BYTES = 32
    RATE_HZ = 400  # nominal; 0 = on event
    BUS = 'robot'
    SIGNALS = ('Tick', 'Position_HAA', 'Position_HFE', 'Position_KFE', 'Velocity_HAA', 'Velocity_HFE', 'Velocity_KFE', 'Torque_HAA', 'Torque_HFE', 'Torque_KFE',)
    _TYPES = (int, float, float, float, float, float, float, float, float, float,)

    @staticmethod
    def id(node):
        return can_id(MsgType.JointState, node)


@dataclasses.dataclass
class BaseStatePose(Message):
    """Estimated base pose in world frame W."""
    tick: int = 0
    position_x: float = 0.0
    position_y: float = 0.0
    position_z: float = 0.0
    quat_w: float = 0.0
    quat_x: float = 0.0
    quat_y: float = 0.0
    quat_z: float = 0.0
    NAME = 'BaseStatePose'
    ID = 0x230
    BYTES = 32
    RATE_HZ = 400  # nominal; 0 = on event
    BUS = 'robot'
    SIGNALS = ('Tick', 'Position_X', 'Position_Y', 'Position_Z', 'Quat_W', 'Quat_X', 'Quat_Y', 'Quat_Z',)
    _TYPES = (int, float, float, float, float, float, float, float,)


@dataclasses.dataclass
class BaseStateTwist(Message):
    """Estimated base twist: linear velocity in W, angular in base frame B."""
    tick: int = 0
    lin_vel_x: float = 0.0
    lin_vel_y: float = 0.0
    lin_vel_z: float = 0.0
    ang_vel_x: float = 0.0
    ang_vel_y: float = 0.0
    ang_vel_z: float = 0.0
    NAME = 'BaseStateTwist'
    ID = 0x231
    BYTES = 24
    RATE_HZ = 400  # nominal; 0 = on event
    BUS = 'robot'
    SIGNALS = ('Tick', 'LinVel_X', 'LinVel_Y', 'LinVel_Z', 'AngVel_X', 'AngVel_Y', 'AngVel_Z',)
    _TYPES = (int, float, float, float, float, float, float,)


@dataclasses.dataclass
class TorsoImu(Message):
    """Torso IMU at the URDF imu_link: angular rate and specific force, one sample per 400 Hz tick."""
    tick: int = 0
    ang_rate_x: float = 0.0
    ang_rate_y: float = 0.0
    ang_rate_z: float = 0.0
    spec_force_x: float = 0.0
    spec_force_y: float = 0.0
    spec_force_z: float = 0.0
    saturated_gyro: bool = False
    saturated_accel: bool = False
    device_error: bool = False
    NAME = 'TorsoImu'
    ID = 0x232
    BYTES = 32
    RATE_HZ = 400  # nominal; 0 = on event
    BUS = 'robot'
    SIGNALS = ('Tick', 'AngRate_X', 'AngRate_Y', 'AngRate_Z', 'SpecForce_X', 'SpecForce_Y', 'SpecForce_Z', 'Saturated_Gyro', 'Saturated_Accel', 'DeviceError',)
    _TYPES = (int, float, float, float, float, float, float, bool, bool, bool,)


MESSAGES = (TimeSync, FootState, ContactHint, RawImu, RawAdc, Heartbeat, FootCommand, ParamRequest, ParamReply, FwUpdateControl, FwUpdateData, FwUpdateStatus, LockstepSync, LockstepDone, LockstepEnd, JointTorqueCmd, JointState, BaseStatePose, BaseStateTwist, TorsoImu,)

# CAN ID -> (DBC message name, message type, node) of every message of the protocol.
BY_ID = {
    0x01F: ('TimeSync', TimeSync, 15),
    0x021: ('FootState_LF', FootState, 1),
    0x022: ('FootState_RF', FootState, 2),
    0x023: ('FootState_LH', FootState, 3),
    0x024: ('FootState_RH', FootState, 4),
    0x03F: ('ContactHint', ContactHint, 15),
    0x041: ('RawImu_LF', RawImu, 1),
    0x042: ('RawImu_RF', RawImu, 2),
    0x043: ('RawImu_LH', RawImu, 3),
    0x044: ('RawImu_RH', RawImu, 4),
    0x051: ('RawAdc_LF', RawAdc, 1),
    0x052: ('RawAdc_RF', RawAdc, 2),
    0x053: ('RawAdc_LH', RawAdc, 3),
    0x054: ('RawAdc_RH', RawAdc, 4),
    0x061: ('Heartbeat_LF', Heartbeat, 1),
    0x062: ('Heartbeat_RF', Heartbeat, 2),
    0x063: ('Heartbeat_LH', Heartbeat, 3),
    0x064: ('Heartbeat_RH', Heartbeat, 4),
    0x071: ('FootCommand_LF', FootCommand, 1),
    0x072: ('FootCommand_RF', FootCommand, 2),
    0x073: ('FootCommand_LH', FootCommand, 3),
    0x074: ('FootCommand_RH', FootCommand, 4),
    0x07F: ('FootCommand_ALL', FootCommand, 15),
    0x081: ('ParamRequest_LF', ParamRequest, 1),
    0x082: ('ParamRequest_RF', ParamRequest, 2),
    0x083: ('ParamRequest_LH', ParamRequest, 3),
    0x084: ('ParamRequest_RH', ParamRequest, 4),
    0x091: ('ParamReply_LF', ParamReply, 1),
    0x092: ('ParamReply_RF', ParamReply, 2),
    0x093: ('ParamReply_LH', ParamReply, 3),
    0x094: ('ParamReply_RH', ParamReply, 4),
    0x0A1: ('FwUpdateControl_LF', FwUpdateControl, 1),
    0x0A2: ('FwUpdateControl_RF', FwUpdateControl, 2),
    0x0A3: ('FwUpdateControl_LH', FwUpdateControl, 3),
    0x0A4: ('FwUpdateControl_RH', FwUpdateControl, 4),
    0x0B1: ('FwUpdateData_LF', FwUpdateData, 1),
    0x0B2: ('FwUpdateData_RF', FwUpdateData, 2),
    0x0B3: ('FwUpdateData_LH', FwUpdateData, 3),
    0x0B4: ('FwUpdateData_RH', FwUpdateData, 4),
    0x0C1: ('FwUpdateStatus_LF', FwUpdateStatus, 1),
    0x0C2: ('FwUpdateStatus_RF', FwUpdateStatus, 2),
    0x0C3: ('FwUpdateStatus_LH', FwUpdateStatus, 3),
    0x0C4: ('FwUpdateStatus_RH', FwUpdateStatus, 4),
    0x200: ('LockstepSync', LockstepSync, 0),
    0x201: ('LockstepDone', LockstepDone, 0),
    0x202: ('LockstepEnd', LockstepEnd, 0),
    0x211: ('JointTorqueCmd_LF', JointTorqueCmd, 1),
    0x212: ('JointTorqueCmd_RF', JointTorqueCmd, 2),
    0x213: ('JointTorqueCmd_LH', JointTorqueCmd, 3),
    0x214: ('JointTorqueCmd_RH', JointTorqueCmd, 4),
    0x221: ('JointState_LF', JointState, 1),
    0x222: ('JointState_RF', JointState, 2),
    0x223: ('JointState_LH', JointState, 3),
    0x224: ('JointState_RH', JointState, 4),
    0x230: ('BaseStatePose', BaseStatePose, 0),
    0x231: ('BaseStateTwist', BaseStateTwist, 0),
    0x232: ('TorsoImu', TorsoImu, 0),
}
