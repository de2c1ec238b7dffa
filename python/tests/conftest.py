"""Shared pieces of the Python module's tests: the command line to compare against and the
small pile every test runs (the one the command-line tests use: 150 pellets, fixed phases)."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

import repose

# The small pile of tests/cli/replicates.sh: seconds per run on one thread.
SMALL = {
    "sample.count": 150,
    "container.inner_diameter": 0.06,
    "container.height": 0.15,
    "protocol.rest_detection": False,
    "protocol.settle_time": 0.2,
    "protocol.lift_distance": 0.08,
    "protocol.final_time": 0.25,
    "output.vtk": False,
}


def small_scenario(name: str = "P-Steel", **extra) -> repose.Scenario:
    sc = repose.Scenario.preset(name)
    for k, v in {**SMALL, **extra}.items():
        sc.set(k, v)
    return sc


def set_args(**extra) -> list[str]:
    """The same overrides as `repose --set` arguments, spelled as the module spells them."""
    args = []
    for k, v in {**SMALL, **extra}.items():
        text = ("true" if v else "false") if isinstance(v, bool) else str(v)
        args += ["--set", f"{k}={text}"]
    return args


@pytest.fixture(scope="session")
def cli() -> str:
    """The `repose` executable of the same build (ctest sets REPOSE_CLI)."""
    path = os.environ.get("REPOSE_CLI") or shutil.which("repose")
    if not path:
        pytest.fail("REPOSE_CLI is not set: run these tests through ctest or set it to build/repose")
    return path


@pytest.fixture()
def workdir(tmp_path: Path, monkeypatch) -> Path:
    monkeypatch.chdir(tmp_path)
    return tmp_path
