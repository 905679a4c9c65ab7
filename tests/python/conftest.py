"""Shared helpers of the Python module's tests (run by ctest, tests/python/CMakeLists.txt,
with PYTHONPATH at build/python and the paths below in the environment)."""
import os
import subprocess

import numpy as np
import pytest

import planbench

BINARY = os.environ.get("PLANBENCH_BINARY", "")
SHARED = os.environ.get("PLANBENCH_SHARED_DIR", "")
SOURCE = os.environ.get("PLANBENCH_SOURCE_DIR", "")


def cli(*args):
    """Runs the planbench CLI; returns the completed process (text)."""
    assert BINARY, "PLANBENCH_BINARY is not set (run through ctest)"
    return subprocess.run([BINARY, *args], capture_output=True, text=True, timeout=600)


def follow_descent(obs):
    """A scripted drive policy: steer toward the geodesic field's descent direction (the
    observation's heading error, entries 3 and 4), forward when roughly facing it."""
    sin_e, cos_e = float(obs[3]), float(obs[4])
    turn = np.clip(1.5 * sin_e, -1.0, 1.0)
    forward = 0.8 * max(cos_e, 0.0)
    return np.array([forward - 0.5 * turn, forward + 0.5 * turn], dtype=np.float32)


@pytest.fixture(scope="session")
def p1():
    return planbench.load_scene("P1")
