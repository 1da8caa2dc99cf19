"""The protocol for Python (package sf_protocol): _gen_base.py (constants, the ID layout, choices
as IntEnums, scales, the Message base), one module per bus (_gen_foot_bus.py, _gen_robot_bus.py:
one dataclass per message type over cantools' signal dicts) and the public module generated.py
that gathers them with MESSAGES and BY_ID (import from sf_protocol.generated)."""
from description import BUSES
from gen_consts import HEADER, camel, foot_instances, member, num, rate

PACKAGE = "protocol/python/sf_protocol"


def bus_module(bus):
    return f"_gen_{bus}_bus"


def py_type(sig):
    if sig.choices:
        return camel(sig.choices)
    return "float" if (sig.is_float or sig.is_scaled) else "bool" if sig.bits == 1 else "int"


def base_names(p):
    """The public names of _gen_base, re-exported by generated.py."""
    return (["NODE_BITS", "NODE_MASK", "FEET", "BRS", "can_id", "split_id", "Node", "MsgType", "CONSTANTS"]
            + [camel(name) for name in p.choices] + ["SCALES", "Message"])


def base_module(p):
    o = [f'"""{HEADER}', "",
         "The protocol's constants for Python: message types, nodes, the ID layout, choices as",
         "IntEnums, scales, and the base of the typed messages (sf_protocol.generated gathers them).", '"""',
         "import dataclasses", "import enum", "",
         f"NODE_BITS = {p.node_bits}", f"NODE_MASK = 0x{(1 << p.node_bits) - 1:X}",
         f"FEET = {tuple(p.feet)!r}", f"BRS = {p.brs}", "", "",
         "def can_id(msg_type, node):", '    """CAN ID = (type << NODE_BITS) | node."""',
         "    return (int(msg_type) << NODE_BITS) | int(node)", "", "",
         "def split_id(can_id):", '    """(type, node) of a CAN ID."""',
         "    return can_id >> NODE_BITS, can_id & NODE_MASK", "", "",
         "class Node(enum.IntEnum):"]
    o += [f"    {name} = {value}" for name, value in p.nodes.items()]
    o += ["", "", "class MsgType(enum.IntEnum):"]
    o += [f"    {m.name} = 0x{m.type:02X}" for m in p.messages if m.type is not None]
    o += ["", ""]
    o.append("CONSTANTS = {" + ", ".join(f"{k!r}: {v!r}" for k, v in p.constants.items()) + "}")
    for name, values in p.choices.items():
        o += ["", "", f"class {camel(name)}(enum.IntEnum):"]
        o += [f"    {label.upper()} = {v}" for v, label in values.items()]
    o += ["", "", "# (message type name, signal name) -> (scale, offset, minimum, maximum) of scaled signals.",
          "SCALES = {"]
    for m in p.messages:
        for s in m.signals:
            if s.is_scaled:
                o.append(f"    ({m.name!r}, {s.name!r}): ({num(s.scale)}, {num(s.offset)}, "
                         f"{num(s.minimum)}, {num(s.maximum)}),")
    o += ["}", "", "",
          "class Message:",
          '    """Base of the typed messages: fields in signal order (SIGNALS, _TYPES)."""',
          "    SIGNALS = ()",
          "    _TYPES = ()",
          "",
          "    @classmethod",
          "    def from_signals(cls, values):",
          '        """From a cantools signal dict (decode_choices=False)."""',
          "        return cls(*(t(values[n]) for t, n in zip(cls._TYPES, cls.SIGNALS)))",
          "",
          "    def to_signals(self):",
          '        """To a cantools signal dict (E2E signals 0)."""',
          "        out = {'E2eCounter': 0, 'E2eCrc': 0}",
          "        for n, f in zip(self.SIGNALS, dataclasses.fields(self)):",
          "            v = getattr(self, f.name)",
          "            out[n] = v if isinstance(v, float) else int(v)",
          "        return out", ""]
    return "\n".join(o)


def message_class(m, p):
    o = ["", "", "@dataclasses.dataclass", f"class {m.name}(Message):",
         f'    """{m.comment.replace("{foot}", "<foot>")}"""']
    fields = [s for s in m.signals if not s.e2e]
    types = [py_type(s) for s in fields]
    for s, t in zip(fields, types):
        default = f"{t}.{p.choices[s.choices][min(p.choices[s.choices])].upper()}" if s.choices else \
            {"float": "0.0", "bool": "False", "int": "0"}[t]
        o.append(f"    {member(s)}: {t} = {default}")
    o.append(f"    NAME = {m.name!r}")
    if m.per_foot:
        o.append("    FOOT_NAMES = (" + " ".join(f"{i.name!r}," for i in foot_instances(m, p)) + ")  # leg order")
        o.append(f"    TYPE = MsgType.{m.name}")
    else:
        o.append(f"    ID = 0x{m.instances[0].frame_id:03X}")
    o.append(f"    BYTES = {m.length}")
    o.append(f"    RATE_HZ = {rate(m)}  # nominal; 0 = on event")
    o.append(f"    BUS = {m.bus!r}")
    o.append("    SIGNALS = (" + " ".join(f"{s.name!r}," for s in fields) + ")")
    o.append("    _TYPES = (" + " ".join(f"{t}," for t in types) + ")")
    if m.per_foot:
        o += ["", "    @staticmethod", "    def id(node):", f"        return can_id(MsgType.{m.name}, node)"]
    return o


def bus_messages(p, bus):
    return [m for m in p.messages if m.bus == bus]


def bus_file(p, bus):
    messages = bus_messages(p, bus)
    used = {"Message", "MsgType", "can_id"} | {camel(s.choices) for m in messages for s in m.signals if s.choices}
    o = [f'"""{HEADER}', "", f"The typed messages of the {bus} bus (sf_protocol.generated gathers them).", '"""',
         "import dataclasses", "",
         f"from ._gen_base import {', '.join(sorted(used))}"]
    for m in messages:
        o += message_class(m, p)
    o.append("")
    return "\n".join(o)


def public_module(p):
    names = base_names(p) + [m.name for m in p.messages] + ["MESSAGES", "BY_ID"]
    o = [f'"""{HEADER}', "",
         "The protocol's constants for Python: message types, nodes, the ID layout, choices as",
         "IntEnums, scales; one typed message per type (a dataclass) over cantools' signal dicts.", '"""',
         "from ._gen_base import (" + ", ".join(base_names(p)) + ")"]
    for bus in BUSES:
        o.append(f"from .{bus_module(bus)} import (" + ", ".join(m.name for m in bus_messages(p, bus)) + ")")
    o += ["", "__all__ = [" + ", ".join(repr(n) for n in names) + "]", "",
          "MESSAGES = (" + " ".join(f"{m.name}," for m in p.messages) + ")", "",
          "# CAN ID -> (DBC message name, message type, node) of every message of the protocol.",
          "BY_ID = {"]
    for inst, m in sorted(((i, m) for m in p.messages for i in m.instances), key=lambda im: im[0].frame_id):
        o.append(f"    0x{inst.frame_id:03X}: ({inst.name!r}, {m.name}, {inst.node}),")
    o += ["}", ""]
    return "\n".join(o)


def modules(p):
    """Every Python file: {path from the repository root: text}."""
    out = {f"{PACKAGE}/generated.py": public_module(p), f"{PACKAGE}/_gen_base.py": base_module(p)}
    for bus in BUSES:
        out[f"{PACKAGE}/{bus_module(bus)}.py"] = bus_file(p, bus)
    return out
