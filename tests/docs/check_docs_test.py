#!/usr/bin/python3
"""The docs checker on small made-up repositories: one whose every reference holds (exit 0), one with
one broken reference of each kind (exit 1, each named with its file and line); and its --self-contained
check on a git repository whose tracked files name paths outside it."""
import pathlib
import subprocess
import sys
import tempfile

CHECKER = pathlib.Path(__file__).with_name("check_docs.py")


def make_repo(root, readme, page):
    (root / "docs").mkdir()
    (root / "sim").mkdir()
    (root / "sim" / "forces.h").write_text("")
    (root / "Makefile").write_text("BUILD ?= build\nreport: build\n\t@true\ntest sweep: build\n\t@true\n")
    (root / "README.md").write_text(readme)
    (root / "docs" / "model.md").write_text(page)


def check(readme, page):
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        make_repo(root, readme, page)
        done = subprocess.run([sys.executable, str(CHECKER), str(root)], capture_output=True, text=True)
        return done.returncode, done.stdout


GOOD_README = """# polywall

```sh
make report   # the report
make test
```

See [the model](docs/model.md), [its pressure](docs/model.md#mps-pressure-between-robots) and `make sweep`;
the inputs are in `sim/forces.h`; the run writes `out/<name>/` and `sim/<anything>.h` is a pattern.
Links out are not checked: [Debian](https://www.debian.org/).
"""
GOOD_PAGE = """# The model

[Back](../README.md#polywall), [below](#mps-pressure-between-robots).

## MPS pressure between robots
"""


# The names the self-contained check refuses, in two halves so that this file does not hold them.
SHARED, OLD_MODEL = ".." + "/shared", "MODEL" + ".md"


def check_self_contained(files, untracked):
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        for name, data in {**files, **untracked}.items():
            (root / name).parent.mkdir(parents=True, exist_ok=True)
            (root / name).write_bytes(data)
        subprocess.run(["git", "init", "-q"], cwd=root, check=True)
        subprocess.run(["git", "add", "--", *files], cwd=root, check=True)
        done = subprocess.run([sys.executable, str(CHECKER), "--self-contained", str(root)], capture_output=True,
                              text=True)
        return done.returncode, done.stdout


def self_contained_cases():
    clean = {
        "README.md": b"# polywall\n\nThe model is [docs/model.md](docs/model.md).\n",
        "docs/model.md": b"# The model\n\nshared by every method; see model.md.\n",
        "sim/forces.h": b"// docs/model.md, \"One step\"\n",
    }
    code, out = check_self_contained(clean, {})
    assert code == 0, out
    assert "0 references outside the repository" in out, out

    bad = dict(clean)
    bad["docs/safety.md"] = f"# Safety\n\nAs in `{SHARED}/{OLD_MODEL}`.\n".encode()
    bad["sim/forces.h"] = f"// The step\n// ({OLD_MODEL}, \"One step\")\n".encode()
    bad["scenarios/a.json"] = f'{{"description": "see {SHARED}/notes"}}\n'.encode()
    bad["docs/images/a.png"] = b"\x89PNG\0\0" + OLD_MODEL.encode()  # binary: not read
    untracked = {"notes.txt": OLD_MODEL.encode()}  # not tracked: not read
    code, out = check_self_contained(bad, untracked)
    assert code == 1, out
    expected = [
        f"docs/safety.md:3: names {SHARED}, outside the repository (the model is docs/model.md)",
        f"docs/safety.md:3: names {OLD_MODEL}, outside the repository (the model is docs/model.md)",
        f"sim/forces.h:2: names {OLD_MODEL}, outside the repository (the model is docs/model.md)",
        f"scenarios/a.json:1: names {SHARED}, outside the repository (the model is docs/model.md)",
    ]
    for line in expected:
        assert line in out.splitlines(), f"missing {line!r} in:\n{out}"
    assert "4 references outside the repository" in out, out


def main():
    code, out = check(GOOD_README, GOOD_PAGE)
    assert code == 0, out
    assert "0 broken references" in out, out

    bad_readme = GOOD_README + "\n[gone](docs/gone.md) and `make reprot`\n"
    bad_page = GOOD_PAGE + "\n[nowhere](#no-such-heading), `sim/moved.h`\n\n```sh\nmake bench\n```\n"
    code, out = check(bad_readme, bad_page)
    assert code == 1, out
    expected = [
        "README.md:12: link docs/gone.md: docs/gone.md does not exist",
        "README.md:12: `make reprot`: no such target in the Makefile",
        "docs/model.md:7: link #no-such-heading: docs/model.md has no heading #no-such-heading",
        "docs/model.md:7: `sim/moved.h`: sim/moved.h does not exist",
        "docs/model.md:10: `make bench`: no such target in the Makefile",
    ]
    for line in expected:
        assert line in out.splitlines(), f"missing {line!r} in:\n{out}"
    assert "5 broken references" in out, out
    self_contained_cases()
    print("ok")


if __name__ == "__main__":
    main()
