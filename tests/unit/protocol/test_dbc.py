"""The DBC itself: ID layout, per-foot layouts identical, E2E header first, CAN FD lengths,
and the resolutions protocol/README.md promises."""
import math
import subprocess
import sys

import pytest

from sf_protocol import BY_ID, Codec, NODE_IDS

DB = Codec().db
FD_LENGTHS = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64}


def per_foot(base):
    return {foot: DB.get_message_by_name(f"{base}_{foot}") for foot in NODE_IDS}


def layout(msg):
    return [(s.name, s.start, s.length, s.is_signed, s.scale, s.offset, s.minimum, s.maximum)
            for s in msg.signals]


@pytest.mark.parametrize("base", ["FootState", "RawImu", "RawAdc", "Heartbeat", "FootCommand",
                                  "ParamRequest", "ParamReply", "FwUpdateControl",
                                  "FwUpdateData", "FwUpdateStatus"])
def test_foot_messages_share_one_layout_and_follow_the_id_rule(base):
    msgs = per_foot(base)
    first = layout(msgs["LF"])
    for foot, msg in msgs.items():
        assert layout(msg) == first, f"{msg.name} differs from {base}_LF"
        assert msg.frame_id & 0xF == NODE_IDS[foot]
        assert msg.frame_id >> 4 == msgs["LF"].frame_id >> 4


def test_every_frame_is_can_fd_with_e2e_header_first():
    for msg in DB.messages:
        assert msg.is_fd, msg.name
        assert msg.length in FD_LENGTHS, msg.name
        assert [s.name for s in msg.signals[:2]] == ["E2eCounter", "E2eCrc"], msg.name
        assert (msg.signals[0].start, msg.signals[1].start) == (0, 8), msg.name
        assert not msg.is_extended_frame, msg.name


def test_control_data_wins_arbitration_over_diagnostics():
    ids = {m.name: m.frame_id for m in DB.messages}
    state = max(ids[f"FootState_{f}"] for f in NODE_IDS)
    assert ids["TimeSync"] < min(ids[f"FootState_{f}"] for f in NODE_IDS)
    for diag in ("RawImu", "RawAdc", "Heartbeat", "ParamReply", "FwUpdateData"):
        assert state < min(ids[f"{diag}_{f}"] for f in NODE_IDS)
    assert ids["ContactHint"] < min(ids[f"RawImu_{f}"] for f in NODE_IDS)


def test_resolution_well_inside_sensor_accuracy():
    state = DB.get_message_by_name("FootState_LF")
    sig = {s.name: s for s in state.signals}
    # 1.5 % accuracy of the ranges 400 N (x, y), 1000 N (z), 10 Nm; demand 1/50 of it.
    assert sig["Force_X"].scale <= 0.015 * 400 / 50 and sig["Force_Y"].scale <= 0.015 * 400 / 50
    assert sig["Force_Z"].scale <= 0.015 * 1000 / 50
    assert all(sig[f"Torque_{a}"].scale <= 0.015 * 10 / 50 for a in "XYZ")
    assert sig["Force_Z"].maximum >= 1000 and sig["Force_X"].maximum >= 400
    assert sig["Torque_X"].maximum >= 10
    # quaternion component step -> rotation angle step 2*asin(step/2) (radians), < 0.01 deg
    step_deg = math.degrees(2 * math.asin(sig["SoleQuat_X"].scale / 2))
    assert step_deg < 0.01


def test_cantools_dump_lists_every_message():
    out = subprocess.run([sys.executable, "-m", "cantools", "dump", Codec().dbc_path],
                         capture_output=True, text=True, check=True).stdout
    for msg in DB.messages:
        assert f"Name:           {msg.name}\n" in out
    assert len(DB.messages) == len(BY_ID)  # every frame ID of the description, no other


def test_joint_state_ranges_cover_the_urdf_joint_limits(root):
    """The robot's joint ranges have one source, the URDF named in the robot parameter file:
    every JointState position range must hold the URDF's limits (HFE / KFE: +-3 pi), so a
    robot that tips over does not turn every JointState into a range-check failure."""
    import xml.etree.ElementTree as ET

    import yaml
    params = yaml.safe_load((root / "hil_sim" / "world" / "robot" / "anymal_sf.yaml").read_text())
    prefixes = list((root / ".venv" / "lib").glob("python3*/site-packages/cmeel.prefix/share"))
    if not prefixes:
        pytest.skip("no cmeel prefix in .venv (make deps)")
    urdf = prefixes[0] / params["urdf"]["package"] / params["urdf"]["path"]
    limits = {j.get("name"): j.find("limit") for j in ET.parse(urdf).getroot().iter("joint")}
    for leg in params["urdf"]["legs"]:
        msg = DB.get_message_by_name(f"JointState_{leg}")
        for joint in params["urdf"]["joints"]:
            limit = limits[f"{leg}_{joint}"]
            signal = msg.get_signal_by_name(f"Position_{joint}")
            assert signal.minimum <= float(limit.get("lower")) + 1e-9, (leg, joint)
            assert signal.maximum >= float(limit.get("upper")) - 1e-9, (leg, joint)
