"""tools/teleop: drive ANYmal from the keyboard through footd's command endpoint.

footd needs `command: {udp_port: PORT}` in its configuration (host/README.md, "Live commands").
Keys: w/s or Up/Down forward/back, a/d left/right, q/e or Left/Right turn, space stop,
t or Enter trot/stand, 1 standard / 2 terrain-aware controller, x or Esc quit. The screen shows
the commanded velocity, footd's command after clamping and rate limits, the estimated base
velocity, the controller mode, the gait and each foot's phase and health, refreshed live."""
import argparse
import curses
import sys
import time

from sf_teleop.client import Client, Teleop, parse_status

PERIOD_S = 0.1  # 10 Hz: well inside footd's 0.5 s watchdog


def draw(scr, op, status, error, age_s):
    scr.erase()
    scr.addstr(0, 0, "ANYmal teleop  (w/s a/d q/e  space stop  t trot/stand  1/2 mode  x quit)")
    scr.addstr(2, 0, f"operator  vx {op.vx:+.2f} m/s  vy {op.vy:+.2f} m/s  wz {op.wz:+.2f} rad/s  "
                     f"{'trot' if op.walk else 'stand'}")
    if status:
        c, e = status["cmd"], status["est"]
        scr.addstr(3, 0, f"footd     vx {c[0]:+.2f} m/s  vy {c[1]:+.2f} m/s  wz {c[2]:+.2f} rad/s  (commanded)")
        scr.addstr(4, 0, f"estimate  vx {e[0]:+.2f} m/s  vy {e[1]:+.2f} m/s  wz {e[2]:+.2f} rad/s")
        scr.addstr(5, 0, f"mode {status['mode']}  gait {status['gait']}  t {status['t']:.2f} s")
        feet = "  ".join(f"{leg} {phase:<6} {health}" for leg, (phase, health) in status["feet"].items())
        scr.addstr(6, 0, "feet  " + feet)
    scr.addstr(8, 0, f"footd: {'no reply yet' if age_s is None else f'last reply {age_s:.1f} s ago'}")
    if error:
        scr.addstr(9, 0, error[:200])
    scr.refresh()


def run(scr, client, op):
    curses.curs_set(0)
    scr.nodelay(True)
    scr.keypad(True)
    status, error, last_reply = None, "", None
    next_send = 0.0
    while True:
        try:
            k = scr.getkey()
        except curses.error:
            k = None
        if k is not None and not op.key(k):
            return 0
        now = time.monotonic()
        if now >= next_send:
            for m in op.messages():
                client.send(m)
            next_send = now + PERIOD_S
        for reply in client.replies():
            try:
                status, error = parse_status(reply), ""
            except ValueError as e:
                error = str(e)
            last_reply = now
        draw(scr, op, status, error, None if last_reply is None else now - last_reply)
        time.sleep(0.02)


def main(argv=None):
    p = argparse.ArgumentParser(prog="tools/teleop", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--port", type=int, required=True, help="footd's command.udp_port (127.0.0.1)")
    a = p.parse_args(argv)
    if not 0 < a.port < 65536:
        p.error(f"--port must be in 1..65535, got {a.port}")
    if not sys.stdin.isatty():
        print("tools/teleop: needs a terminal (stdin is not a tty)", file=sys.stderr)
        return 2
    client = Client(a.port)
    try:
        return curses.wrapper(run, client, Teleop())
    finally:
        client.send("vel 0 0 0")  # leave the robot standing still, not on the watchdog
        client.close()
