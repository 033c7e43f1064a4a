"""Shared fixtures of the Python module's tests. CTest sets POLYWALL_EXE (the command-line binary, to
compare against) and PYTHONPATH (the built module); tests/CMakeLists.txt says how."""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]
SMALL = SOURCE / "tests" / "app" / "small.json"  # 36 robots past a diamond, 200 steps


@pytest.fixture(scope="session")
def exe():
    return os.environ["POLYWALL_EXE"]


@pytest.fixture(scope="session")
def small_path():
    return str(SMALL)


def run_cli(exe, *args, cwd=None):
    """Runs the polywall binary; returns (exit code, stdout, stderr)."""
    p = subprocess.run([exe, *args], capture_output=True, text=True, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def cli_message(stderr, command):
    """The message of a failed command, without the 'polywall COMMAND: ' prefix main adds."""
    prefix = f"polywall {command}: "
    line = stderr.strip().splitlines()[-1]
    assert line.startswith(prefix), stderr
    return line[len(prefix):]
