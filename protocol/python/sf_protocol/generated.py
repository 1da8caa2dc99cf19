"""Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit.

The protocol's constants for Python: message types, nodes, the ID layout, choices as
IntEnums, scales; one typed message per type (a dataclass) over cantools' signal dicts.
"""
from ._gen_base import (NODE_BITS, NODE_MASK, FEET, BRS, can_id, split_id, Node, MsgType, CONSTANTS, Contact, Hint, NodeId, FootMode, Command, CommandStatus, ParamOp, ParamStatus, FwOp, FwState, FwError, ImagePhase, EndReason, JointMode, SCALES, Message)
from ._gen_foot_bus import (TimeSync, FootState, ContactHint, RawImu, RawAdc, Heartbeat, FootCommand, ParamRequest, ParamReply, FwUpdateControl, FwUpdateData, FwUpdateStatus)
from ._gen_robot_bus import (LockstepSync, LockstepDone, LockstepEnd, JointTorqueCmd, JointState, BaseStatePose, BaseStateTwist, TorsoImu)

__all__ = ['NODE_BITS', 'NODE_MASK', 'FEET', 'BRS', 'can_id', 'split_id', 'Node', 'MsgType', 'CONSTANTS', 'Contact', 'Hint', 'NodeId', 'FootMode', 'Command', 'CommandStatus', 'ParamOp', 'ParamStatus', 'FwOp', 'FwState', 'FwError', 'ImagePhase', 'EndReason', 'JointMode', 'SCALES', 'Message', 'TimeSync', 'FootState', 'ContactHint', 'RawImu', 'RawAdc', 'Heartbeat', 'FootCommand', 'ParamRequest', 'ParamReply', 'FwUpdateControl', 'FwUpdateData', 'FwUpdateStatus', 'LockstepSync', 'LockstepDone', 'LockstepEnd', 'JointTorqueCmd', 'JointState', 'BaseStatePose', 'BaseStateTwist', 'TorsoImu', 'MESSAGES', 'BY_ID']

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
