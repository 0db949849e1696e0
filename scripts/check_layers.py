#!/usr/bin/python3
"""No #include in src/ points up a layer.

    scripts/check_layers.py [SRC]        (SRC: the source tree, default the src/ next to scripts/)

polydem is a stack of layers, one directory of src/ each (LAYERS below, lowest first). A file
in src/X/ may include "Y/..." only when Y is X or a layer below X: physics is tested without
decks, the fluid layer without a Simulation. The build links each layer only with the layers
below it, but linking does not catch an include of a header that defines everything inline
(a struct, a constexpr, an inline function): this script does. Run by ctest as include_layers.

Every .cpp and .hpp under SRC is scanned; subdirectories belong to the layer they are in
(src/script/commands/ is script). An include is resolved as the compiler does for quotes: next
to the including file first, then from SRC; one that is in neither place is taken by its first
directory when that names a layer, and otherwise is not a polydem header (not counted). A file
outside every layer (directly in SRC, or in a directory LAYERS does not name) is an error too,
so that a new directory is given its place in the list.

Prints one line per offending include,
    src/FILE:LINE: LAYER includes LAYER2/...: a lower layer must not include a higher one
then a one-line summary; exits 1 when anything was reported, 0 otherwise (2: bad usage).
Standard library only.
"""
import os
import re
import sys

# The layers, lowest first (the same order as the top-level CMakeLists.txt and
# src/CMakeLists.txt).
LAYERS = ["util", "core", "physics", "boundary", "fluid", "sim", "analysis", "io", "script", "app"]

RANK = {name: rank for rank, name in enumerate(LAYERS)}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
EXTENSIONS = (".cpp", ".hpp")


def layer_of(relative):
    """The layer of a path relative to SRC (its first directory), or None."""
    parts = relative.replace(os.sep, "/").split("/")
    return parts[0] if len(parts) > 1 and parts[0] in RANK else None


def included_layer(src, including_dir, delimiter, target):
    """The layer of the file an include names, or None when it is not a polydem header."""
    if delimiter == '"':
        beside = os.path.normpath(os.path.join(including_dir, target))
        if os.path.isfile(beside):
            return layer_of(os.path.relpath(beside, src))
    if os.path.isfile(os.path.join(src, target)):
        return layer_of(os.path.normpath(target))
    if delimiter == '"':
        return layer_of(os.path.normpath(target))  # e.g. a generated header of a layer
    return None


def source_files(src):
    """Every .cpp and .hpp under src, sorted, as paths relative to it."""
    found = []
    for folder, dirs, files in os.walk(src):
        dirs.sort()
        for name in sorted(files):
            if name.endswith(EXTENSIONS):
                found.append(os.path.relpath(os.path.join(folder, name), src))
    return found


def check(src):
    """(problems, includes checked, files scanned) of the tree at src."""
    label = os.path.basename(os.path.normpath(src)) or "src"
    problems = []
    checked = 0
    files = source_files(src)
    for relative in files:
        shown = f"{label}/{relative.replace(os.sep, '/')}"
        layer = layer_of(relative)
        if layer is None:
            problems.append(f"{shown}: not in a layer: put it in one of the directories "
                            f"{', '.join(LAYERS)} (or add its layer to LAYERS in "
                            f"scripts/check_layers.py)")
            continue
        path = os.path.join(src, relative)
        with open(path, encoding="utf-8", errors="replace") as f:
            for number, line in enumerate(f, start=1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                delimiter, target = match.groups()
                target_layer = included_layer(src, os.path.dirname(path), delimiter, target)
                if target_layer is None:
                    continue
                checked += 1
                if RANK[target_layer] > RANK[layer]:
                    problems.append(f"{shown}:{number}: {layer} includes {target}: "
                                    "a lower layer must not include a higher one")
    return problems, checked, len(files)


def main(argv):
    if len(argv) > 2 or (len(argv) == 2 and argv[1] in ("-h", "--help")):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 2
    here = os.path.dirname(os.path.abspath(__file__))
    src = argv[1] if len(argv) == 2 else os.path.join(os.path.dirname(here), "src")
    if not os.path.isdir(src):
        print(f"check_layers: {src} is not a directory", file=sys.stderr)
        return 2
    problems, checked, files = check(src)
    for problem in problems:
        print(problem)
    upward = sum(1 for p in problems if "a lower layer must not include" in p)
    print(f"check_layers: {upward} of {checked} includes in {files} files point up a layer "
          f"({' -> '.join(LAYERS)})")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
