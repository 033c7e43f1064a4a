#!/usr/bin/python3
"""check_layers.py on a made-up tree: an include against the table and a folder the table lacks are
named, an allowed include and a test's include are not."""
import pathlib
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import check_layers  # noqa: E402

LAYOUT = "# Layout\n\n| layer | may include |\n|---|---|\n| scenario | |\n| sim | scenario |\n"
FILES = {
    "docs/layout.md": LAYOUT,
    "scenario/a.h": '#pragma once\n#include "sim/b.h"\n',       # upward: named
    "sim/b.h": '#pragma once\n#include "scenario/a.h"\n',        # allowed
    "sim/c.cpp": '#include "sim/b.h"\n#include <vector>\n',      # its own layer
    "tests/sim/t.cpp": '#include "sim/b.h"\n#include "scenario/a.h"\n',  # tests include anything
    "store/s.cpp": '#include "sim/b.h"\n',                       # a folder without a row
    "sim/d.h": '#pragma once\n#include "sim/b.h"\n',
    "sim/e.h": '#pragma once\n',
    "sim/e.cpp": '#include "sim/e.h"\n#include "sim/d.h"\n',     # d and e...
    "sim/f.cpp": '#include "sim/d.h"\n',
}
FILES["sim/d.h"] += '#include "sim/e.h"\n'                        # ...include each other

with tempfile.TemporaryDirectory() as d:
    root = pathlib.Path(d)
    for name, text in FILES.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)
    subprocess.run(["git", "init", "-q"], cwd=root, check=True)
    subprocess.run(["git", "add", "."], cwd=root, check=True)
    got = check_layers.check(root)
    want = [
        "store/: a folder of code that docs/layout.md's layer table does not name",
        "scenario/a.h:2: includes sim/, which docs/layout.md does not let scenario/ include (may include: nothing)",
        "scenario/a and sim/b include each other",
        "sim/d and sim/e include each other",
    ]
    if got != want:
        print("expected:", *want, "got:", *got, sep="\n  ")
        sys.exit(1)
print("1 passed, 0 failed")
