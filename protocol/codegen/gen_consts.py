"""C, C++ and Python constants of the protocol description: message types, nodes, the ID
layout, IDs, lengths, rates, names (of each type, its per-foot DBC instances and its signals),
choices as enums, scales and limits of the scaled signals, and (C++ and Python) one typed
message per type over the generic DBC-order value array."""
import re

HEADER = "Generated from protocol/sf_protocol.yaml by protocol/codegen/gen_protocol.py. Do not edit."


def snake(name):
    """FootState -> foot_state, Force_X -> force_x, SampleTime_us -> sample_time_us (cantools'
    own conversion, so the C names match the generated codec's)."""
    from cantools.database.can.c_source import camel_to_snake_case
    return camel_to_snake_case(name)


def upper(name):
    return snake(name).upper()


def camel(label):
    """stream_raw -> StreamRaw, LF -> Lf (C++ enumerators kStreamRaw)."""
    return "".join(p[:1].upper() + p[1:].lower() for p in re.split(r"[_\W]+", label) if p)


def num(x):
    """Shortest text that reads back as the same double (C, C++ and Python alike)."""
    return repr(float(x)) if not float(x).is_integer() or abs(x) >= 1e16 else repr(float(x))


def c_double(x):
    s = num(x)
    return s if any(ch in s for ch in ".en") else s + ".0"


def member(sig):
    """C/C++ field name of a signal (snake case, cantools' rule)."""
    return snake(sig.name)


def rate(m):
    return m.rate_hz or 0


def foot_instances(m, p):
    """A per-foot type's instance of each foot, in leg order (without the all-feet one)."""
    by_node = {i.node: i for i in m.instances}
    return [by_node[p.nodes[f]] for f in p.feet]


# ------------------------------------------------------------------------------------ C
def c_header(p):
    o = [f"/* {HEADER} */",
         "/* The protocol's constants for C (firmware, protocol/c, host). The typed codec per message",
         " * type is sf_protocol_codec.h (cantools, generated at build time from the same description):",
         " * struct sf_<type>_t, sf_<type>_pack(), sf_<type>_unpack(); the ID of a per-foot type is",
         " * SF_<TYPE>_ID(node). */",
         "#ifndef SF_PROTOCOL_H", "#define SF_PROTOCOL_H", "", "#include <stdint.h>", "",
         f"/* ID layout: CAN ID = (type << {p.node_bits}) | node. */",
         f"#define SF_NODE_BITS {p.node_bits}u",
         f"#define SF_NODE_MASK 0x{(1 << p.node_bits) - 1:X}u",
         "#define SF_CAN_ID(type, node) ((uint32_t)(((uint32_t)(type) << SF_NODE_BITS) | (uint32_t)(node)))",
         "#define SF_ID_TYPE(id) ((uint32_t)(id) >> SF_NODE_BITS)",
         "#define SF_ID_NODE(id) ((uint32_t)(id) & SF_NODE_MASK)", ""]
    o.append("/* Nodes; a foot's node is its leg index + 1 (leg order " + ", ".join(p.feet) + "). */")
    for name, value in p.nodes.items():
        o.append(f"#define SF_NODE_{name} {value}u")
    o.append(f"#define SF_NUM_FEET {len(p.feet)}u")
    o.append(f"#define SF_FIRST_FOOT_NODE {p.nodes[p.feet[0]]}u")
    o.append(f"/* Every frame is CAN FD{' with bit-rate switching' if p.brs else ''}: the flags bit of "
             "struct canfd_frame (Linux CANFD_BRS). */")
    o.append(f"#define SF_CANFD_FLAG_BRS 0x01u")
    o.append(f"#define SF_FRAME_FLAGS {'SF_CANFD_FLAG_BRS' if p.brs else '0u'}")
    o += ["", "/* Physical constants the scales are derived from. */"]
    for name, value in p.constants.items():
        o.append(f"#define SF_{name.upper()} {c_double(value)}")
    o += ["", "/* Message types (the ID's upper bits) of the per-foot and broadcast messages. */"]
    for m in p.messages:
        if m.type is not None:
            o.append(f"#define SF_TYPE_{upper(m.name)} 0x{m.type:02X}u")
    o += ["", "/* IDs, lengths (bytes) and nominal rates (Hz, 0 = on event). */"]
    for m in p.messages:
        u = upper(m.name)
        if m.per_foot:
            o.append(f"#define SF_{u}_ID(node) SF_CAN_ID(SF_TYPE_{u}, node)")
            if len(m.instances) > len(p.feet):
                o.append(f"#define SF_{u}_ALL_ID SF_CAN_ID(SF_TYPE_{u}, SF_NODE_ALL)")
        elif m.type is not None:
            o.append(f"#define SF_{u}_ID SF_CAN_ID(SF_TYPE_{u}, SF_NODE_ALL)")
        else:
            o.append(f"#define SF_{u}_ID 0x{m.instances[0].frame_id:03X}u")
        o.append(f"#define SF_{u}_BYTES {m.length}u")
        o.append(f"#define SF_{u}_RATE_HZ {rate(m)}u")
    o += ["", "/* Names: a type's DBC name (a per-foot type's instances append _<foot>) and its signal",
          " * names in DBC order, the value array of sf_frame_decode() (with the two E2E signals), as an",
          " * initializer: static const char *const names[] = SF_<TYPE>_SIGNAL_NAMES; */"]
    for m in p.messages:
        u = upper(m.name)
        o.append(f'#define SF_{u}_NAME "{m.name}"')
        if m.per_foot:
            o.append(f"#define SF_{u}_FOOT_NAMES {{" + ", ".join(f'"{i.name}"' for i in foot_instances(m, p)) + "}")
        o.append(f"#define SF_{u}_SIGNAL_NAMES {{" + ", ".join(f'"{s.name}"' for s in m.signals) + "}")
    o += ["", "/* Choices (the DBC's value tables). */"]
    for name, values in p.choices.items():
        o.append(f"typedef enum {{")
        for v, label in values.items():
            o.append(f"    SF_{name.upper()}_{label.upper()} = {v},")
        o.append(f"}} sf_{name}_t;")
        o.append(f"#define SF_{name.upper()}_MAX {max(values)}u")
    o += ["", "/* Scaled signals: physical = raw * SCALE (+ OFFSET); PER_STEP = 1 / SCALE; MIN/MAX the",
          " * physical range. */"]
    for m in p.messages:
        for s in m.signals:
            if s.is_scaled:
                b = f"SF_{upper(m.name)}_{upper(s.name)}"
                o.append(f"#define {b}_SCALE {c_double(s.scale)}")
                if s.offset:
                    o.append(f"#define {b}_OFFSET {c_double(s.offset)}")
                o.append(f"#define {b}_PER_STEP {c_double(1.0 / s.scale)}")
                o.append(f"#define {b}_MIN {c_double(s.minimum)}")
                o.append(f"#define {b}_MAX {c_double(s.maximum)}")
    o += ["", "/* Limits of the unscaled integer and float signals (the DBC's [min|max]). */"]
    for m in p.messages:
        for s in m.signals:
            if s.e2e or s.is_scaled or s.choices or (not s.is_float and s.bits > 32):
                continue
            b = f"SF_{upper(m.name)}_{upper(s.name)}"
            if s.is_float:
                o.append(f"#define {b}_MIN {c_double(s.minimum)}")
                o.append(f"#define {b}_MAX {c_double(s.maximum)}")
            else:
                if s.minimum:
                    o.append(f"#define {b}_MIN {int(s.minimum)}")
                o.append(f"#define {b}_MAX {int(s.maximum)}u")
    o += ["", "#endif /* SF_PROTOCOL_H */", ""]
    return "\n".join(o)


# ---------------------------------------------------------------------------------- C++
def cpp_type(sig, p):
    if sig.choices:
        return camel(sig.choices)
    if sig.is_float or sig.is_scaled:
        return "double"
    if sig.bits == 1:
        return "bool"
    return "uint64_t" if sig.bits > 32 else "uint32_t" if sig.bits > 16 else "uint16_t" if sig.bits > 8 else "uint8_t"


def cpp_header(p):
    o = [f"// {HEADER}",
         "// The protocol for C++ (host, bench): constants, enums, and one typed message per type.",
         "// A message converts to and from the DBC-order value array of sf_frame_decode() and",
         "// sf_frame_encode() (sf/frame.h), which do the E2E, range and rounding work.",
         "#pragma once", "", "#include <array>", "#include <cstddef>", "#include <cstdint>", "#include <limits>", "#include <tuple>", "",
         "#include \"sf/can_frame.hpp\"", "",
         "namespace sf::proto {", "",
         f"inline constexpr uint32_t kNodeBits = {p.node_bits};",
         f"inline constexpr uint32_t kNodeMask = 0x{(1 << p.node_bits) - 1:X};",
         "// CAN ID = (type << kNodeBits) | node.",
         "constexpr uint32_t can_id(uint32_t type, uint32_t node) { return (type << kNodeBits) | node; }",
         "constexpr uint32_t id_type(uint32_t id) { return id >> kNodeBits; }",
         "constexpr uint32_t id_node(uint32_t id) { return id & kNodeMask; }", "",
         "namespace detail {",
         "// A decoded physical value as an unsigned integer, saturated: a 64-bit signal's all-ones",
         "// raw value decodes to exactly 2^64, which a plain cast cannot hold (undefined behaviour).",
         "template <typename T>",
         "constexpr T to_uint(double v) {",
         "  constexpr double kLimit = static_cast<double>(std::numeric_limits<T>::max()) + 1.0;  // 2^bits",
         "  if (!(v > 0.0)) return T{0};",
         "  return v >= kLimit ? std::numeric_limits<T>::max() : static_cast<T>(v);",
         "}",
         "}  // namespace detail", ""]
    for name, value in p.nodes.items():
        o.append(f"inline constexpr uint32_t kNode{camel(name)} = {value};")
    o.append(f"inline constexpr int kNumFeet = {len(p.feet)};")
    o.append("// The feet's names in leg order.")
    o.append("inline constexpr std::array<const char*, kNumFeet> kFeetNames = {"
             + ", ".join(f'"{f}"' for f in p.feet) + "};")
    o.append("// A foot's node from its leg index (leg order " + ", ".join(p.feet) + ") and back.")
    o.append(f"constexpr uint32_t foot_node(int leg) {{ return static_cast<uint32_t>(leg) + {p.nodes[p.feet[0]]}; }}")
    o.append(f"constexpr int foot_leg(uint32_t node) {{ return static_cast<int>(node) - {p.nodes[p.feet[0]]}; }}")
    o.append(f"constexpr bool is_foot_node(uint32_t node) {{ return node >= {p.nodes[p.feet[0]]} && node < "
             f"{p.nodes[p.feet[0]] + len(p.feet)}; }}")
    o.append("// The flags of every frame of the protocol (sf/can_frame.hpp).")
    o.append(f"inline constexpr uint8_t kFrameFlags = {'sf::can::kFlagBrs' if p.brs else '0'};")
    o.append("")
    for name, value in p.constants.items():
        o.append(f"inline constexpr double k{camel(name)} = {c_double(value)};")
    o += ["", "// Message types (the ID's upper bits) of the per-foot and broadcast messages."]
    o.append("enum class MsgType : uint32_t {")
    for m in p.messages:
        if m.type is not None:
            o.append(f"  k{m.name} = 0x{m.type:02X},")
    o += ["};", "", "// Choices (the DBC's value tables)."]
    for name, values in p.choices.items():
        o.append(f"enum class {camel(name)} : uint8_t {{")
        for v, label in values.items():
            o.append(f"  k{camel(label)} = {v},")
        o.append("};")
        o.append(f"inline constexpr int k{camel(name)}Max = {max(values)};")
    o.append("")
    for m in p.messages:
        o += cpp_message(m, p)
    o += ["// Every message type, in the description's order (generic code, tests).",
          "using Messages = std::tuple<" + ", ".join(m.name for m in p.messages) + ">;", "",
          "namespace detail {",
          "constexpr bool same_name(const char* a, const char* b) {",
          "  while (*a != '\\0' && *a == *b) ++a, ++b;",
          "  return *a == *b;",
          "}",
          "}  // namespace detail", "",
          "// The index of a signal in M::kSignalNames (the value array), or -1: a name the code refers",
          "// to is checked at compile time (static_assert(signal_index<M>(\"X\") >= 0)).",
          "template <typename M>",
          "constexpr int signal_index(const char* name) {",
          "  for (int i = 0; i < M::kSignals; ++i)",
          "    if (detail::same_name(M::kSignalNames[static_cast<std::size_t>(i)], name)) return i;",
          "  return -1;",
          "}", "",
          "// The names of the signals First .. Last - 1 of M (a run of signals, in DBC order).",
          "template <typename M, int First, int Last>",
          "constexpr std::array<const char*, static_cast<std::size_t>(Last - First)> signal_names() {",
          "  static_assert(0 <= First && First < Last && Last <= M::kSignals, \"a run of M's signals\");",
          "  std::array<const char*, static_cast<std::size_t>(Last - First)> out{};",
          "  for (int i = First; i < Last; ++i)",
          "    out[static_cast<std::size_t>(i - First)] = M::kSignalNames[static_cast<std::size_t>(i)];",
          "  return out;",
          "}", "",
          "}  // namespace sf::proto", ""]
    return "\n".join(o)


def cpp_message(m, p):
    o = [f"// {m.name}: {m.comment.replace('{foot}', '<foot>')}"]
    o.append(f"struct {m.name} {{")
    o.append(f'  static constexpr const char* kName = "{m.name}";')
    if m.per_foot:
        o.append("  // The DBC name of each foot's instance, in leg order.")
        o.append(f"  static constexpr std::array<const char*, kNumFeet> kFootNames = {{"
                 + ", ".join(f'"{i.name}"' for i in foot_instances(m, p)) + "};")
    if m.per_foot:
        o.append(f"  static constexpr uint32_t kType = 0x{m.type:02X};")
        o.append("  static constexpr uint32_t id(uint32_t node) { return can_id(kType, node); }")
        if len(m.instances) > len(p.feet):
            o.append("  static constexpr uint32_t kIdAll = can_id(kType, kNodeAll);")
    else:
        o.append(f"  static constexpr uint32_t kId = 0x{m.instances[0].frame_id:03X};")
    o.append(f"  static constexpr int kBytes = {m.length};")
    o.append(f"  static constexpr int kRateHz = {rate(m)};")
    o.append(f"  static constexpr int kSignals = {len(m.signals)};  // with the two E2E signals")
    o.append("  // The signal names in DBC order: the index into the value array.")
    o.append("  static constexpr std::array<const char*, kSignals> kSignalNames = {"
             + ", ".join(f'"{s.name}"' for s in m.signals) + "};")
    fields = [(i, s) for i, s in enumerate(m.signals) if not s.e2e]
    for i, s in fields:
        if s.is_scaled:
            k = f"k{camel(snake(s.name))}"
            o.append(f"  static constexpr double {k}Scale = {c_double(s.scale)}, {k}Min = {c_double(s.minimum)}, "
                     f"{k}Max = {c_double(s.maximum)};")
    for i, s in fields:
        unit = f"  // {s.unit}" if s.unit else ""
        o.append(f"  {cpp_type(s, p)} {member(s)}{{}};{unit}")
    o.append("")
    o.append("  // From the physical values of sf_frame_decode() (DBC order).")
    o.append(f"  static {m.name} from_values(const double* v) {{")
    o.append(f"    {m.name} m;")
    for i, s in fields:
        t = cpp_type(s, p)
        if t == "double":
            o.append(f"    m.{member(s)} = v[{i}];")
        elif t == "bool":
            o.append(f"    m.{member(s)} = v[{i}] != 0.0;")
        elif s.choices:
            o.append(f"    m.{member(s)} = static_cast<{t}>(static_cast<int>(v[{i}]));")
        else:
            o.append(f"    m.{member(s)} = detail::to_uint<{t}>(v[{i}]);")
    o += ["    return m;", "  }"]
    o.append("  // To the physical values of sf_frame_encode() (DBC order; E2E slots left alone).")
    o.append("  void to_values(double* v) const {")
    for i, s in fields:
        t = cpp_type(s, p)
        if t == "double":
            o.append(f"    v[{i}] = {member(s)};")
        elif t == "bool":
            o.append(f"    v[{i}] = {member(s)} ? 1.0 : 0.0;")
        else:
            o.append(f"    v[{i}] = static_cast<double>({member(s)});")
    o += ["  }", "};", ""]
    return o


# ------------------------------------------------------------------------------- Python
def py_type(sig):
    if sig.choices:
        return camel(sig.choices)
    return "float" if (sig.is_float or sig.is_scaled) else "bool" if sig.bits == 1 else "int"


def py_module(p):
    o = [f'"""{HEADER}', "",
         "The protocol's constants for Python: message types, nodes, the ID layout, choices as",
         "IntEnums, scales; one typed message per type (a dataclass) over cantools' signal dicts.", '"""',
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
          "        return out"]
    for m in p.messages:
        o += ["", "", "@dataclasses.dataclass", f"class {m.name}(Message):",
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
    o += ["", "", "MESSAGES = (" + " ".join(f"{m.name}," for m in p.messages) + ")", "",
          "# CAN ID -> (DBC message name, message type, node) of every message of the protocol.",
          "BY_ID = {"]
    for inst, m in sorted(((i, m) for m in p.messages for i in m.instances), key=lambda im: im[0].frame_id):
        o.append(f"    0x{inst.frame_id:03X}: ({inst.name!r}, {m.name}, {inst.node}),")
    o += ["}", ""]
    return "\n".join(o)
