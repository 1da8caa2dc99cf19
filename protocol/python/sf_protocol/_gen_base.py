"""Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.

The protocol's constants for Python: message types, nodes, the ID layout, choices as
IntEnums, scales, and the base of the typed messages (sf_protocol.generated gathers them).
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
