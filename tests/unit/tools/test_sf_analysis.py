"""tools/sf_analysis: geometry, force metrics and log decoding on known inputs."""
import math

import numpy as np
import pytest

from sf_analysis import (angle_deg, force_ratio, foot_states, normal_from_quaternion,
                         plane_fit_normal, tangential_normal)
from sf_protocol import Codec


def quat_axis_angle(axis, angle_rad):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    return np.concatenate([[math.cos(angle_rad / 2)], math.sin(angle_rad / 2) * axis])


def test_normal_of_rolled_sole_is_tilted_by_the_roll():
    q = quat_axis_angle([1, 0, 0], math.radians(19))
    n = normal_from_quaternion(q)
    assert angle_deg(n, [0, 0, 1]) == pytest.approx(19.0, abs=1e-9)
    assert n[1] < 0  # rolling about +x tips the z axis towards -y


def test_plane_fit_through_tilted_points_and_fallback():
    tilt = math.radians(10)
    pts = np.array([[0.3, 0.2, 0], [0.3, -0.2, 0], [-0.3, 0.2, 0], [-0.3, -0.2, 0]])
    pts[:, 2] = pts[:, 0] * math.tan(tilt)
    n = plane_fit_normal(pts)
    assert angle_deg(n, [0, 0, 1]) == pytest.approx(10.0, abs=1e-9)
    assert n[2] > 0
    assert np.allclose(plane_fit_normal(pts[:2]), [0, 0, 1])


def test_force_ratio_splits_along_the_normal():
    n = normal_from_quaternion(quat_axis_angle([0, 1, 0], math.radians(30)))
    vertical = np.array([0.0, 0.0, 100.0])
    par, perp = tangential_normal(vertical, n)
    assert perp == pytest.approx(100 * math.cos(math.radians(30)))
    assert par == pytest.approx(100 * math.sin(math.radians(30)))
    assert force_ratio(vertical, n) == pytest.approx(math.tan(math.radians(30)))
    assert math.isnan(force_ratio(-vertical, n))


def test_foot_states_decodes_a_candump_log_and_counts_bad_frames(tmp_path):
    codec = Codec()
    good = codec.encode("FootState_RF", {"SoleQuat_W": 1.0, "Force_Z": 200.0, "Force_X": 10.0,
                                         "Contact": 1, "OrientationValid": 1,
                                         "WrenchValid": 1}, counter=1)
    bad = bytearray(good)
    bad[30] ^= 1
    log = tmp_path / "foot_bus.log"
    log.write_text(f"(1.000000) vcan0 022##1{good.hex()}\n"
                   f"(1.002500) vcan0 022##1{bytes(bad).hex()}\n")
    states, errors = foot_states(log)
    assert errors == {"crc": 1}
    rf = states["RF"]
    assert rf["force"].shape == (1, 3)
    assert rf["force"][0] == pytest.approx([10.0, 0.0, 200.0])
    assert rf["valid"].tolist() == [True]
    assert len(states["LF"]) == 0
