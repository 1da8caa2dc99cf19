"""Loads and checks protocol/sf_protocol.yaml into a small model the generators share.

A message *type* (FootState) has one layout; its *instances* are the DBC messages
(FootState_LF .. FootState_RH, each with its own CAN ID and sender/receivers). Errors name
the message and signal at fault and raise DescriptionError.
"""
import ast
import math
import operator
import pathlib
from dataclasses import dataclass, field

import yaml

DESCRIPTION = pathlib.Path(__file__).resolve().parents[1] / "sf_protocol.yaml"
FD_LENGTHS = (8, 12, 16, 20, 24, 32, 48, 64)


class DescriptionError(ValueError):
    pass


@dataclass
class Signal:
    name: str
    start: int
    bits: int
    signed: bool = False
    is_float: bool = False
    scale: float = 1.0
    offset: float = 0.0
    minimum: float = 0.0
    maximum: float = 0.0
    unit: str = ""
    choices: str = ""           # name of a choice set, "" for none
    comment: str = ""
    e2e: bool = False

    @property
    def is_scaled(self):
        return not self.is_float and (self.scale != 1.0 or self.offset != 0.0)


@dataclass
class Instance:
    name: str                   # DBC message name
    frame_id: int
    node: int                   # node number in the ID (per-foot: 1..4, broadcast: 15)
    sender: str
    receivers: list
    comment: str


@dataclass
class Message:
    name: str
    bus: str
    length: int
    comment: str
    rate_hz: object             # int, or None (on event)
    type: object                # int or None (fixed-ID message)
    per_foot: bool
    signals: list
    instances: list = field(default_factory=list)


@dataclass
class Protocol:
    version: str
    comment: str
    node_bits: int
    nodes: dict                 # name -> number
    feet: list
    dbc_nodes: list
    brs: bool
    constants: dict
    choices: dict               # name -> {int: label}
    messages: list

    @property
    def broadcast_node(self):
        return self.nodes["ALL"]

    def instances(self):
        return sorted((i for m in self.messages for i in m.instances), key=lambda i: i.frame_id)


_OPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul,
        ast.Div: operator.truediv, ast.Pow: operator.pow, ast.USub: operator.neg}


def evaluate(expr, names, where):
    """A number, or an arithmetic expression over numbers, pi and the constants."""
    if isinstance(expr, (int, float)) and not isinstance(expr, bool):
        return float(expr)
    if not isinstance(expr, str):
        raise DescriptionError(f"{where}: expected a number or an expression, got {expr!r}")

    def ev(node):
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return float(node.value)
        if isinstance(node, ast.Name):
            if node.id == "pi":
                return math.pi
            if node.id in names:
                return float(names[node.id])
            raise DescriptionError(f"{where}: unknown name {node.id!r} in {expr!r}")
        if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](ev(node.left), ev(node.right))
        if isinstance(node, ast.UnaryOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](ev(node.operand))
        raise DescriptionError(f"{where}: not an arithmetic expression: {expr!r}")

    try:
        return ev(ast.parse(expr, mode="eval"))
    except SyntaxError as err:
        raise DescriptionError(f"{where}: bad expression {expr!r}: {err.msg}") from None


def _keys(d, allowed, where):
    if not isinstance(d, dict):
        raise DescriptionError(f"{where}: expected a mapping, got {d!r}")
    unknown = set(d) - set(allowed)
    if unknown:
        raise DescriptionError(f"{where}: unknown key(s) {', '.join(sorted(unknown))}")


SIGNAL_KEYS = ("name", "bits", "start", "signed", "float", "scale", "offset", "min", "max", "unit",
               "choices", "comment", "each")
BUSES = ("foot", "robot")  # the foot bus (feet, host, bench) and the robot bus (drives, torso IMU)
MESSAGE_KEYS = ("name", "bus", "type", "id", "per_foot", "node", "broadcast", "sender", "receivers",
                "length", "rate_hz", "comment", "signals")


def _signal(spec, start, proto_consts, choices, where, e2e=False):
    _keys(spec, SIGNAL_KEYS, where)
    for key in ("name", "bits"):
        if key not in spec:
            raise DescriptionError(f"{where}: missing {key!r}")
    bits = spec["bits"]
    if not isinstance(bits, int) or not 1 <= bits <= 64:
        raise DescriptionError(f"{where}: bits must be 1..64, got {bits!r}")
    sig = Signal(name=str(spec["name"]), start=int(spec.get("start", start)), bits=bits,
                 signed=bool(spec.get("signed", False)), is_float=bool(spec.get("float", False)),
                 unit=str(spec.get("unit", "")), comment=str(spec.get("comment", "")), e2e=e2e)
    if sig.is_float and bits not in (32, 64):
        raise DescriptionError(f"{where}: a float signal is 32 or 64 bits")
    sig.scale = evaluate(spec.get("scale", 1), proto_consts, f"{where}.scale")
    sig.offset = evaluate(spec.get("offset", 0), proto_consts, f"{where}.offset")
    if sig.scale == 0:
        raise DescriptionError(f"{where}: scale 0")
    sig.choices = str(spec.get("choices", ""))
    if sig.choices:
        if sig.choices not in choices:
            raise DescriptionError(f"{where}: unknown choice set {sig.choices!r}")
        values = choices[sig.choices]
        lo, hi = min(values), max(values)
        if hi >= 1 << bits:
            raise DescriptionError(f"{where}: choice value {hi} does not fit in {bits} bits")
    elif sig.signed:
        lo, hi = -(1 << (bits - 1)), (1 << (bits - 1)) - 1
    else:
        lo, hi = 0, (1 << bits) - 1
    lo, hi = lo * sig.scale + sig.offset, hi * sig.scale + sig.offset
    sig.minimum = evaluate(spec["min"], proto_consts, f"{where}.min") if "min" in spec else lo
    sig.maximum = evaluate(spec["max"], proto_consts, f"{where}.max") if "max" in spec else hi
    if sig.minimum > sig.maximum:
        raise DescriptionError(f"{where}: min {sig.minimum} > max {sig.maximum}")
    return sig


def _expand(spec, where):
    """A signal spec with `each:` becomes one spec per item ({} in name and comment)."""
    if "each" not in spec:
        return [spec]
    out = []
    for item in spec["each"]:
        s = {k: v for k, v in spec.items() if k != "each"}
        s["name"] = str(spec["name"]).replace("{}", str(item))
        if "comment" in spec:
            s["comment"] = str(spec["comment"]).replace("{}", str(item))
        out.append(s)
    if not out or out[0]["name"] == spec["name"]:
        raise DescriptionError(f"{where}: `each` needs a non-empty list and {{}} in the name")
    return out


def _nodes_of(names, foot, proto, where):
    out = []
    for n in names:
        if n == "feet":
            out += proto.feet
        elif n == "foot":
            if foot is None:
                raise DescriptionError(f"{where}: `foot` only in a per-foot message")
            out.append(foot)
        elif n in proto.dbc_nodes:
            out.append(n)
        else:
            raise DescriptionError(f"{where}: unknown node {n!r}")
    return out


def _instances(msg, spec, proto, where):
    sender, receivers = spec.get("sender", ""), spec.get("receivers", [])
    if not isinstance(receivers, list) or not receivers:
        raise DescriptionError(f"{where}: receivers must be a non-empty list")

    def make(name, frame_id, node, foot, comment):
        # The all-feet instance of a per-foot message: `foot` means every foot.
        feet = (lambda names: ["feet" if n == "foot" else n for n in names]) if foot == "ALL" else list
        return Instance(name, frame_id, node, _nodes_of(feet([sender]), foot, proto, where)[0],
                        _nodes_of(feet(receivers), foot, proto, where), comment)

    if msg.per_foot:
        for foot in proto.feet:
            node = proto.nodes[foot]
            msg.instances.append(make(f"{msg.name}_{foot}", (msg.type << proto.node_bits) | node, node,
                                      foot, msg.comment.replace("{foot}", foot)))
        if "broadcast" in spec:
            node = proto.broadcast_node
            msg.instances.append(make(f"{msg.name}_ALL", (msg.type << proto.node_bits) | node, node,
                                      "ALL", msg.comment + str(spec["broadcast"])))
    elif spec.get("node") == "broadcast":
        node = proto.broadcast_node
        msg.instances.append(make(msg.name, (msg.type << proto.node_bits) | node, node, None, msg.comment))
    elif "id" in spec:
        msg.instances.append(make(msg.name, int(spec["id"]), 0, None, msg.comment))
    else:
        raise DescriptionError(f"{where}: give `type` with `per_foot: true` or `node: broadcast`, or an `id`")


def load(path=DESCRIPTION):
    try:
        doc = yaml.safe_load(pathlib.Path(path).read_text())
    except yaml.YAMLError as err:
        raise DescriptionError(f"{path}: {err}") from None
    _keys(doc, ("protocol", "constants", "choices", "messages"), str(path))
    p = doc["protocol"]
    _keys(p, ("version", "comment", "node_bits", "nodes", "feet", "dbc_nodes", "brs", "e2e"), "protocol")
    choices = {}
    for name, values in (doc.get("choices") or {}).items():
        if not isinstance(values, dict) or not all(isinstance(k, int) for k in values):
            raise DescriptionError(f"choices.{name}: expected {{integer: label}}")
        choices[name] = {int(k): str(v) for k, v in values.items()}
    consts = {str(k): evaluate(v, {}, f"constants.{k}") for k, v in (doc.get("constants") or {}).items()}
    proto = Protocol(version=str(p["version"]), comment=str(p["comment"]), node_bits=int(p["node_bits"]),
                     nodes={str(k): int(v) for k, v in p["nodes"].items()}, feet=list(p["feet"]),
                     dbc_nodes=list(p["dbc_nodes"]), brs=bool(p["brs"]), constants=consts,
                     choices=choices, messages=[])
    e2e_specs = p["e2e"]
    ids = {}
    for k, spec in enumerate(doc["messages"]):
        where = f"messages[{k}]" + (f" ({spec['name']})" if isinstance(spec, dict) and "name" in spec else "")
        _keys(spec, MESSAGE_KEYS, where)
        for key in ("name", "bus", "length", "sender", "receivers", "signals"):
            if key not in spec:
                raise DescriptionError(f"{where}: missing {key!r}")
        if spec["bus"] not in BUSES:
            raise DescriptionError(f"{where}: bus must be one of {', '.join(BUSES)}, got {spec['bus']!r}")
        if spec["length"] not in FD_LENGTHS:
            raise DescriptionError(f"{where}: length {spec['length']} is not a CAN FD DLC length")
        per_foot = bool(spec.get("per_foot", False))
        if (per_foot or spec.get("node") == "broadcast") and "type" not in spec:
            raise DescriptionError(f"{where}: a per-foot or broadcast message needs a `type`")
        msg = Message(name=str(spec["name"]), bus=spec["bus"], length=int(spec["length"]),
                      comment=str(spec.get("comment", "")), rate_hz=spec.get("rate_hz"),
                      type=spec.get("type"), per_foot=per_foot, signals=[])
        start = 0
        for e in e2e_specs:
            msg.signals.append(_signal(e, start, consts, choices, f"{where}.e2e", e2e=True))
            start = msg.signals[-1].start + msg.signals[-1].bits
        for j, raw_spec in enumerate(spec["signals"]):
            for s in _expand(raw_spec, f"{where}.signals[{j}]"):
                sig = _signal(s, start, consts, choices, f"{where}.{s.get('name', j)}")
                if sig.start < start:
                    raise DescriptionError(f"{where}.{sig.name}: starts at bit {sig.start}, overlapping "
                                           f"the previous signal (ends at {start})")
                msg.signals.append(sig)
                start = sig.start + sig.bits
        if start > 8 * msg.length:
            raise DescriptionError(f"{where}: signals end at bit {start}, beyond {msg.length} bytes")
        names = [s.name for s in msg.signals]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            raise DescriptionError(f"{where}: duplicate signal(s) {', '.join(sorted(dup))}")
        _instances(msg, spec, proto, where)
        for inst in msg.instances:
            if inst.frame_id in ids:
                raise DescriptionError(f"{where}: ID 0x{inst.frame_id:03X} also used by {ids[inst.frame_id]}")
            if not 0 <= inst.frame_id < 0x800:
                raise DescriptionError(f"{where}: ID 0x{inst.frame_id:X} is not an 11-bit identifier")
            ids[inst.frame_id] = inst.name
        proto.messages.append(msg)
    return proto
