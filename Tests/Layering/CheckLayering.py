#!/usr/bin/python3
"""Fails when a layer includes upwards, naming each offending file:line.

The layers, lowest first: Source/ (the library), Plugin/ (built against the installed headers
only), Tests/ (everything). The mini-engine in Tests/MiniEngine stands for an engine: it uses the
plugin and the public API, never the library's internals.

Usage: CheckLayering.py ROOT   (ROOT: the repository, or a tree of the same shape)
"""

import functools
import pathlib
import re
import sys

SOURCE_SUFFIXES = {".h", ".hpp", ".cpp", ".cc", ".inl"}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
# The library's internal folders (under Source/) and the shader interface header: present in the
# build tree only, never installed.
INTERNAL = re.compile(r"^(Core|RHI|Reference)/|(^|/)HBAOShared\.h$")


def includes(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if m:
                yield number, m.group(1), m.group(2)


def sources(folder):
    if not folder.is_dir():
        return []
    return sorted(p for p in folder.rglob("*") if p.suffix in SOURCE_SUFFIXES and p.is_file())


@functools.cache
def upper_layer_files(root):
    """Every file name of Plugin/ and Tests/, by its path relative to each folder above it: what
    a quoted include in Source/ would name if it reached up through an include path."""
    names = set()
    for top in ("Plugin", "Tests"):
        for path in sources(root / top):
            parts = path.relative_to(root / top).parts
            for i in range(len(parts)):
                names.add("/".join(parts[i:]))
    return names


def source_file(root, path, target):
    folders = (path.parent, root / "Source", root / "Source" / "Public", root / "Shaders")
    return any((folder / target).is_file() for folder in folders)


def check_source(root, path, number, delimiter, target):
    if target.startswith("hbao_plugin/") or re.search(r"(^|/)(Plugin|Tests)/", target):
        return "the library includes the plugin or the tests"
    if delimiter == '"' and not source_file(root, path, target):
        if not (path.parent / target).resolve().is_relative_to((root / "Source").resolve()):
            return "the library includes a file outside Source/"
        if target in upper_layer_files(root):
            return "the library includes a header of the plugin or the tests"
    return None


def check_plugin(root, path, number, delimiter, target):
    if INTERNAL.search(target):
        return "the plugin includes a library internal (it gets the installed headers only)"
    if delimiter == '"':
        local = (path.parent / target).resolve()
        if not local.is_file() or not local.is_relative_to((root / "Plugin").resolve()):
            return "the plugin's quoted includes are its own files; the library's are <hbao/...>"
    return None


def check_mini_engine(root, path, number, delimiter, target):
    if INTERNAL.search(target):
        return "the mini-engine includes a library internal (it uses the plugin and the public API)"
    if delimiter == '"' and (path.parent / target).resolve().is_relative_to(
            (root / "Source").resolve()):
        return "the mini-engine includes a file of Source/ by path"
    return None


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    root = pathlib.Path(sys.argv[1]).resolve()
    rules = [("Source", check_source), ("Plugin", check_plugin),
             ("Tests/MiniEngine", check_mini_engine)]
    problems = []
    scanned = 0
    for folder, rule in rules:
        for path in sources(root / folder):
            scanned += 1
            for number, delimiter, target in includes(path):
                why = rule(root, path, number, delimiter, target)
                if why:
                    shown = f"{delimiter}{target}{'>' if delimiter == '<' else chr(34)}"
                    problems.append(f"{path.relative_to(root)}:{number}: #include {shown}: {why}")
    if scanned == 0:
        print(f"no sources under {root}: wrong root?", file=sys.stderr)
        return 2
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} include(s) go up a layer")
        return 1
    print(f"{scanned} files, no include goes up a layer")
    return 0


if __name__ == "__main__":
    sys.exit(main())
