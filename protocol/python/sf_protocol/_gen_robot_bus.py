"""Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.

The typed messages of the robot bus (sf_protocol.generated gathers them).
"""
import dataclasses

from ._gen_base import EndReason, JointMode, Message, MsgType, can_id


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
