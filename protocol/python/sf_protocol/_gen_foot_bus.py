"""Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.

The typed messages of the foot bus (sf_protocol.generated gathers them).
"""
import dataclasses

from ._gen_base import Command, CommandStatus, Contact, FootMode, FwError, FwOp, FwState, Hint, ImagePhase, Message, MsgType, NodeId, ParamOp, ParamStatus, can_id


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
