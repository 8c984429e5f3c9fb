# The Python module's tests (docs/python.md). Run by ctest (tests/CMakeLists.txt,
# test "python") with PYTHONPATH at the build's package, or by hand:
#   PYTHONPATH=build/python python3 -m pytest tests/python
import os
import pathlib
import subprocess

import pytest

import triflock

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "scenarios"
INVALID = ROOT / "tests" / "data" / "invalid"


def cli(*args, check=True):
    """The command line of the same build (triflock.BINARY)."""
    return subprocess.run([triflock.BINARY, *map(str, args)], capture_output=True, text=True, check=check)


@pytest.fixture
def free_space():
    return triflock.load(SCENARIOS / "free-space.yaml")


@pytest.fixture
def paper():
    return triflock.load(SCENARIOS / "paper-five-uavs.yaml")
