"""The per-foot config page (node ID, 6x6 calibration, bridge offsets, contact thresholds)
as firmware/BOARD.md lays it out, and the calibration file it is made from."""
import math
import struct
import zlib

import yaml

from . import board


class ConfigError(ValueError):
    """A calibration file or config page that cannot be used."""


def nominal_calibration():
    matrix = [[board.NOMINAL_DIAGONAL[r] if r == c else 0.0 for c in range(6)] for r in range(6)]
    return {"matrix": matrix, "offsets": [0.0] * 6, "contact_on_n": board.NOMINAL_CONTACT_ON_N,
            "contact_off_n": board.NOMINAL_CONTACT_OFF_N}


def load_calibration(path):
    """Reads a YAML/JSON calibration file: matrix (6x6, N and Nm per normalised bridge unit),
    offsets (6, normalised units), optional contact_on_n / contact_off_n."""
    try:
        with open(path, encoding="utf-8") as f:
            data = yaml.safe_load(f)
    except OSError as e:
        raise ConfigError(f"cannot read calibration file {path}: {e.strerror}") from e
    except yaml.YAMLError as e:
        raise ConfigError(f"calibration file {path} is not valid YAML/JSON: {e}") from e
    if not isinstance(data, dict):
        raise ConfigError(f"calibration file {path}: expected a mapping with 'matrix' and 'offsets'")
    cal = nominal_calibration()
    cal.update({k: data[k] for k in ("matrix", "offsets", "contact_on_n", "contact_off_n") if k in data})
    matrix, offsets = cal["matrix"], cal["offsets"]
    if not (isinstance(matrix, list) and len(matrix) == 6
            and all(isinstance(row, list) and len(row) == 6 for row in matrix)):
        raise ConfigError(f"calibration file {path}: 'matrix' must be 6 rows of 6 numbers")
    if not (isinstance(offsets, list) and len(offsets) == 6):
        raise ConfigError(f"calibration file {path}: 'offsets' must be 6 numbers")
    values = [v for row in matrix for v in row] + list(offsets) + [cal["contact_on_n"], cal["contact_off_n"]]
    if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in values):
        raise ConfigError(f"calibration file {path}: every value must be a finite number")
    if any(abs(v) > 1.0 for v in offsets):
        raise ConfigError(f"calibration file {path}: bridge offsets must be within +-1 (normalised units)")
    if not 0 <= cal["contact_off_n"] < cal["contact_on_n"]:
        raise ConfigError(f"calibration file {path}: need 0 <= contact_off_n < contact_on_n")
    return cal


def build_page(node_id, cal):
    """The 2 KiB config page: header, payload, CRC-32, the rest erased (0xFF)."""
    if node_id not in board.NODES.values():
        raise ConfigError(f"node ID {node_id} is not 1..4")
    payload = struct.pack("<B3x", node_id)
    payload += struct.pack("<36f", *[v for row in cal["matrix"] for v in row])
    payload += struct.pack("<6f", *cal["offsets"])
    payload += struct.pack("<2f", cal["contact_on_n"], cal["contact_off_n"])
    assert len(payload) == board.CONFIG_PAYLOAD_BYTES
    head = struct.pack("<IHH", board.CONFIG_MAGIC, board.CONFIG_VERSION, len(payload)) + payload
    page = head + struct.pack("<I", zlib.crc32(head))
    return page + b"\xff" * (board.PAGE_SIZE - len(page))


def parse_page(page):
    """Returns (node_id, calibration) of a valid page, or None (erased, wrong magic/version/CRC)."""
    if len(page) < 12 + board.CONFIG_PAYLOAD_BYTES:
        return None
    magic, version, length = struct.unpack_from("<IHH", page, 0)
    if magic != board.CONFIG_MAGIC or version != board.CONFIG_VERSION or length != board.CONFIG_PAYLOAD_BYTES:
        return None
    (crc,) = struct.unpack_from("<I", page, 8 + length)
    if crc != zlib.crc32(page[:8 + length]):
        return None
    node = page[8]
    values = struct.unpack_from("<44f", page, 12)
    cal = {"matrix": [list(values[r * 6:(r + 1) * 6]) for r in range(6)], "offsets": list(values[36:42]),
           "contact_on_n": values[42], "contact_off_n": values[43]}
    return node, cal
