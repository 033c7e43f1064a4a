#!/usr/bin/python3
"""Checks that README.md and docs/*.md point at things that exist.

- every relative link [text](path) or [text](path#anchor) names a file of the repository, and its anchor
  a heading of that file (GitHub's anchors: lower case, punctuation dropped, spaces as dashes);
- every `make X` a page shows (in a code span or a code block) names a target of the Makefile;
- every source path a page shows in a code span (`sim/forces.h`, `tests/docs/`) exists, so a moved or
  renamed file cannot leave a page pointing at nothing.

With --self-contained it checks instead that the repository holds its own model: no file that git tracks
(`git ls-files`, every file but binary ones) names the folder beside the repository that once held the
model, or the model's old file name. The model is docs/model.md; a clone has nothing beside it.

Usage: check_docs.py [--self-contained] REPO_ROOT. Prints one line per broken reference (file:line: what)
and exits 1 if any.
"""
import pathlib
import re
import subprocess
import sys

# Folders of the repository whose paths a page may name in a code span; paths under out/, build/ and the
# like are outputs, made by running polywall, and are not checked.
SOURCE_FOLDERS = ("app/", "bench/", "docs/", "examples/", "packaging/", "python/", "render/", "report/",
                  "scenario/", "scenarios/", "sim/", "store/", "sweep/", "sweeps/", "tests/", ".ci/")
# A code span holding one of these is a pattern or a placeholder, not one file.
PLACEHOLDER = re.compile(r"[<>*{}$ ]|\.\.\.|…")
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
CODE_SPAN = re.compile(r"`([^`]+)`")
MAKE = re.compile(r"(?:^|[\s;&(])make ([A-Za-z][\w-]*)")


def anchor_of(heading):
    """GitHub's anchor for a Markdown heading's text."""
    text = heading.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors_in(path):
    found = set()
    in_block = False
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("```"):
            in_block = not in_block
        elif not in_block and line.startswith("#"):
            found.add(anchor_of(line.lstrip("#")))
    return found


def make_targets(makefile):
    targets = set()
    for line in makefile.read_text(encoding="utf-8").splitlines():
        m = re.match(r"^([A-Za-z][\w-]*(?:\s+[A-Za-z][\w-]*)*)\s*:(?!=)", line)
        if m:
            targets.update(m.group(1).split())
    return targets


def check_page(root, page, targets):
    errors = []
    in_block = False
    for number, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
        where = f"{page.relative_to(root)}:{number}"
        if line.startswith("```"):
            in_block = not in_block
            continue
        if in_block:
            # A code block's commands: `make X` at the start of a line or after a shell separator.
            for target in MAKE.findall(line.split("#")[0]):
                if target not in targets:
                    errors.append(f"{where}: `make {target}`: no such target in the Makefile")
            continue
        for link in LINK.findall(line):
            if re.match(r"^[a-z]+:", link):
                continue  # https:, mailto:: not a file of the repository
            file_part, _, anchor = link.partition("#")
            target_file = (page.parent / file_part).resolve() if file_part else page
            if not target_file.exists():
                errors.append(f"{where}: link {link}: {file_part} does not exist")
            elif anchor and target_file.suffix == ".md" and anchor not in anchors_in(target_file):
                errors.append(f"{where}: link {link}: {target_file.relative_to(root)} has no heading #{anchor}")
        for span in CODE_SPAN.findall(line):
            for target in MAKE.findall(span):
                if target not in targets:
                    errors.append(f"{where}: `make {target}`: no such target in the Makefile")
            path = span.split(":")[0]
            if path.startswith(SOURCE_FOLDERS) and not PLACEHOLDER.search(path):
                if not (root / path).exists():
                    errors.append(f"{where}: `{span}`: {path} does not exist")
    return errors


# What a self-contained repository never names. Spelled in two halves, so that this file does not name them.
OUTSIDE = (".." + "/shared", "MODEL" + ".md")


def tracked_files(root):
    listed = subprocess.run(["git", "ls-files", "-z"], cwd=root, capture_output=True)
    if listed.returncode != 0:
        sys.exit(f"{root}: git ls-files failed (not a git work tree?): {listed.stderr.decode().strip()}")
    return [name for name in listed.stdout.decode("utf-8").split("\0") if name]


def check_self_contained(root):
    """file:line of every line of a tracked text file that names a path outside the repository."""
    errors = []
    for name in tracked_files(root):
        path = root / name
        if not path.is_file():
            continue  # deleted in the work tree but not yet from the index, or a submodule
        data = path.read_bytes()
        if b"\0" in data:
            continue  # binary: images, .npy files
        text = data.decode("utf-8", errors="replace")
        for number, line in enumerate(text.splitlines(), 1):
            for word in OUTSIDE:
                if word in line:
                    errors.append(f"{name}:{number}: names {word}, outside the repository (the model is docs/model.md)")
    return errors


def main():
    args = sys.argv[1:]
    if args and args[0] == "--self-contained":
        root = pathlib.Path(args[1]).resolve()
        errors = check_self_contained(root)
        for error in errors:
            print(error)
        print(f"checked the tracked files: {len(errors)} references outside the repository")
        return 1 if errors else 0
    root = pathlib.Path(args[0]).resolve()
    pages = [root / "README.md"] + sorted((root / "docs").glob("*.md"))
    targets = make_targets(root / "Makefile")
    errors = []
    for page in pages:
        errors += check_page(root, page, targets)
    for error in errors:
        print(error)
    print(f"checked {len(pages)} pages: {len(errors)} broken references")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
