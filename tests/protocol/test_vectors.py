"""Golden vectors, Python side: cantools + sf_protocol agree with protocol/vectors/vectors.json
byte for byte, including the E2E CRC and the counter wrap-around."""
import json
import math

import pytest

from sf_protocol import Codec, FrameError

VECTORS = json.load(open(Codec().dbc_path.replace("foot_bus.dbc", "vectors/vectors.json")))


@pytest.mark.parametrize("case", VECTORS["cases"], ids=lambda c: c["name"])
def test_vector_case(case):
    codec = Codec()
    for frame in case["frames"]:
        data = bytes.fromhex(frame["data"])
        if frame["expect"] != "ok":
            with pytest.raises(FrameError) as err:
                codec.decode(frame["id"], data)
            assert err.value.status == frame["expect"]
            continue
        name, values = codec.decode(frame["id"], data)
        assert set(values) == set(frame["values"])
        for signal, want in frame["values"].items():
            assert math.isclose(values[signal], want, rel_tol=1e-9, abs_tol=1e-9), signal
        assert codec.encode(name, values, counter=int(values["E2eCounter"])) == data
