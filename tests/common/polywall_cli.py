"""Running the polywall binary from the Python tests and scripts: the one helper they share (the C++
tests have run_polywall in tests/common/process.h). A script puts this folder on sys.path first."""

import subprocess


def run_polywall(exe, *args, cwd=None, env=None):
    """Runs the binary `exe` with `args` (no shell between: any text is one argument); returns
    (exit code, stdout, stderr)."""
    p = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True, cwd=cwd, env=env)
    return p.returncode, p.stdout, p.stderr
