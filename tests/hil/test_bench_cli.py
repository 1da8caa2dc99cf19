"""hil_sim end to end: determinism, logs, bus rates and load, scenario validation."""
import json
import subprocess

import can
import pytest

from sf_protocol.codec import Codec

SHORT_FLAT = """name: short_flat
seed: 5
duration_s: 1.0
terrain: {type: flat}
robot_bus: {base_state: truth, base_noise: {position_m: 0.001, orientation_rad: 0.002}}
faults:
  - {bus: robot, kind: corrupt, id: 0x230, probability: 0.05}
"""


def test_same_scenario_and_seed_give_identical_logs(run_bench, tmp_path):
    scenario = tmp_path / "short_flat.yaml"
    scenario.write_text(SHORT_FLAT)
    a, out_a = run_bench(scenario, "a")
    b, out_b = run_bench(scenario, "b")
    assert a.returncode == 0 and b.returncode == 0, a.stderr + b.stderr
    for name in ("foot_bus.log", "robot_bus.log", "truth.csv", "summary.json"):
        assert (out_a / name).read_bytes() == (out_b / name).read_bytes(), name
    assert (out_a / "robot_bus.log").stat().st_size > 100_000


def test_another_seed_changes_the_noisy_estimator(run_bench):
    a, out_a = run_bench(SHORT_FLAT, "a")
    c, out_c = run_bench(SHORT_FLAT.replace("seed: 5", "seed: 6"), "c")
    assert a.returncode == 0 and c.returncode == 0
    assert (out_a / "robot_bus.log").read_bytes() != (out_c / "robot_bus.log").read_bytes()


def test_robot_bus_rates_load_and_decodable_frames(run_bench):
    proc, out = run_bench(SHORT_FLAT.replace("faults:", "unused:").split("unused:")[0], "rates")
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((out / "summary.json").read_text())
    robot = summary["buses"]["robot"]
    # 400 Hz each: LockstepSync, JointState x4, TorsoImu and (robot_bus.base_state: truth)
    # BaseStatePose, BaseStateTwist (protocol/README.md)
    for frame_id in ("0x200", "0x221", "0x222", "0x223", "0x224", "0x230", "0x231", "0x232"):
        assert robot["per_id"][frame_id]["rate_hz"] == pytest.approx(400.0, abs=0.5)
    # Per tick: JointState 4 x 32 B (~90 us each without stuffing), BaseStatePose 32 B (~90 us),
    # TorsoImu 32 B (~90 us), BaseStateTwist 24 B (~77 us), LockstepSync 16 B (~63 us):
    # ~680 us of 2500 us, + stuffing
    assert 0.27 < robot["load"] < 0.31
    codec = Codec()
    frames = list(can.LogReader(str(out / "robot_bus.log")))
    assert len(frames) == 8 * 400 + 1  # + LockstepEnd after the last tick
    assert frames[-1].arbitration_id == 0x202
    end = codec.decode(0x202, bytes(frames[-1].data))[1]
    assert (end["Tick"], end["Reason"]) == (399, 0)
    for msg in frames[:80]:
        name, values = codec.decode(msg.arbitration_id, bytes(msg.data))
        assert msg.is_fd and msg.bitrate_switch
        if name == "BaseStatePose":
            assert values["Quat_W"] == pytest.approx(1.0, abs=0.01)
    # The torso IMU: in free fall as the robot drops at the start, then, standing level at the
    # end, gravity's reaction along imu_link's z.
    imu = [codec.decode(0x232, bytes(m.data), check_counter=False)[1] for m in frames
           if m.arbitration_id == 0x232]
    assert abs(imu[0]["SpecForce_Z"]) < 0.5
    assert imu[-1]["SpecForce_Z"] == pytest.approx(9.81, abs=0.3)


def test_robot_bus_corruption_is_caught_by_the_e2e_crc(run_bench):
    proc, out = run_bench(SHORT_FLAT, "faults")
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((out / "summary.json").read_text())
    corrupted = summary["buses"]["robot"]["corrupted"]
    assert 5 < corrupted < 50  # 5 % of 400 pose frames
    codec, bad = Codec(), 0
    for msg in can.LogReader(str(out / "robot_bus.log")):
        if msg.arbitration_id == 0x230:
            try:
                codec.decode(0x230, bytes(msg.data), check_counter=False)
            except ValueError:
                bad += 1
    assert bad == corrupted


@pytest.mark.parametrize("text, key", [
    ("name: x\nduration_s: 1\nterrain: {type: flat, friction: high}\n", "terrain.friction"),
    ("name: x\nduration_s: 1\nterrain: {type: v_planks, slopes_deg: [30, 95]}\n",
     "terrain.slopes_deg[1]"),
    ("name: x\nduration_s: 1\nterrain: {type: flat}\ncontroller: {mode: auto}\n",
     "controller.mode"),
    ("name: x\nduration_s: 1\nterrain: {type: flat}\nstart: {pose: 1}\n", "start.pose"),
])
def test_malformed_scenario_is_refused_naming_the_key(run_bench, text, key):
    proc, out = run_bench(text, "bad")
    assert proc.returncode == 2
    assert f"key '{key}'" in proc.stderr
    assert not (out / "summary.json").exists()


@pytest.mark.parametrize("args, says", [
    (("--threads", "9"), "--threads"),     # outside 1..4: CLI11 exited 105 (issue 18)
    (("--threads", "two"), "--threads"),
    (("--speed", "2"), "--speed"),
    ((), "--scenario is required"),
])
def test_usage_errors_exit_2_with_a_message(hil_sim, tmp_path, args, says):
    scenario = tmp_path / "u.yaml"
    scenario.write_text("name: u\nduration_s: 0.01\nterrain: {type: flat}\n")
    cmd = [str(hil_sim), *(("--scenario", str(scenario)) if args else ()), *args]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2, proc.stderr
    assert says in proc.stderr and "--help" in proc.stderr


def test_identical_logs_with_the_emulated_feet_on_any_thread_count(run_bench, feet_images, tmp_path):
    scenario = tmp_path / "feet.yaml"
    scenario.write_text("name: feet\nseed: 9\nduration_s: 0.5\nterrain: {type: flat}\n"
                        f"feet: {{images: {feet_images}}}\n")
    # Two runs, and the feet on one thread vs on four: the outputs may not depend on either.
    a, out_a = run_bench(scenario, "fa", extra=("--threads", "1"))
    b, out_b = run_bench(scenario, "fb", extra=("--threads", "1"))
    c, out_c = run_bench(scenario, "fc", extra=("--threads", "4"))
    assert a.returncode == 0 and b.returncode == 0 and c.returncode == 0, a.stderr + b.stderr + c.stderr
    for name in ("foot_bus.log", "robot_bus.log", "truth.csv", "summary.json"):
        assert (out_a / name).read_bytes() == (out_b / name).read_bytes(), name
        assert (out_a / name).read_bytes() == (out_c / name).read_bytes(), name
    assert sum(1 for _ in open(out_a / "foot_bus.log")) > 4 * 190  # FootState of 4 feet
