"""tools/teleop's pieces without a terminal: keys -> commands, status replies, the UDP client."""
import socket
import time

import pytest


from sf_teleop.client import Client, Teleop, parse_status  # noqa: E402

STATUS = ("status t=12.345 mode=terrain_aware gait=trot walk=1 cmd=0.300,0.000,0.100 "
          "est=0.280,-0.010,0.090 feet=LF:stance:ok,RF:swing:ok,LH:swing:degraded,RH:late:stale")


def test_parse_status_reads_every_field():
    s = parse_status(STATUS)
    assert s["t"] == pytest.approx(12.345)
    assert s["mode"] == "terrain_aware" and s["gait"] == "trot" and s["walk"] is True
    assert s["cmd"] == (0.3, 0.0, 0.1)
    assert s["est"] == pytest.approx((0.28, -0.01, 0.09))
    assert s["feet"] == {"LF": ("stance", "ok"), "RF": ("swing", "ok"), "LH": ("swing", "degraded"),
                         "RH": ("late", "stale")}


def test_parse_status_names_a_refusal_and_garbage():
    with pytest.raises(ValueError, match="refused the command: unknown verb"):
        parse_status("error unknown verb (vel, walk, stand, mode, status)")
    with pytest.raises(ValueError, match="not a status reply"):
        parse_status("hello")


def test_keys_step_the_command_clamp_it_and_space_stops():
    op = Teleop(limits=(0.3, 0.1, 0.5))
    for _ in range(5):
        op.key("w")
    op.key("a")
    op.key("a")
    op.key("a")
    op.key("KEY_LEFT")
    assert (op.vx, op.vy, op.wz) == (0.3, 0.1, 0.1)  # clamped to the limits
    op.key("t")
    op.key("2")
    assert op.messages() == ["walk", "mode terrain_aware", "vel 0.300 0.100 0.100"]
    assert op.messages() == ["vel 0.300 0.100 0.100"]  # one-shot messages go once
    op.key(" ")
    assert op.messages() == ["vel 0.000 0.000 0.000"]
    op.key("t")
    assert op.messages()[0] == "stand"
    assert op.key("x") is False


def test_client_talks_udp_on_loopback_only():
    server = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    server.bind(("127.0.0.1", 0))
    server.settimeout(2.0)
    c = Client(server.getsockname()[1])
    c.send("vel 0.1 0 0")
    data, peer = server.recvfrom(256)
    assert data == b"vel 0.1 0 0"
    server.sendto(STATUS.encode(), peer)
    replies = []
    for _ in range(200):
        replies += c.replies()
        if replies:
            break
        time.sleep(0.01)
    assert replies == [STATUS]
    c.close()
    server.close()
    with pytest.raises(ValueError, match="127.0.0.1 only"):
        Client(1234, host="10.0.0.1")
