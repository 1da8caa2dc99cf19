"""The sensing chain on the V planks (paper Fig. 7): MuJoCo truth -> emulated sensors ->
firmware on the emulated MCUs -> FootState on the foot bus. The sensed sole normals match the
true terrain normals within 2 deg, while a plane fitted through the four contact points is off
by about the local inclination. Also: foot-bus frame rates and load as protocol/README.md."""
import csv
import json
import math
import pathlib

import can
import numpy as np
import pytest

from sf_analysis import angle_deg, normal_from_quaternion, plane_fit_normal
from sf_protocol.codec import Codec

ROOT = pathlib.Path(__file__).resolve().parents[2]
LEGS = ("LF", "RF", "LH", "RH")


def analyse(out, settle_s=2.0):
    codec = Codec()
    truth = list(csv.DictReader(open(out / "truth.csv")))
    by_tick = {round(float(r["t_s"]) / 0.0025): r for r in truth}
    errors = {leg: [] for leg in LEGS}
    plane_errors = {leg: [] for leg in LEGS}
    inclination = {leg: [] for leg in LEGS}
    for msg in can.LogReader(str(out / "foot_bus.log")):
        if not 0x021 <= msg.arbitration_id <= 0x024 or msg.timestamp < settle_s:
            continue
        name, v = codec.decode(msg.arbitration_id, bytes(msg.data), check_counter=False)
        leg = name.split("_")[1]
        assert v["OrientationValid"] == 1 and v["Contact"] == 1, (leg, msg.timestamp)
        row = by_tick[math.floor(msg.timestamp / 0.0025)]
        sensed = normal_from_quaternion([v["SoleQuat_W"], v["SoleQuat_X"], v["SoleQuat_Y"],
                                         v["SoleQuat_Z"]])
        true_n = np.array([float(row[f"{leg}_n{a}"]) for a in "xyz"])
        points = [[float(row[f"{l}_p{a}_m"]) for a in "xyz"] for l in LEGS]
        errors[leg].append(angle_deg(sensed, true_n))
        plane_errors[leg].append(angle_deg(plane_fit_normal(points), true_n))
        inclination[leg].append(angle_deg(true_n, np.array([0.0, 0.0, 1.0])))
    return errors, plane_errors, inclination


@pytest.mark.slow
@pytest.mark.parametrize("scenario, slopes", [("v_planks_pitch", {"LF": 30, "RF": 30, "LH": 19, "RH": 19}),
                                             ("v_planks_roll", {"LF": 30, "LH": 30, "RF": 19, "RH": 19})])
def test_sensed_normals_match_truth_where_the_plane_fit_does_not(run_bench, feet_images, scenario,
                                                                 slopes):
    proc, out = run_bench(ROOT / "hil_sim" / "scenarios" / f"{scenario}.yaml", scenario,
                          ["--feet", str(feet_images)], timeout=300)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["emulated_feet"] == 4 and summary["foot_mcu_lockups"] == 0
    errors, plane_errors, inclination = analyse(out)
    for leg in LEGS:
        assert len(errors[leg]) > 1000  # 3 s at 400 Hz
        assert np.mean(inclination[leg]) == pytest.approx(slopes[leg], abs=0.5)
        assert max(errors[leg]) < 2.0, f"{leg}: sensed normal off by {max(errors[leg]):.2f} deg"
        # The plane through the contacts averages the two planks: off by a large part of the
        # local inclination (paper Fig. 7), never within the sensed normals' 2 deg.
        assert np.mean(plane_errors[leg]) > 0.5 * slopes[leg], (leg, np.mean(plane_errors[leg]))


@pytest.mark.slow
def test_foot_bus_rates_and_load_match_the_protocol_budget(run_bench, feet_images):
    text = "name: rates\nseed: 1\nduration_s: 2.0\nterrain: {type: flat}\n"
    proc, out = run_bench(text, "rates", ["--feet", str(feet_images)], timeout=300)
    assert proc.returncode == 0, proc.stderr
    foot = json.loads((out / "summary.json").read_text())["buses"]["foot"]
    for node in range(1, 5):
        # FootState 400 Hz, Heartbeat 10 Hz per foot (protocol/README.md, Timing)
        assert foot["per_id"][f"0x02{node}"]["rate_hz"] == pytest.approx(400, abs=2)
        assert foot["per_id"][f"0x06{node}"]["rate_hz"] == pytest.approx(10, abs=0.6)
    # Budget with worst-case stuffing: 21.98 % FootState + 0.55 % Heartbeat; real payloads
    # stuff less, but never below the unstuffed frame time (115 us x 1600/s = 18.4 %).
    assert 0.184 < foot["load"] <= 0.2253
    assert foot["max_load_100ms"] <= 0.2253


@pytest.mark.slow
def test_dropped_foot_frames_are_missing_from_the_bus(run_bench, feet_images):
    text = ("name: drops\nseed: 3\nduration_s: 1.0\nterrain: {type: flat}\n"
            "faults:\n  - {bus: foot, kind: drop, id: 0x021, probability: 0.5, start_s: 0.5}\n")
    proc, out = run_bench(text, "drops", ["--feet", str(feet_images)], timeout=300)
    assert proc.returncode == 0, proc.stderr
    foot = json.loads((out / "summary.json").read_text())["buses"]["foot"]
    logged = [m.arbitration_id for m in can.LogReader(str(out / "foot_bus.log"))]
    # all 4 x ~400 FootState frames were sent; LF lost about half of those after 0.5 s
    assert foot["per_id"]["0x021"]["frames"] == foot["per_id"]["0x022"]["frames"]
    assert 60 < foot["dropped"] < 140
    assert logged.count(0x021) == foot["per_id"]["0x021"]["frames"] - foot["dropped"]
    assert logged.count(0x022) == foot["per_id"]["0x022"]["frames"]
