#!/usr/bin/python3
"""Finds integer/float confusion in DXBC disassembly (vkd3d-compiler -x dxbc-tpf -b d3d-asm).

Usage: check_dxbc_types.py ASM...   exit 1 and one line per site when any is found.

vkd3d-compiler 2.1 silently merges two conversions of one value to different types into the
first one (fixup_hlsl.py, rewrite 3). In the DXBC that shows as a value of one type consumed by an
instruction of the other: a float add reading vThreadID's integer bits, an itof result used as a
buffer index. fixup_hlsl.py avoids the merges it knows of; this check is what tells when a shader
or compiler change brings one back, and the build fails on any site it reports.

It walks each shader in order and keeps, for every component of every temp register, whether its
last writer produced an integer (I) or a float (F); loads, constant buffer reads, literals and
bitwise operations give "unknown", which is never reported. It then reports float arithmetic
reading an I, and integer arithmetic or an address operand reading an F. Control flow is ignored,
so a report is a place to read, not a proof; the project's shaders give none.
"""

import re
import sys

FLOAT_OPERANDS = set(
    "add mul mad div sqrt rsq exp log frc min max lt ge eq ne round_ne round_ni round_pi round_z "
    "dp2 dp3 dp4 ftoi ftou sincos deriv_rtx deriv_rty f32tof16".split()
)
INTEGER_OPERANDS = set(
    "iadd imul umul ishl ishr ushr ilt ige ieq ine ult uge imin imax umin umax udiv ineg itof utof "
    "imad umad bfi ubfe ibfe countbits firstbit_hi firstbit_lo firstbit_shi f16tof32".split()
)
FLOAT_RESULT = set(
    "add mul mad div sqrt rsq exp log frc min max round_ne round_ni round_pi round_z dp2 dp3 dp4 "
    "itof utof sincos deriv_rtx deriv_rty ld sample sample_l sample_b sample_d sample_c "
    "sample_c_lz ld2dms f16tof32".split()
)
INTEGER_RESULT = set(
    "iadd imul umul ishl ishr ushr imin imax umin umax udiv ineg ftoi ftou imad umad bfi ubfe ibfe "
    "countbits firstbit_hi firstbit_lo firstbit_shi f32tof16".split()
)
INTEGER_INPUTS = ("vThreadID", "vThreadGroupID", "vThreadIDInGroup", "vThreadIDInGroupFlattened")
# The source operands (counted after the destinations) that are integer addresses.
ADDRESS_SOURCES = {
    "ld": [0], "ld2dms": [0], "ld_structured": [0, 1], "ld_raw": [0], "store_structured": [0, 1],
    "store_uav_typed": [0], "store_raw": [0], "imm_atomic_umin": [1], "imm_atomic_umax": [1],
    "imm_atomic_imin": [1], "imm_atomic_imax": [1], "imm_atomic_iadd": [1], "atomic_umin": [0],
    "atomic_umax": [0], "atomic_iadd": [0], "atomic_imin": [0], "atomic_imax": [0],
}
NO_DESTINATION = {
    "store_structured", "store_uav_typed", "store_raw", "atomic_umin", "atomic_umax", "atomic_iadd",
    "atomic_imin", "atomic_imax", "atomic_and", "atomic_or", "atomic_xor", "case", "switch",
    "sync_g_t", "sync_g", "sync_uglobal_g_t",
}
TWO_DESTINATIONS = {"imul", "umul", "udiv", "swapc"}
SAMPLE_OPS = ("sample", "sample_l", "sample_b", "sample_c", "sample_c_lz")


def split_operands(text):
    operands, depth, current = [], 0, ""
    for c in text:
        if c in "[(":
            depth += 1
        elif c in "])":
            depth -= 1
        if c == "," and depth == 0:
            operands.append(current.strip())
            current = ""
        else:
            current += c
    if current.strip():
        operands.append(current.strip())
    return operands


def register_and_components(operand):
    """('r3', 'xy') for 'r3.xy' or '-|r3.xy|', and the operands of any [] index separately."""
    indices = re.findall(r"\[([^\]]*)\]", operand)
    base = re.sub(r"\[[^\]]*\]", "", operand).strip("-| ")
    m = re.match(r"^(\w+)(?:\.([xyzw]+))?$", base)
    return ((m.group(1), m.group(2) or "xyzw") if m else (base, "")), indices


def destination_count(op):
    if op in NO_DESTINATION or op.startswith(("if_", "breakc", "discard", "continuec", "retc")):
        return 0
    return 2 if op in TWO_DESTINATIONS else 1


def check(path):
    kinds, sites = {}, []
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    for number, line in enumerate(lines, 1):
        s = line.strip()
        m = re.match(r"^(\w+)(_sat)?\s+(.*)$", s)
        if not m or s.startswith(("dcl_", "cs_")):
            continue
        op, operands = m.group(1), split_operands(m.group(3))
        count = destination_count(op)
        destinations, sources = operands[:count], operands[count:]
        mask = ""
        for d in destinations:
            (register, components), _ = register_and_components(d)
            if register != "null":
                mask = components
                break

        def kinds_read(source):
            (register, swizzle), indices = register_and_components(source)
            for index in indices:  # relative addressing: an integer
                (index_register, index_components), _ = register_and_components(index.split("+")[0].strip())
                for c in index_components[:1]:
                    if kinds.get((index_register, c)) == "F":
                        sites.append(f"{path}:{number}: {s}    <- index {index_register}.{c} holds a float")
            if len(swizzle) == 1:
                components = [swizzle]
            elif op in ("dp2", "dp3", "dp4"):
                components = list(swizzle[: int(op[2])])
            elif mask and len(swizzle) == 4:
                components = [swizzle["xyzw".index(c)] for c in mask]
            else:
                components = list(swizzle)
            if register in INTEGER_INPUTS:
                found = ["I"] * len(components)
            elif re.match(r"^r\d+$", register):
                found = [kinds.get((register, c), "?") for c in components]
            else:
                found = ["?"] * len(components)
            return register, components, found

        source_kinds = []
        for i, source in enumerate(sources):
            register, components, found = kinds_read(source)
            source_kinds.append(found)
            expected = None
            if op in ADDRESS_SOURCES and i in ADDRESS_SOURCES[op]:
                expected = "I"
            elif op in FLOAT_OPERANDS:
                expected = "F"
            elif op in INTEGER_OPERANDS:
                expected = "I"
            if op in SAMPLE_OPS:
                expected = "F" if i in (0, 3) else None  # coordinates and LOD, not the resources
            elif op in ("ld", "ld_structured", "ld_raw") and i > 0 and expected != "I":
                expected = None  # the resource operands
            read = f"{register}.{''.join(components)}"
            if expected == "F" and "I" in found:
                sites.append(f"{path}:{number}: {s}    <- float operation reads integer {read}")
            if expected == "I" and "F" in found:
                sites.append(f"{path}:{number}: {s}    <- integer operation or address reads float {read}")
        for d in destinations:
            (register, components), _ = register_and_components(d)
            if not re.match(r"^r\d+$", register):
                continue
            for j, c in enumerate(components):
                if op in FLOAT_RESULT:
                    kind = "F"
                elif op in INTEGER_RESULT:
                    kind = "I"
                elif op == "mov" and source_kinds:
                    moved = source_kinds[0]
                    kind = moved[j] if j < len(moved) else (moved[0] if moved else "?")
                elif op == "movc" and len(source_kinds) == 3:
                    a = source_kinds[1][j] if j < len(source_kinds[1]) else "?"
                    b = source_kinds[2][j] if j < len(source_kinds[2]) else "?"
                    kind = a if a == b else "?"
                else:
                    kind = "?"
                kinds[(register, c)] = kind
    return sites


def main():
    total = 0
    for path in sys.argv[1:]:
        for site in check(path):
            print(site)
            total += 1
    print(f"{total} type-confusion site(s) in {len(sys.argv) - 1} shader(s)")
    return 1 if total else 0


if __name__ == "__main__":
    sys.exit(main())
