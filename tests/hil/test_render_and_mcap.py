"""Pictures and recordings of a real closed-loop run (tools/render_run, tools/export_mcap):
footd's command log, a short rendered clip (not blank, Fig. 6's colours at the feet,
identical when rendered twice), the MCAP file read back with the mcap reader, and bad run
folders (missing files, cut logs, a run that fell) named without a traceback."""
import json
import math
import pathlib
import shutil

import numpy as np
import pytest
from mcap.reader import make_reader
from PIL import Image

from sf_paper import run_closed_loop, run_passive
from sf_paper.runner import scenario_text
from sf_viz import mcap_export, render
from sf_viz.run_folder import LEGS, RunFolder, read_csv_columns

DURATION_S = 3.0
SIZE = (320, 180)
CAMERA = (120.0, -18.0, 2.3)


@pytest.fixture(scope="module")
def run_dir(feet_images, tmp_path_factory):
    """A 3 s terrain-aware run on the default scenario (the WBC stands from ~1 s on)."""
    out = tmp_path_factory.mktemp("viz") / "terrain_aware"
    run = run_closed_loop(scenario_text("v_planks_host", duration_s=DURATION_S), out, feet_images,
                          "terrain_aware")
    assert run.bench_rc == 0 and run.footd_rc == 0, run.footd_log[-2000:]
    return out


def copy_run(run_dir, tmp_path, drop=()):
    dst = tmp_path / "run"
    shutil.copytree(run_dir, dst, ignore=shutil.ignore_patterns("*.sock", "*.mcap", "*.png", *drop))
    return dst


def project(p, size, camera, lookat):
    """Pixel (u, v) of world point p in sf_render's free camera (MuJoCo's fovy 45 deg)."""
    az, el, dist = (math.radians(camera[0]), math.radians(camera[1]), camera[2])
    fwd = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
    up = np.array([-math.sin(el) * math.cos(az), -math.sin(el) * math.sin(az), math.cos(el)])
    right = np.cross(fwd, up)
    d = np.asarray(p) - (np.asarray(lookat) - dist * fwd)
    w, h = size
    f = (h / 2) / math.tan(math.radians(45.0) / 2)
    return w / 2 + f * d.dot(right) / d.dot(fwd), h / 2 - f * d.dot(up) / d.dot(fwd)


def colour_masks(rgb):
    r, g, b = (rgb[..., k].astype(int) for k in range(3))
    return {"green": (g > 140) & (r < 120) & (b < 120),
            "red": (r > 130) & (g < 60) & (b < 60),
            "blue": (b > 170) & (r < 110) & (g < 170)}


def test_footd_logs_what_it_commanded(run_dir):
    problems = []
    cols = read_csv_columns(run_dir / "host_commands.csv", problems)
    assert problems == []
    ticks = cols["tick"]
    assert len(ticks) >= DURATION_S * 400 - 2 and np.all(np.diff(ticks) == 1)
    wbc = cols["phase"] == "wbc"
    assert wbc[-1] and set(cols["mode"]) == {"terrain_aware"}
    last = np.flatnonzero(wbc)[-1]
    # The commanded forces carry the robot (52 kg + feet, standing still) and each foot's
    # commanded force leans along the normal it was given.
    fz = sum(cols[f"{leg}_cmd_fz_n"][last] for leg in LEGS)
    assert 480 < fz < 560
    for leg in LEGS:
        f = np.array([cols[f"{leg}_cmd_f{k}_n"][last] for k in "xyz"])
        n = np.array([cols[f"{leg}_used_n{k}"][last] for k in "xyz"])
        s = np.array([cols[f"{leg}_sensed_n{k}"][last] for k in "xyz"])
        m = np.array([cols[f"{leg}_meas_f{k}_n"][last] for k in "xyz"])
        # The normal used is the sensed one, low-passed over the stance (controller.normal_tau_s)
        assert cols[f"{leg}_contact"][last] == 1 and np.degrees(np.arccos(min(n.dot(s), 1.0))) < 1.0, leg
        assert f.dot(n) / np.linalg.norm(f) > 0.9, leg
        assert abs(np.linalg.norm(m) - np.linalg.norm(f)) < 0.3 * np.linalg.norm(f), leg
    assert set(cols["plane_status"][wbc]) <= {"fitted", "held_too_few_points", "held_degenerate"}


def test_rendered_clip_shows_the_overlays_at_the_feet_and_is_reproducible(run_dir, tmp_path):
    clip = tmp_path / "clip.gif"
    args = [str(run_dir), "--still", str(tmp_path / "a.png"), "--time", "2.9", "--size",
            f"{SIZE[0]}x{SIZE[1]}", "--camera", ",".join(map(str, CAMERA)), "--video", str(clip),
            "--start", "2.5", "--end", "2.9", "--fps", "10"]
    assert render.main(args) == 0
    args[2] = str(tmp_path / "b.png")
    assert render.main(args[:9]) == 0
    a, b = (np.asarray(Image.open(tmp_path / n).convert("RGB")) for n in ("a.png", "b.png"))
    assert a.shape == (SIZE[1], SIZE[0], 3) and np.array_equal(a, b)

    gif = Image.open(clip)
    assert gif.n_frames == 5
    for k in range(gif.n_frames):
        gif.seek(k)
        frame = np.asarray(gif.convert("RGB")).astype(int)
        assert frame.std() > 20 and len(np.unique(frame.reshape(-1, 3), axis=0)) > 50

    run = RunFolder(run_dir)
    i = run.command_row(2.9)
    base = [run.truth[f"base_{k}_m"][run.truth_row(2.9)] for k in "xyz"]
    lookat = (base[0], base[1], base[2] - 0.15)
    masks = colour_masks(a)
    rot, shift = run.to_world  # footd's W (its estimate's frame) -> the simulator's world
    for leg in LEGS:
        p = rot @ np.array([run.commands[f"{leg}_p{k}_m"][i] for k in "xyz"]) + shift
        u, v = project(p, SIZE, CAMERA, lookat)
        # The arrows start at the ankle and go up to 0.5 m: look in a box above the foot.
        box = (slice(max(0, int(v) - 45), int(v) + 6), slice(max(0, int(u) - 25), int(u) + 25))
        for name, mask in masks.items():
            assert mask[box].sum() >= 3, (leg, name, (u, v))


def test_mcap_recording_matches_the_run(run_dir, tmp_path):
    out = tmp_path / "run.mcap"
    assert mcap_export.main([str(run_dir), "-o", str(out)]) == 0
    with open(out, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        topics = {c.id: c.topic for c in summary.channels.values()}
        counts = {topics[cid]: n for cid, n in summary.statistics.channel_message_counts.items()}
        schemas = {topics[c.id]: summary.schemas[c.schema_id] for c in summary.channels.values()}
        *_, last = reader.iter_messages(topics=["/scene/fig6"])
    run = RunFolder(run_dir)
    n_truth = len(run.truth["t_s"])
    assert counts["/truth"] == n_truth
    assert counts["/host/commands"] == len(run.commands["t_s"])
    for bus in ("foot", "robot"):
        lines = (run_dir / f"{bus}_bus.log").read_text().splitlines()
        assert sum(n for t, n in counts.items() if t.startswith(f"/{bus}_bus/")) == len(lines)
        assert counts.get(f"/{bus}_bus/decode_errors", 0) == 0
    for leg in LEGS:
        assert counts[f"/foot_bus/FootState_{leg}"] > 0.9 * DURATION_S * 400
        assert counts[f"/robot_bus/JointState_{leg}"] == n_truth
    t0, t1 = run.time_range()
    n_tf = len(np.arange(t0, t1 + 1e-9, 1 / mcap_export.TF_RATE_HZ))
    assert counts["/tf"] == counts["/scene/fig6"] == n_tf and counts["/scene/robot"] == 1
    assert schemas["/tf"].name == "foxglove.FrameTransforms"
    assert schemas["/scene/fig6"].name == schemas["/scene/robot"].name == "foxglove.SceneUpdate"
    assert all(s.encoding == "jsonschema" for s in schemas.values())
    assert json.loads(schemas["/truth"].data)["properties"]["LF_fz_n"] == {"type": "number"}
    stats = summary.statistics
    frames = [float(line.split()[0].strip("()")) for line in
              (run_dir / "robot_bus.log").read_text().splitlines()]
    assert stats.message_start_time == round(min(t0, frames[0]) * 1e9)
    assert stats.message_end_time == round(max(t1, frames[-1]) * 1e9)
    schema, channel, message = last  # standing on the WBC: 4 x 3 arrows + the plane's normal
    scene = json.loads(message.data)
    colours = [tuple(a["color"][k] for k in "rgb") for a in scene["entities"][0]["arrows"]]
    assert len(colours) == 13 and colours.count((0.1, 0.8, 0.1)) == 4  # the green normals
    assert len(scene["entities"][0]["cubes"]) == 1  # the fitted plane


def no_traceback(captured):
    assert "Traceback" not in captured.err and "Traceback" not in captured.out


@pytest.mark.parametrize("tool", [render, mcap_export])
def test_missing_folder_and_missing_truth_are_named(tool, run_dir, tmp_path, capsys):
    assert tool.main([str(tmp_path / "nowhere")]) == 2
    err = capsys.readouterr().err
    assert "nowhere" in err and "does not exist" in err
    bare = copy_run(run_dir, tmp_path, drop=("truth.csv",))
    rc = tool.main([str(bare), "--size", "64x36"] if tool is render else [str(bare)])
    captured = capsys.readouterr()
    no_traceback(captured)
    assert "missing: truth.csv" in captured.err
    if tool is render:
        assert rc == 2 and not (bare / "fig06.png").exists()
    else:  # the buses and footd's log are still recorded
        assert rc == 1 and (bare / "run.mcap").stat().st_size > 0


@pytest.mark.parametrize("tool", [render, mcap_export])
def test_cut_logs_and_missing_command_log_render_what_exists(tool, run_dir, tmp_path, capsys):
    run = copy_run(run_dir, tmp_path, drop=("host_commands.csv",))
    for name in ("truth.csv", "robot_bus.log", "foot_bus.log"):
        data = (run / name).read_bytes()
        (run / name).write_bytes(data[: len(data) // 2 + 7])  # cut mid-line
    rc = tool.main([str(run), "--size", "64x36"] if tool is render else [str(run)])
    captured = capsys.readouterr()
    no_traceback(captured)
    assert rc == 1
    assert "missing: host_commands.csv" in captured.err
    assert "cut: 1 incomplete row(s) of truth.csv" in captured.err
    assert "1 line(s) of robot_bus.log skipped" in captured.err
    if tool is mcap_export:  # the renderer does not read the foot bus
        assert "1 line(s) of foot_bus.log skipped" in captured.err
    out = run / ("fig06.png" if tool is render else "run.mcap")
    assert out.stat().st_size > 0


def test_a_run_that_fell_is_rendered_with_a_note(feet_images, tmp_path, capsys):
    """A real fall: the bench's joint hold far too soft, no controller (so no command log)."""
    weak = scenario_text("v_planks_host", duration_s=2.0,
                         controller={"mode": "passive", "kp_nm_per_rad": 5.0, "kd_nms_per_rad": 0.5})
    run = run_passive(weak, tmp_path / "fell", feet_images)
    assert run.summary["fell"] and run.bench_rc == 1
    assert render.main([str(run.out), "--size", "160x90", "--video", str(tmp_path / "fall.gif"),
                        "--fps", "5"]) == 1
    assert mcap_export.main([str(run.out)]) == 1
    captured = capsys.readouterr()
    no_traceback(captured)
    assert captured.err.count("missing: host_commands.csv") == 2
    assert (run.out / "fig06.png").exists() and (run.out / "run.mcap").exists()
    t0, t1 = RunFolder(run.out).time_range()
    assert Image.open(tmp_path / "fall.gif").n_frames == len(np.arange(t0, t1 + 1e-9, 0.2))


def test_help_names_the_options(capsys):
    for tool in (render, mcap_export):
        with pytest.raises(SystemExit) as e:
            tool.main(["--help"])
        assert e.value.code == 0
    text = capsys.readouterr().out
    for option in ("--time", "--video", "--start", "--end", "--fps", "--size", "--camera", "-o"):
        assert option in text
