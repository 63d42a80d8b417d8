#!/usr/bin/python3
"""Rewrites spirv-cross's HLSL (SM 5.0/5.1) of the project's compute shaders so that the HLSL
compiler the build uses, Debian testing's vkd3d-compiler 2.1 (ThirdParty/setup-hlsl-compiler.sh),
compiles it, and compiles it correctly.

Usage: fixup_hlsl.py IN.hlsl OUT.hlsl

Every rewrite matches the exact text spirv-cross 2021.01 (Debian 12) writes; any use it cannot
rewrite stops the build with the file and the pattern, never passes through. fxc and D3DCompile
need none of this, but accept the result: the rewrites change spelling, not meaning.

1. `globallycoherent` is dropped. spirv-cross writes it for GLSL `coherent` (the output image,
   HBAOOutput.glsl) and vkd3d-compiler 2.1 rejects the modifier (E5030). Each invocation reads and
   writes only its own texel of that image, so no coherence across groups is needed.
2. The tile buffer, a storage buffer of uint that spirv-cross always writes as
   [RW]ByteAddressBuffer addressed in bytes (`E * 4 + 0`), becomes [RW]StructuredBuffer<uint>
   indexed by element: vkd3d-compiler 2.1 has neither .Load nor the .Interlocked* methods on
   RWByteAddressBuffer (E5005), and atomics on a structured buffer's element compile.
3. Every one-operand numeric conversion T(E) (T float, int or uint, 1 to 4 components) becomes a
   call of an overloaded helper that converts a reinterpretation of E. vkd3d-compiler 2.1 merges
   two conversions of one value to different types into the first one, silently: in CoarseAO,
   float(slice) after the array index hbao.sliceJitter[slice] (whose int->uint conversion the
   compiler adds itself) compiled to no conversion at all, and the slice layer's integer bits were
   sampled as a float. A conversion of a reinterpretation (asint(asuint(E))) is a distinct value and
   is not merged; between int and uint the helper only reinterprets. The helper is chosen by
   overload resolution on E's type, which the text does not show. `static const` lines (the
   specialisation constants' expressions) must stay constant expressions and are left alone.

The other silent miscompile the D3D12 spike found, a wrong result from spirv-cross's uninitialised
`||` temporary inside CoarseAO's unrolled loop (clamp-to-border with foreground or background AO),
is avoided by spirv-cross's --force-zero-initialized-variables (Shaders/D3D/CMakeLists.txt), not
here.
Neither miscompile gives a message: check_dxbc_types.py looks for the first in the DXBC, and only
the D3D12 test's comparison with the reference sees the second.
"""

import re
import sys


class FixupError(Exception):
    pass


def split_call_arguments(text, start):
    """Splits the arguments of a call whose '(' ends just before text[start].

    Returns (arguments, index just after the closing ')')."""
    depth, arguments, current, i = 0, [], [], start
    while i < len(text):
        c = text[i]
        if c in "([":
            depth += 1
        elif c in ")]":
            if depth == 0:
                arguments.append("".join(current).strip())
                return arguments, i + 1
            depth -= 1
        elif c == "," and depth == 0:
            arguments.append("".join(current).strip())
            current = []
            i += 1
            continue
        current.append(c)
        i += 1
    raise FixupError("unbalanced parentheses")


# 1. globallycoherent


def drop_globally_coherent(text):
    return re.sub(r"\bgloballycoherent\s+", "", text)


# 2. byte-address buffers of uint -> structured buffers of uint

BYTE_ADDRESS_BUFFER = re.compile(r"^(RW)?ByteAddressBuffer (\w+)( : register\([^)]*\))?;$", re.M)


def element_index(address, buffer):
    m = re.fullmatch(r"(.*) \* 4 \+ 0", address, re.S)
    if not m:
        raise FixupError(f"{buffer}: address '{address}' is not 'E * 4 + 0' (not an array of uint?)")
    return m.group(1)


def structured_tile_buffers(text):
    for rw, name, _ in BYTE_ADDRESS_BUFFER.findall(text):
        kind = "RWStructuredBuffer<uint>" if rw else "StructuredBuffer<uint>"
        text = re.sub(rf"^(RW)?ByteAddressBuffer {name}\b", f"{kind} {name}", text, flags=re.M)
        method_call = re.compile(rf"\b{name}\.(\w+)\(")
        position = 0
        while True:
            m = method_call.search(text, position)
            if not m:
                break
            method = m.group(1)
            arguments, end = split_call_arguments(text, m.end())
            index = element_index(arguments[0], name)
            if method == "Load" and len(arguments) == 1:
                replacement = f"{name}[{index}]"
            elif method == "Store" and len(arguments) == 2:
                replacement = f"{name}[{index}] = {arguments[1]}"
            elif method.startswith("Interlocked") and 2 <= len(arguments) <= 4:
                replacement = f"{method}({name}[{index}], {', '.join(arguments[1:])})"
            else:
                raise FixupError(f"{name}.{method} with {len(arguments)} argument(s) is not handled")
            text = text[: m.start()] + replacement + text[end:]
            position = m.start() + len(replacement)
        if re.search(rf"\b{name}\s*\.", text):
            raise FixupError(f"{name}: a use is left that was not rewritten")
    return text


# 3. conversions through a reinterpretation

CONVERSION = re.compile(r"(?<![\w.])(float|int|uint)([234]?)\(")
LITERAL = re.compile(r"[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?[uUfF]?")


def conversion_helpers():
    lines = [
        "// fixup_hlsl.py: each conversion takes a reinterpretation of its operand, which",
        "// vkd3d-compiler 2.1 does not merge with another conversion of the same value.",
    ]
    for n in ("", "2", "3", "4"):
        components = int(n or 1)
        for source in ("int", "uint", "float", "bool"):
            for target in ("float", "int", "uint"):
                t = target + n
                if source == target:
                    body = "v"
                elif source == "bool":
                    one, zero = {"float": ("1.0f", "0.0f"), "int": ("1", "0"), "uint": ("1u", "0u")}[target]
                    if n:
                        body = f"v ? {t}({', '.join([one] * components)}) : {t}({', '.join([zero] * components)})"
                    else:
                        body = f"v ? {one} : {zero}"
                elif {source, target} == {"int", "uint"}:
                    body = f"as{target}(v)"
                elif target == "float":
                    other = "uint" if source == "int" else "int"
                    body = f"{t}(as{source}(as{other}(v)))"
                else:
                    body = f"{t}(asfloat(as{target}(v)))"
                lines.append(f"{t} spvCvt_{t}({source}{n} v) {{ return {body}; }}")
    return "\n".join(lines) + "\n\n"


def conversions_through_reinterpretation(text):
    lines, rewritten = [], 0
    for line in text.split("\n"):
        if line.lstrip().startswith("static const"):
            lines.append(line)
            continue
        position = 0
        while True:
            m = CONVERSION.search(line, position)
            if not m:
                break
            arguments, _ = split_call_arguments(line, m.end())
            if len(arguments) != 1 or LITERAL.fullmatch(arguments[0]):
                position = m.end()  # a constructor, or a literal: nothing to merge
                continue
            helper = f"spvCvt_{m.group(1)}{m.group(2)}("
            line = line[: m.start()] + helper + line[m.end() :]
            position = m.start() + len(helper)
            rewritten += 1
        lines.append(line)
    return (conversion_helpers() if rewritten else "") + "\n".join(lines)


def fix(text):
    return conversions_through_reinterpretation(structured_tile_buffers(drop_globally_coherent(text)))


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: fixup_hlsl.py IN.hlsl OUT.hlsl")
    with open(sys.argv[1], encoding="utf-8") as f:
        text = f.read()
    try:
        fixed = fix(text)
    except FixupError as e:
        sys.exit(f"fixup_hlsl.py: {sys.argv[1]}: {e}")
    with open(sys.argv[2], "w", encoding="utf-8") as f:
        f.write(fixed)


if __name__ == "__main__":
    main()
