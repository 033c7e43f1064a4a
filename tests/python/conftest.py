"""Shared fixtures of the Python module's tests. CTest sets POLYWALL_EXE (the command-line binary, to
compare against) and PYTHONPATH (the built module); tests/CMakeLists.txt says how."""

import os
import pathlib
import sys

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(SOURCE / "tests" / "common"))
from polywall_cli import run_polywall  # noqa: E402 (after the path it comes from)

SMALL = SOURCE / "tests" / "app" / "small.json"  # 36 robots past a diamond, 200 steps


@pytest.fixture(scope="session")
def exe():
    return os.environ["POLYWALL_EXE"]


@pytest.fixture(scope="session")
def small_path():
    return str(SMALL)


def small_file(folder, name, values):
    """The small scenario with `values` set (Scenario.with_values), written to folder/name as a file
    `polywall run` can read too; returns its path."""
    import polywall  # the built module, on PYTHONPATH

    path = folder / name
    path.write_text(polywall.load_scenario(str(SMALL)).with_values(values).text)
    return path


def cli_message(stderr, command):
    """The message of a failed command, without the 'polywall COMMAND: ' prefix main adds."""
    prefix = f"polywall {command}: "
    line = stderr.strip().splitlines()[-1]
    assert line.startswith(prefix), stderr
    return line[len(prefix):]
