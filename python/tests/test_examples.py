"""The Python examples (examples/python/*.py) run as a user runs them, on small piles.

Each example runs as a subprocess of this interpreter (sys.executable, /usr/bin/python3 under
ctest) into tmp_path, with the C++ tests' quick pile (150 pellets in a cylinder 0.08 m wide,
0.3 s of final settling, no VTK), and its printed figures and written files are checked.
The module is found through PYTHONPATH (ctest sets it to build/python); it is imported here
first, so that a missing module fails these tests instead of skipping them.
"""

from __future__ import annotations

import math
import os
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

import repose  # noqa: F401  (a missing module must fail, not skip)

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "python"

# The C++ integration tests' quick pile (tests/integration/test_calibration_run.cpp,
# tests/cli/sweep.sh, tests/cli/calibrate.sh).
SMALL = ["--count", "150", "--set", "container.inner_diameter=0.08",
         "--set", "protocol.final_time=0.3", "--set", "output.vtk=false"]

NUMBER = r"([-+]?(?:\d+\.?\d*(?:[eE][-+]?\d+)?|nan|inf))"


def run_example(name: str, *args: str, expect: int = 0, timeout: float = 300):
    """Run examples/python/<name> with this interpreter; returns the completed process."""
    env = dict(os.environ)
    # The same repose this test imported, whatever put it on sys.path.
    module_root = str(Path(repose.__file__).resolve().parents[1])
    env["PYTHONPATH"] = os.pathsep.join(
        [module_root] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    env["MPLBACKEND"] = "Agg"
    proc = subprocess.run([sys.executable, str(EXAMPLES / name), *args], env=env,
                          capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == expect, (
        f"{name} {' '.join(args)}: exit {proc.returncode}, expected {expect}\n"
        f"--- stdout\n{proc.stdout}\n--- stderr\n{proc.stderr}")
    return proc


def number_after(label: str, text: str) -> float:
    m = re.search(re.escape(label) + r"\s*" + NUMBER, text)
    assert m, f"no number after {label!r} in:\n{text}"
    return float(m.group(1))


def is_png(path: Path) -> bool:
    return path.is_file() and path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("name", ["run_preset.py", "sweep_table.py", "calibrate.py"])
def test_each_example_says_what_it_shows(name):
    text = (EXAMPLES / name).read_text(encoding="utf-8")
    assert text.startswith('"""'), f"{name} has no module docstring"
    out = run_example(name, "--help").stdout
    assert "--count" in out and "--set" in out and "--out" in out


def test_run_preset_prints_the_angle_and_plots_the_profile(tmp_path):
    out = tmp_path / "figure"
    proc = run_example("run_preset.py", *SMALL, "--threads", "1", "--keep-run", "--out", str(out))
    text = proc.stdout
    angle = number_after("angle of repose:", text)
    sem = number_after("deg +-", text)
    assert math.isfinite(angle) and 0 < angle < 90, text
    assert math.isfinite(sem) and sem >= 0, text
    four = number_after("mean of +x, -x, +y, -y:", text)
    assert math.isfinite(four) and 0 < four < 90, text
    for direction in ("+x", "-x", "+y", "-y"):
        assert re.search(rf"^\s+{re.escape(direction)}: ", text, re.M), text
    assert "Gaussian bell of the silhouettes: a = " in text
    assert re.search(r"positions \(\d+, 3\) float64, 150 sample grains", text), text
    assert is_png(out / "profile-P-Steel.png")
    # --keep-run: the folder `repose run --out` writes.
    for f in ("result.json", "final.csv", "profile.csv"):
        assert (out / "run" / f).is_file(), f
    assert f"run folder: {out / 'run'}" in text


def test_run_preset_refuses_a_bad_key_with_the_cli_message(tmp_path):
    proc = run_example("run_preset.py", "--set", "sample.count=-1", "--out", str(tmp_path),
                       expect=2)
    assert "sample.count" in proc.stderr
    assert not any(tmp_path.iterdir()), "a refused run wrote something"


def test_sweep_table_saves_the_pivot_of_the_mean_angle(tmp_path):
    folder = tmp_path / "sweep"
    proc = run_example("sweep_table.py", "--mu-s", "0.2:0.5:0.3", "--mu-r", "0.1:0.4:0.3",
                       "--replicates", "1", "--jobs", "2", *SMALL, "--out", str(folder))
    assert "4 jobs, 0 already done, 4 run, 0 failed" in proc.stdout, proc.stdout
    for f in ("sweep.json", "sweep.csv", "sweep-mean.csv", "mean-angle-pivot.csv"):
        assert (folder / f).is_file(), f
    pivot = pd.read_csv(folder / "mean-angle-pivot.csv", index_col=0)
    assert pivot.shape == (2, 2)
    assert pivot.index.name == "mu_s"
    assert list(pivot.index) == pytest.approx([0.2, 0.5])
    assert [float(c) for c in pivot.columns] == pytest.approx([0.1, 0.4])
    values = pivot.to_numpy().ravel()
    assert all(math.isfinite(v) and 0 < v < 90 for v in values), pivot
    # The pivot holds sweep-mean.csv's means, mu_s down and mu_r across.
    means = pd.read_csv(folder / "sweep-mean.csv")
    for _, row in means.iterrows():
        s, r = row["pairs.pellet-steel.mu_s"], row["pairs.pellet-steel.mu_r"]
        i = [k for k, v in enumerate(pivot.index) if math.isclose(v, s)][0]
        j = [k for k, c in enumerate(pivot.columns) if math.isclose(float(c), r)][0]
        assert pivot.iloc[i, j] == pytest.approx(row["mean"])
    assert "mean angle of repose (deg), mu_s down, mu_r across:" in proc.stdout

    # --steps: the same two ranges with two values each; the same folder resumes, runs nothing.
    again = run_example("sweep_table.py", "--mu-s", "0.2:0.5:0.1", "--mu-r", "0.1:0.4:0.1",
                        "--steps", "2", "--replicates", "1", "--jobs", "2", *SMALL,
                        "--out", str(folder), "--csv", str(tmp_path / "again.csv"))
    assert "4 jobs, 4 already done, 0 run, 0 failed" in again.stdout, again.stdout
    pd.testing.assert_frame_equal(pd.read_csv(tmp_path / "again.csv", index_col=0), pivot)


def test_calibrate_prints_the_chosen_pair_and_its_verification(tmp_path):
    folder = tmp_path / "cal"
    proc = run_example("calibrate.py", *SMALL, "--target", "15", "--budget", "13",
                       "--replicates", "2", "--jobs", "2", "--out", str(folder))
    text = proc.stdout
    assert (folder / "calibration.json").is_file()
    mu_s = number_after("pairs.pellet-steel.mu_s =", text)
    mu_r = number_after("pairs.pellet-steel.mu_r =", text)
    assert 0.1 <= mu_s <= 0.6 and 0.05 <= mu_r <= 0.55, text
    assert mu_s > mu_r, "the choice breaks the study's rule a"
    mean = number_after("verification: mean", text)
    m = re.search(r"95 % interval \[" + NUMBER + r", " + NUMBER + r"\] over (\d+) runs", text)
    assert m, text
    low, high, n = float(m.group(1)), float(m.group(2)), int(m.group(3))
    assert math.isfinite(mean) and 0 < mean < 90, text
    assert low <= mean <= high and n == 2, text
    assert re.search(r"\((\d+) simulations\)", text) and \
        int(re.search(r"\((\d+) simulations\)", text).group(1)) <= 13, text
