"""The command endpoint's client: one ASCII datagram per message, one status reply each."""
import socket

STEP_VX_MPS = 0.1
STEP_VY_MPS = 0.05
STEP_WZ_RADPS = 0.1


def parse_status(text):
    """A footd status reply as a dict: t, mode, gait, walk, cmd/est (3-tuples), feet {leg: (phase, health)}.

    Raises ValueError naming what is wrong for anything else (an "error <reason>" reply included)."""
    if text.startswith("error "):
        raise ValueError(f"footd refused the command: {text[6:]}")
    fields = text.split()
    if not fields or fields[0] != "status":
        raise ValueError(f"not a status reply: {text!r}")
    out = {}
    for f in fields[1:]:
        key, _, value = f.partition("=")
        if key in ("cmd", "est"):
            out[key] = tuple(float(v) for v in value.split(","))
        elif key == "feet":
            out[key] = {leg: (phase, health) for leg, phase, health in
                        (item.split(":") for item in value.split(","))}
        elif key == "t":
            out[key] = float(value)
        elif key == "walk":
            out[key] = value == "1"
        else:
            out[key] = value
    return out


class Client:
    """Sends commands to footd on 127.0.0.1:port and reads its replies (non-blocking)."""

    def __init__(self, port, host="127.0.0.1"):
        if host not in ("127.0.0.1", "localhost"):
            raise ValueError("the command endpoint listens on 127.0.0.1 only")
        self.addr = ("127.0.0.1", port)
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.setblocking(False)

    def send(self, text):
        self.sock.sendto(text.encode("ascii"), self.addr)

    def replies(self):
        """Every reply received since the last call (decoded strings)."""
        out = []
        while True:
            try:
                data = self.sock.recv(1024)
            except (BlockingIOError, ConnectionRefusedError):
                return out
            out.append(data.decode("ascii", "replace"))

    def close(self):
        self.sock.close()


class Teleop:
    """The operator's command state, changed by keys; `message()` is what goes out each period."""

    def __init__(self, limits=(0.8, 0.4, 0.8)):
        self.vx = self.vy = self.wz = 0.0
        self.walk = False
        self.limits = limits
        self.pending = []  # one-shot messages (walk / stand / mode) to send next

    def key(self, k):
        """Applies one key (a curses key name or character); returns False for quit."""
        lim_vx, lim_vy, lim_wz = self.limits
        if k in ("w", "KEY_UP"):
            self.vx = min(self.vx + STEP_VX_MPS, lim_vx)
        elif k in ("s", "KEY_DOWN"):
            self.vx = max(self.vx - STEP_VX_MPS, -lim_vx)
        elif k == "a":
            self.vy = min(self.vy + STEP_VY_MPS, lim_vy)
        elif k == "d":
            self.vy = max(self.vy - STEP_VY_MPS, -lim_vy)
        elif k in ("q", "KEY_LEFT"):
            self.wz = min(self.wz + STEP_WZ_RADPS, lim_wz)
        elif k in ("e", "KEY_RIGHT"):
            self.wz = max(self.wz - STEP_WZ_RADPS, -lim_wz)
        elif k == " ":
            self.vx = self.vy = self.wz = 0.0
        elif k in ("t", "\n"):
            self.walk = not self.walk
            self.pending.append("walk" if self.walk else "stand")
        elif k == "1":
            self.pending.append("mode standard")
        elif k == "2":
            self.pending.append("mode terrain_aware")
        elif k in ("x", "\x1b"):
            return False
        # Round away float noise so 0.1 + 0.2 shows as 0.3.
        self.vx, self.vy, self.wz = (round(v, 3) for v in (self.vx, self.vy, self.wz))
        return True

    def messages(self):
        out, self.pending = self.pending, []
        return out + [f"vel {self.vx:.3f} {self.vy:.3f} {self.wz:.3f}"]
