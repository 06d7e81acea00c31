"""Shared fixtures: the command line to compare with, and short cases (the repository's own
cases/, the tests run from the repository's root)."""
import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.environ.get("DROPLAB_BIN", os.path.join(ROOT, "build", "app", "droplab"))
WETTING = os.path.join(ROOT, "cases", "wetting.toml")
# 146 steps of the paper's wetting case; outputs every 5 us.
SHORT = {"time.end": 2e-5}


def command_line(*args):
    """Runs the droplab program; its exit code, stdout and stderr."""
    r = subprocess.run([BIN, *args], capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def read(path):
    with open(path, "rb") as f:
        return f.read()


@pytest.fixture
def short_case():
    import droplab
    return droplab.load_case(WETTING, set=SHORT)
