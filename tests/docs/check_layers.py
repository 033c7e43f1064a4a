#!/usr/bin/python3
"""Checks that the layers of the code point the way docs/layout.md says.

docs/layout.md holds a table, `| layer | may include |`, one row per top-level folder of code. Every
`#include "FOLDER/..."` in a layer's .cpp and .h files must name the layer itself or a folder its row
allows, and every top-level folder holding C++ files (tests/ and packaging/ aside) must have a row, so that
the page and the tree cannot drift apart. Inside a layer, no two modules (a header and its .cpp) include
each other: such a pair is one module split in two, or a piece both need that belongs in a third.

Usage: check_layers.py REPO_ROOT. Prints one line per include outside its layer's row (file:line: what)
and exits 1 if any.
"""
import pathlib
import re
import subprocess
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([A-Za-z_]+)/')
ROW = re.compile(r"^\|\s*([a-z_]+)\s*\|\s*([a-z_, ]*)\|\s*$")
NOT_LAYERS = {"tests", "packaging"}  # the tests may include any layer; packaging holds no library


def allowed_table(layout):
    table = {}
    for line in layout.read_text(encoding="utf-8").splitlines():
        m = ROW.match(line)
        if m and m.group(1) != "layer":
            table[m.group(1)] = {w.strip() for w in m.group(2).split(",") if w.strip()}
    return table


def check(root):
    table = allowed_table(root / "docs" / "layout.md")
    if not table:
        return ["docs/layout.md: no `| layer | may include |` table"]
    files = subprocess.run(["git", "ls-files", "*.cpp", "*.h", "*.cpp.in"], cwd=root, check=True,
                           capture_output=True, text=True).stdout.split()
    layers = {f.split("/")[0] for f in files if "/" in f}
    errors = []
    for layer in sorted(layers - NOT_LAYERS - set(table)):
        errors.append(f"{layer}/: a folder of code that docs/layout.md's layer table does not name")
    for name in files:
        layer = name.split("/")[0]
        if layer not in table:
            continue
        for number, line in enumerate((root / name).read_text(encoding="utf-8").splitlines(), 1):
            m = INCLUDE.match(line)
            if m and m.group(1) != layer and m.group(1) in layers and m.group(1) not in table[layer]:
                errors.append(f"{name}:{number}: includes {m.group(1)}/, which docs/layout.md does not let "
                              f"{layer}/ include (may include: {', '.join(sorted(table[layer])) or 'nothing'})")
    errors += mutual_modules(root, files)
    return errors


def mutual_modules(root, files):
    """Pairs of modules (FOLDER/stem, from stem.h and stem.cpp) of which each includes the other."""
    edges = {}
    for name in files:
        module = name.rsplit(".", 1)[0].removesuffix(".cpp")
        for line in (root / name).read_text(encoding="utf-8").splitlines():
            m = re.match(r'^\s*#\s*include\s+"([^"]+)\.h"', line)
            if m and m.group(1) != module:
                edges.setdefault(module, set()).add(m.group(1))
    return [f"{a} and {b} include each other" for a in sorted(edges) for b in sorted(edges[a])
            if a < b and a in edges.get(b, set())]


if __name__ == "__main__":
    root = pathlib.Path(sys.argv[1]).resolve()
    errors = check(root)
    for e in errors:
        print(e)
    print(f"checked the layers: {len(errors)} includes outside docs/layout.md's table")
    sys.exit(1 if errors else 0)
