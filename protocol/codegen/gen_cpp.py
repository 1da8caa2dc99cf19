"""The protocol for C++ (sf::proto, header only): sf/protocol/base.hpp (constants, enums), one
header per message type (sf/protocol/<type>.hpp: the typed struct over the DBC-order value
array of sf_frame_decode() / sf_frame_encode()) and the umbrella sf/protocol.hpp (all of them,
the Messages tuple and the compile-time signal lookups)."""
from gen_consts import HEADER, c_double, camel, foot_instances, member, rate, snake

INCLUDE = "protocol/cpp/include"
MESSAGE_DIR = "sf/protocol"  # under INCLUDE


def message_header(m):
    """The include path of a message type's header: sf/protocol/foot_state.hpp."""
    return f"{MESSAGE_DIR}/{snake(m.name)}.hpp"


def cpp_type(sig, p):
    if sig.choices:
        return camel(sig.choices)
    if sig.is_float or sig.is_scaled:
        return "double"
    if sig.bits == 1:
        return "bool"
    return "uint64_t" if sig.bits > 32 else "uint32_t" if sig.bits > 16 else "uint16_t" if sig.bits > 8 else "uint8_t"


def preamble(comment, std_headers, own_headers):
    """A header's first lines, up to and into namespace sf::proto."""
    o = [f"// {HEADER}"] + [f"// {line}" for line in comment] + ["#pragma once", ""]
    if std_headers:
        o += [f"#include <{h}>" for h in std_headers] + [""]
    o += [f'#include "{h}"' for h in own_headers] + ["", "namespace sf::proto {", ""]
    return o


def base_header(p):
    o = preamble(["The protocol's constants for C++: the ID layout, nodes, leg order, physical constants,",
                  "message types and choices. The typed messages are sf/protocol/<type>.hpp; include them",
                  "all with sf/protocol.hpp."], ["array", "cstdint", "limits"], ["sf/can_frame.hpp"])
    o += [f"inline constexpr uint32_t kNodeBits = {p.node_bits};",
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
    o += ["}  // namespace sf::proto", ""]
    return "\n".join(o)


def message_file(m, p):
    o = preamble([], [], [f"{MESSAGE_DIR}/base.hpp"])
    o += cpp_message(m, p)
    o += ["}  // namespace sf::proto", ""]
    return "\n".join(o)


def umbrella_header(p):
    o = preamble(["The protocol for C++ (host, bench): constants, enums, and one typed message per type.",
                  "A message converts to and from the DBC-order value array of sf_frame_decode() and",
                  "sf_frame_encode() (sf/frame.h), which do the E2E, range and rounding work."],
                 ["array", "cstddef", "tuple"], [f"{MESSAGE_DIR}/base.hpp"] + [message_header(m) for m in p.messages])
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


def headers(p):
    """Every C++ file: {path from the repository root: text}."""
    out = {f"{INCLUDE}/sf/protocol.hpp": umbrella_header(p), f"{INCLUDE}/{MESSAGE_DIR}/base.hpp": base_header(p)}
    for m in p.messages:
        out[f"{INCLUDE}/{message_header(m)}"] = message_file(m, p)
    return out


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
