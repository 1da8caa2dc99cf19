"""C constants of the protocol description (message types, nodes, the ID layout, IDs, lengths,
rates, names of each type, its per-foot DBC instances and its signals, choices as enums, scales
and limits), and the naming and number helpers the C++ (gen_cpp) and Python (gen_python)
bindings share."""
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
