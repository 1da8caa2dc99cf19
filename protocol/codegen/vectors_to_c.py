#!/usr/bin/env python3
"""Turns protocol/vectors/vectors.json into a C header of static arrays for the cmocka
vector test (build-time output, never committed)."""
import json
import sys


def main(src, dst):
    doc = json.load(open(src))
    lines = ["/* Generated from vectors.json by protocol/codegen/vectors_to_c.py. Do not edit. */",
             "#include <stddef.h>", "#include <stdint.h>",
             "typedef struct { const char *signal; double value; } vec_value_t;",
             "typedef struct { uint32_t id; uint8_t len; uint8_t data[64]; const char *expect;",
             "                 size_t value_count; const vec_value_t *values; } vec_frame_t;",
             "typedef struct { const char *name; size_t frame_count; const vec_frame_t *frames; } vec_case_t;"]
    case_rows = []
    for ci, case in enumerate(doc["cases"]):
        frame_rows = []
        for fi, fr in enumerate(case["frames"]):
            data = bytes.fromhex(fr["data"])
            vals = fr.get("values", {})
            vname = f"v{ci}_{fi}"
            if vals:
                items = ", ".join(f'{{"{k}", {float(v)!r}}}' for k, v in vals.items())
                lines.append(f"static const vec_value_t {vname}[] = {{{items}}};")
            byte_list = ", ".join(f"0x{b:02x}" for b in data) or "0"
            frame_rows.append(f'{{0x{fr["id"]:03X}u, {len(data)}u, {{{byte_list}}}, "{fr["expect"]}", '
                              f'{len(vals)}u, {vname if vals else "NULL"}}}')
        lines.append(f"static const vec_frame_t f{ci}[] = {{" + ", ".join(frame_rows) + "};")
        case_rows.append(f'{{"{case["name"]}", {len(case["frames"])}u, f{ci}}}')
    lines.append("static const vec_case_t vec_cases[] = {\n  " + ",\n  ".join(case_rows) + "\n};")
    lines.append(f"#define VEC_CASE_COUNT {len(case_rows)}u")
    open(dst, "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
