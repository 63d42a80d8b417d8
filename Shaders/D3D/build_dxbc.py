#!/usr/bin/python3
"""Compiles one module variant's HLSL (fixup_hlsl.py's output) to DXBC for every prebuilt switch
set of PrebuiltSwitches.txt, checks each DXBC with check_dxbc_types.py, and writes them as C++
byte arrays with their table entries (DXBCShaders.h) to one include file.

Usage: build_dxbc.py --switches HBAOSwitches.h --list PrebuiltSwitches.txt --module NAME
                     --variant NAME --hlsl IN.hlsl --compiler BIN_DIR --profile cs_5_0
                     --work DIR --output OUT.inc [--check-reads]

A specialised switch reaches the HLSL as the define SPIRV_CROSS_CONSTANT_ID_<id>: spirv-cross
writes each specialisation constant as `#ifndef SPIRV_CROSS_CONSTANT_ID_<id>` with the GLSL
default, so the compiler folds the value in and drops what it switches off, as a Vulkan driver
does with the specialised SPIR-V. Sets that give the same values to the switches the module reads
are compiled once. With --check-reads, the module's `reads` list is checked (see the list file).
Exit 1, naming the set and the compiler's message, on any failure; no output file is left then.
"""

import argparse
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_dxbc_types  # noqa: E402

ROLE_SWITCHES = (13, 14)


class BuildError(Exception):
    pass


def read_switches(path):
    """{id: (name, is_bool, default)} from HBAO_SPECIALISED_SWITCHES."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    switches = {}
    for m in re.finditer(r"X\((\d+), (int|bool), (\w+), (\w+)\)", text):
        default = m.group(4)
        value = {"true": 1, "false": 0}.get(default)
        switches[int(m.group(1))] = (m.group(3), m.group(2) == "bool", int(default) if value is None else value)
    if not switches or sorted(switches) != list(range(len(switches))):
        raise BuildError(f"{path}: HBAO_SPECIALISED_SWITCHES not found or its ids do not count up from 0")
    return switches


def parse_assignments(words, switches, where):
    values = {}
    for word in words:
        m = re.fullmatch(r"(\d+)=(\w+)", word)
        if not m or int(m.group(1)) not in switches:
            raise BuildError(f"{where}: '{word}' is not ID=VALUE of a specialised switch")
        values[int(m.group(1))] = {"true": 1, "false": 0}.get(m.group(2), None)
        if values[int(m.group(1))] is None:
            values[int(m.group(1))] = int(m.group(2))
    return values


def read_list(path, switches):
    modules, int_values, sets = {}, {}, []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            words = line.split("#", 1)[0].split()
            where = f"{path}:{number}"
            if not words:
                continue
            if words[0] == "module" and len(words) >= 3 and words[2] == "reads":
                rest = words[3:]
                roles = [{}]
                if "roles" in rest:
                    i = rest.index("roles")
                    roles = [parse_assignments(r.split(","), switches, where) for r in rest[i + 1 :]]
                    rest = rest[:i]
                modules[words[1]] = ({int(x) for x in rest}, roles)
            elif words[0] == "values" and len(words) >= 3:
                int_values[int(words[1])] = [int(x) for x in words[2:]]
            elif words[0] == "set" and len(words) >= 2:
                sets.append((words[1], parse_assignments(words[2:], switches, where)))
            else:
                raise BuildError(f"{where}: not a module, values or set line")
    return modules, int_values, sets


class Compiler:
    def __init__(self, bin_dir, profile, work):
        self.hlsl2dxbc = os.path.join(bin_dir, "hlsl2dxbc")
        self.vkd3d = os.path.join(bin_dir, "vkd3d-compiler")
        self.profile = profile
        self.work = work
        self.count = 0
        self.seconds = 0.0
        self.compiled = {}  # the check and the sets ask for some values twice

    def compile(self, hlsl, values, switches, label):
        """The DXBC bytes of hlsl with these switch values; the type check must find nothing."""
        key = tuple(sorted(values.items()))
        if key not in self.compiled:
            self.compiled[key] = self._compile(hlsl, values, switches, label)
        return self.compiled[key]

    def _compile(self, hlsl, values, switches, label):
        out = os.path.join(self.work, f"{label}.dxbc")
        defines = []
        for i, value in sorted(values.items()):
            is_bool = switches[i][1]
            defines += ["-D", f"SPIRV_CROSS_CONSTANT_ID_{i}={('true' if value else 'false') if is_bool else value}"]
        start = time.monotonic()
        run = subprocess.run([self.hlsl2dxbc, *defines, "-T", self.profile, "-o", out, hlsl],
                             capture_output=True, text=True)
        self.seconds += time.monotonic() - start
        self.count += 1
        if run.returncode != 0:
            raise BuildError(f"{label}: hlsl2dxbc failed:\n{run.stdout}{run.stderr}")
        asm = os.path.join(self.work, f"{label}.asm")
        with open(asm, "w", encoding="utf-8") as f:
            disassembly = subprocess.run([self.vkd3d, "-x", "dxbc-tpf", "-b", "d3d-asm", out], stdout=f,
                                         stderr=subprocess.PIPE, text=True)
        if disassembly.returncode != 0:
            raise BuildError(f"{label}: the DXBC did not disassemble:\n{disassembly.stderr}")
        sites = check_dxbc_types.check(asm)
        if sites:
            raise BuildError(f"{label}: the DXBC type check found {len(sites)} site(s) of integer/float "
                             "confusion (a vkd3d-compiler conversion merge, see fixup_hlsl.py):\n"
                             + "\n".join(sites[:20]))
        with open(out, "rb") as f:
            return f.read()


def check_reads(compiler, hlsl, switches, reads, roles, int_values, variant):
    """Every switch outside `reads` and the roles, at each of its other values on top of each
    role, must leave the DXBC the same: otherwise the table's lookup would hand a pass the wrong
    code."""
    for r, role in enumerate(roles):
        base_values = {i: s[2] for i, s in switches.items()}
        base_values.update(role)
        base = compiler.compile(hlsl, base_values, switches, f"{variant}.check{r}")
        for i, (name, is_bool, default) in switches.items():
            if i in reads or i in ROLE_SWITCHES:
                continue
            for value in ([1 - default] if is_bool else [v for v in int_values.get(i, []) if v != default]):
                flipped = dict(base_values)
                flipped[i] = value
                if compiler.compile(hlsl, flipped, switches, f"{variant}.check{r}.{i}-{value}") != base:
                    raise BuildError(f"{variant}: switch {i} ({name}) = {value} changes the code, but "
                                     f"PrebuiltSwitches.txt does not list it among the module's reads")


def identifier(text):
    return re.sub(r"\W", "_", text)


def write_include(path, variant, module, hlsl, reads, entries, codes, switches, compile_count):
    mask = sum(1 << i for i in reads)
    lines = [f"// Generated by Shaders/D3D/build_dxbc.py from {os.path.basename(hlsl)}: "
             f"{len(codes)} distinct DXBC, {len(entries)} table entries. Do not edit.",
             f"// {module} reads switches {' '.join(str(i) for i in sorted(reads))}; {compile_count} compile(s)."]
    for n, code in enumerate(codes):
        body = ",".join(f"0x{b:02x}" for b in code)
        lines.append(f"alignas(4) constexpr unsigned char kDxbc_{identifier(variant)}_{n}[] = {{{body}}};")
    lines.append(f"#define HBAO_DXBC_ENTRIES_{identifier(variant)} \\")
    for set_names, values, n in entries:
        listed = ", ".join(str(values[i]) for i in sorted(switches))
        lines.append(f"    {{\"{variant}\", \"{'/'.join(set_names)}\", 0x{mask:05x}u, {{{listed}}}, "
                     f"kDxbc_{identifier(variant)}_{n}, sizeof(kDxbc_{identifier(variant)}_{n})}}, \\")
    lines.append("")
    temporary = path + ".tmp"
    with open(temporary, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(temporary, path)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    for name in ("switches", "list", "module", "variant", "hlsl", "compiler", "profile", "work", "output"):
        p.add_argument(f"--{name}", required=True)
    p.add_argument("--check-reads", action="store_true")
    args = p.parse_args()
    start = time.monotonic()
    try:
        if os.path.exists(args.output):
            os.remove(args.output)
        switches = read_switches(args.switches)
        modules, int_values, sets = read_list(args.list, switches)
        if args.module not in modules:
            raise BuildError(f"{args.list}: no 'module {args.module} reads ...' line")
        reads, roles = modules[args.module]
        os.makedirs(args.work, exist_ok=True)
        compiler = Compiler(args.compiler, args.profile, args.work)
        if args.check_reads:
            check_reads(compiler, args.hlsl, switches, reads, roles, int_values, args.variant)

        # One DXBC per distinct value of the read switches; one table entry per distinct key.
        by_key, codes, code_index, entries = {}, [], {}, []
        for set_name, assignments in sets:
            for role in roles:
                values = {i: s[2] for i, s in switches.items()}
                values.update(assignments)
                values.update(role)
                key = tuple(values[i] if i in reads else switches[i][2] for i in sorted(switches))
                if key in by_key:
                    by_key[key][0].append(set_name)
                    continue
                label = f"{args.variant}.{len(by_key)}"
                code = compiler.compile(args.hlsl, dict(zip(sorted(switches), key)), switches, label)
                if code not in code_index:
                    code_index[code] = len(codes)
                    codes.append(code)
                entry = ([set_name], dict(zip(sorted(switches), key)), code_index[code])
                by_key[key] = entry
                entries.append(entry)
        write_include(args.output, args.variant, args.module, args.hlsl, reads, entries, codes, switches,
                      compiler.count)
        print(f"build_dxbc: {args.variant}: {len(entries)} entries, {len(codes)} distinct DXBC, "
              f"{compiler.count} compile(s) in {compiler.seconds:.1f} s ({time.monotonic() - start:.1f} s in all)")
    except BuildError as e:
        sys.exit(f"build_dxbc: {e}")


if __name__ == "__main__":
    main()
