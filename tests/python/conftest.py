"""Shared fixtures of the Python module's tests (run by ctest under the label `python`, which
sets PYTHONPATH to the build tree's module, RADREG_CLI to the radreg tool and
RADREG_SCENARIOS to the shipped scenarios)."""
from __future__ import annotations

import json
import math
import os
import pathlib
import subprocess

import pytest

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent


@pytest.fixture(scope="session")
def cli() -> str:
    path = os.environ.get("RADREG_CLI", str(ROOT / "build" / "cli" / "radreg"))
    assert os.access(path, os.X_OK), f"radreg tool not found at {path} (set RADREG_CLI)"
    return path


@pytest.fixture(scope="session")
def scenarios() -> pathlib.Path:
    return pathlib.Path(os.environ.get("RADREG_SCENARIOS", str(ROOT / "scenarios")))


def run_json(cli: str, *args) -> dict:
    """The JSON document a radreg command prints (its arguments a vector, never a shell)."""
    done = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, check=False)
    assert done.returncode == 0, f"radreg {' '.join(map(str, args))}: {done.stderr}"
    return json.loads(done.stdout)


def assert_same_document(a, b, rel: float = 1e-12, path: str = "") -> None:
    """Equal documents: the same keys in the same order and the same values, numbers within
    `rel` of each other (relative; absolute below 1e-300)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and list(a) == list(b), f"{path}: keys {list(a)} vs {list(b)}"
        for k in a:
            assert_same_document(a[k], b[k], rel, f"{path}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{path}: lengths differ"
        for i, (x, y) in enumerate(zip(a, b)):
            assert_same_document(x, y, rel, f"{path}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert isinstance(a, (int, float)) and isinstance(b, (int, float)), f"{path}: {a} vs {b}"
        assert math.isclose(a, b, rel_tol=rel, abs_tol=1e-300), f"{path}: {a!r} vs {b!r}"
    else:
        assert a == b, f"{path}: {a!r} vs {b!r}"
