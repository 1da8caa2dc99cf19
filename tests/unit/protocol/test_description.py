"""protocol/sf_protocol.yaml, the one description: the checked-in generated files are what it
generates (a stale file fails here), the DBC it writes says the same as the description, and
a wrong description is refused with an error naming the message and key at fault."""
import math
import pathlib
import subprocess
import sys

import cantools
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]
CODEGEN = ROOT / "protocol" / "codegen"
sys.path.insert(0, str(CODEGEN))

import description  # noqa: E402
import gen_protocol  # noqa: E402

PROTO = description.load()


def test_checked_in_generated_files_are_fresh():
    """Regenerates every checked-in file in memory and compares it byte for byte."""
    stale = [path for path, text in gen_protocol.checked_in(PROTO).items()
             if (ROOT / path).read_text() != text]
    assert not stale, f"stale generated files {stale}: run `make protocol` and commit the result"


def test_check_mode_exits_non_zero_naming_a_stale_file(tmp_path):
    bad = tmp_path / "sf_protocol.yaml"
    bad.write_text(description.DESCRIPTION.read_text().replace("rate_hz: 100", "rate_hz: 50", 1))
    run = subprocess.run([sys.executable, str(CODEGEN / "gen_protocol.py"), "--check",
                          "--description", str(bad)], capture_output=True, text=True)
    assert run.returncode == 1
    assert "protocol/foot_bus.dbc is stale" in run.stderr


def test_a_generated_file_the_description_no_longer_makes_is_stale(tmp_path, monkeypatch):
    """A header of a removed message type left in sf/protocol/ is named (and deleted by a write)."""
    files = gen_protocol.checked_in(PROTO)
    for path, text in files.items():
        (tmp_path / path).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / path).write_text(text)
    removed = tmp_path / gen_protocol.gen_cpp.INCLUDE / gen_protocol.gen_cpp.MESSAGE_DIR / "removed_type.hpp"
    removed.write_text("// a message type the description dropped\n")
    kept = tmp_path / gen_protocol.gen_python.PACKAGE / "codec.py"  # hand-written, not matched
    kept.write_text("")
    monkeypatch.setattr(gen_protocol, "ROOT", tmp_path)
    assert gen_protocol.leftovers(files) == [str(removed.relative_to(tmp_path))]


def test_the_dbc_says_what_the_description_says():
    db = cantools.database.load_file(str(ROOT / "protocol" / "foot_bus.dbc"))
    assert len(db.messages) == len(PROTO.instances())
    for m in PROTO.messages:
        for inst in m.instances:
            dm = db.get_message_by_frame_id(inst.frame_id)
            assert dm.name == inst.name and dm.length == m.length and dm.is_fd
            assert dm.senders == [inst.sender]
            assert [s.name for s in dm.signals] == [s.name for s in m.signals]
            for ds, s in zip(dm.signals, m.signals):
                assert (ds.start, ds.length, ds.is_signed, ds.is_float) == (s.start, s.bits, s.signed, s.is_float)
                assert (ds.scale, ds.offset, ds.minimum, ds.maximum) == (s.scale, s.offset, s.minimum, s.maximum)
                assert ds.receivers == inst.receivers
                if s.choices:
                    assert {int(k): str(v) for k, v in ds.choices.items()} == PROTO.choices[s.choices]


def test_id_layout_is_type_and_node():
    for m in PROTO.messages:
        if m.per_foot:
            for foot, inst in zip(PROTO.feet, m.instances):
                assert inst.frame_id == (m.type << PROTO.node_bits) | PROTO.nodes[foot]


def test_rawimu_gyro_scale_is_the_sensor_sensitivity():
    """The drift the description removed: the DBC said 2000/32768 dps per LSB (16.384 LSB/dps)
    while the firmware and the emulated MPU-9250 use the datasheet's 16.4 LSB/dps."""
    sig = next(s for s in next(m for m in PROTO.messages if m.name == "RawImu").signals
               if s.name == "SoleGyro_X")
    assert sig.scale == pytest.approx(math.radians(1 / 16.4), rel=1e-15)
    mpu = (ROOT / "firmware" / "include" / "foot" / "mpu9250.h").read_text()
    assert "SF_IMU_GYRO_LSB_PER_DPS" in mpu


@pytest.mark.parametrize("edit, message", [
    (("bits: 64, unit: us", "bits: 65, unit: us"), "(TimeSync).HostTime_us: bits must be 1..64"),
    (("choices: contact,", "choices: kontakt,"), "unknown choice set 'kontakt'"),
    (("length: 48\n    rate_hz: 400", "length: 40\n    rate_hz: 400"), "length 40 is not a CAN FD"),
    (("scale: 0.02, min: -600", "scale: 0.02, minimum: -600"), "unknown key(s) minimum"),
    (("id: 0x201", "id: 0x200"), "ID 0x200 also used by LockstepSync"),
    (("start: 352", "start: 250"), "overlapping the previous signal"),
    (("scale: g / imu_accel_lsb_per_g", "scale: g / accel_lsb"), "unknown name 'accel_lsb'"),
])
def test_a_wrong_description_is_refused_naming_the_fault(tmp_path, edit, message):
    text = description.DESCRIPTION.read_text()
    assert edit[0] in text
    bad = tmp_path / "sf_protocol.yaml"
    bad.write_text(text.replace(edit[0], edit[1], 1))
    with pytest.raises(description.DescriptionError) as err:
        description.load(bad)
    assert message in str(err.value)


def test_python_typed_messages_round_trip_through_the_dbc_codec():
    from sf_protocol import Codec
    from sf_protocol import generated as g
    codec = Codec()
    msg = g.FootCommand(command=g.Command.SET_MODE, mode=g.FootMode.STREAM_RAW, state_rate_hz=400,
                        raw_rate_hz=250)
    can_id = g.FootCommand.id(g.Node.LH)
    assert can_id == 0x073 and g.BY_ID[can_id] == ("FootCommand_LH", g.FootCommand, 3)
    name, values = codec.decode(can_id, codec.encode(can_id, msg.to_signals(), counter=9))
    assert name == "FootCommand_LH" and g.FootCommand.from_signals(values) == msg
    assert g.split_id(g.FootCommand.id(g.Node.ALL)) == (g.MsgType.FootCommand, 15)


def test_python_names_are_the_dbc_names():
    """NAME, FOOT_NAMES (leg order) and SIGNALS of every typed message against the DBC."""
    from sf_protocol import generated as g
    db = cantools.database.load_file(str(ROOT / "protocol" / "foot_bus.dbc"))
    for m in g.MESSAGES:
        if hasattr(m, "TYPE"):
            assert m.FOOT_NAMES == tuple(f"{m.NAME}_{foot}" for foot in g.FEET)
            frames = [db.get_message_by_frame_id(m.id(g.Node[foot])) for foot in g.FEET]
            assert tuple(f.name for f in frames) == m.FOOT_NAMES
        else:
            frames = [db.get_message_by_frame_id(m.ID)]
            assert frames[0].name == m.NAME
        for f in frames:
            assert tuple(s.name for s in f.signals if not s.name.startswith("E2e")) == m.SIGNALS, f.name
