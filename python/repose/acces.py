"""ACCES adapter: writes the simulation script ACCES optimises to calibrate one group's friction.

ACCES (the `coexist` package, ``coexist.Access``) does not call a function: it takes a whole
Python script that runs one simulation, finds between a line ``#### ACCESS PARAMETERS START``
and a line ``#### ACCESS PARAMETERS END`` the code that builds a table named ``parameters``
with ``coexist.create_parameters``, and reads the variable ``error`` the script sets by its
end. ``coexist.Access(script).learn(num_solutions=..., target_sigma=..., random_seed=...)``
then runs CMA-ES: each epoch it writes ``num_solutions`` copies of the table with new
``value`` entries, runs the script once for each in a Python process of its own (with the
block replaced by loading that copy, and ``access_id`` set to the run's index), and minimises
the ``error`` values they leave, one number each (a list of numbers is combined into one, by
default their product). A script that raises leaves no error: ACCES counts it as crashed and
gives it NaN. It may also set ``extra``, any picklable object that ACCES keeps beside the run.

`write_script` writes such a script for a repose pile: the block declares the varied pair's
``mu_s`` and ``mu_r`` (``scenario.varied_pair``, the pile material against the base, as
``repose calibrate``), the rest runs the pile with them and sets ``error`` to the squared
standardised miss ((angle - target) / target_sd)**2, zero at the lab's angle. CMA-ES ranks
its runs by their error, so squaring or scaling changes nothing in the search: the form is for
the reader of ACCES's tables. ``examples/python/acces_simulation.py`` is one, for P-Steel.

The interface followed is coexist 0.3.2's (tag v0.3.2 of June 2023; the main branch of March
2026 differs only in a plot): the marker lines are found by the pattern
``#+\\s*ACCES{1,2}\\s+PARAMETERS\\s+(START|END)`` at the start of a line, the block (START
line to before END) must be self-contained, since ACCES runs it alone to read the table, and
must assign ``parameters`` at its top level; the table needs at least two rows and the
columns ``value``, ``min``, ``max`` and ``sigma`` (``create_parameters`` sets ``value`` to
the middle of the range and ``sigma`` to 40 % of it unless given).
"""

from __future__ import annotations

import json
import math
import os
import re
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import repose
from repose._adapters import as_scenario, replicate_seeds

if TYPE_CHECKING:
    import pandas as pd

PARAMETERS_START = "#### ACCESS PARAMETERS START"
PARAMETERS_END = "#### ACCESS PARAMETERS END"


def create_parameters(
    variables: Sequence[str] = (),
    minimums: Sequence[float] = (),
    maximums: Sequence[float] = (),
    values: Sequence[float] | None = None,
    sigma: Sequence[float] | None = None,
    **columns: Sequence[Any],
) -> pd.DataFrame:
    """A stand-in for ``coexist.create_parameters``, so that a script runs without coexist.

    The same table: one row per variable (the index), columns ``value`` (the middle of the
    range unless given), ``min``, ``max``, ``sigma`` (40 % of the range unless given) and any
    further columns given by keyword.
    """
    # Imported here: only this stand-in needs them, not the script writer.
    import numpy as np
    import pandas as pd

    count = len(variables)
    if not (len(minimums) == len(maximums) == count) or \
            (values is not None and len(values) != count) or \
            (sigma is not None and len(sigma) != count):
        raise ValueError("variables, minimums, maximums and (when given) values and sigma "
                         "must have the same length")
    lows = np.array(minimums, dtype=float)
    highs = np.array(maximums, dtype=float)
    if (lows >= highs).any():
        raise ValueError("every maximum must be larger than its minimum")
    start = (lows + highs) / 2 if values is None else np.array(values, dtype=float)
    spread = 0.4 * (highs - lows) if sigma is None else np.array(sigma, dtype=float)
    return pd.DataFrame(
        {"value": start, "min": lows, "max": highs, "sigma": spread, **columns},
        index=list(variables),
    )


def script_text(
    group_or_scenario: Any,
    target: float,
    target_sd: float | None = None,
    mu_s: tuple[float, float] = (0.1, 0.6),
    mu_r: tuple[float, float] = (0.05, 0.55),
    seeds: int = 1,
    jobs: int = 1,
    start: tuple[float, float] | None = None,
    script_name: str = "acces_simulation.py",
) -> str:
    """The text of an ACCES simulation script calibrating one group's varied pair.

    group_or_scenario: a group's preset name ("P-Steel"), a TOML file's path or a
        repose.Scenario; a file or a Scenario is written into the script whole (as
        result.json's "scenario"), so that the script does not change when the file does.
    target: the lab's angle of repose, degrees.
    target_sd: its standard deviation, degrees (for the study's groups, the relative
        deviation of docs/study.md times the angle); without it error is in degrees squared.
    mu_s, mu_r: the ranges ACCES searches, (min, max) each.
    seeds: replicates per (mu_s, mu_r), seeds scenario.seed onwards, the same for every run;
        the error is that of their mean angle.
    jobs: threads of the one run, or runs at once for the replicates, per ACCES run (ACCES
        already runs num_solutions scripts at once).
    start: the starting (mu_s, mu_r); the middle of the ranges by default.
    script_name: the file name the docstring tells ACCES to read.
    """
    label, scenario, scenario_code = _scenario_source(group_or_scenario)
    target = _finite("target", target)
    if target_sd is not None:
        target_sd = _finite("target_sd", target_sd)
        if target_sd <= 0:
            raise ValueError(f"target_sd must be positive (got {target_sd})")
    pair = scenario.varied_pair
    bounds = {"mu_s": _range("mu_s", mu_s), "mu_r": _range("mu_r", mu_r)}
    for name, (low, high) in bounds.items():
        # The same checks as --set: an end outside the key's allowed range is refused now,
        # not in every one of ACCES's runs.
        for value in (low, high):
            scenario.copy().set(f"{pair}.{name}", value)
    replicate_seeds(scenario, seeds)
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise ValueError(f"jobs must be a whole number, at least 1 (got {jobs!r})")
    values_line = ""
    if start is not None:
        if len(start) != 2:
            raise ValueError(f"start must be (mu_s, mu_r), got {start!r}")
        begin = [_finite("start", v) for v in start]
        for (name, (low, high)), v in zip(bounds.items(), begin):
            if not low <= v <= high:
                raise ValueError(f"start {name} = {v} lies outside its range [{low}, {high}]")
        values_line = f"    values=[{begin[0]!r}, {begin[1]!r}],\n"

    call = [repr(group_or_scenario) if isinstance(group_or_scenario, str) else "scenario",
            repr(target)]
    for name, value, default in (("target_sd", target_sd, None), ("mu_s", tuple(mu_s), (0.1, 0.6)),
                                 ("mu_r", tuple(mu_r), (0.05, 0.55)), ("seeds", seeds, 1),
                                 ("jobs", jobs, 1), ("start", start, None)):
        if value != default:
            call.append(f"{name}={value!r}")

    replacements = {
        "@LABEL@": label,
        "@TARGET@": repr(target),
        "@CALL@": ", ".join(call),
        "@SCRIPT@": script_name,
        "@START@": PARAMETERS_START,
        "@END@": PARAMETERS_END,
        "@MU_S_MIN@": repr(bounds["mu_s"][0]),
        "@MU_R_MIN@": repr(bounds["mu_r"][0]),
        "@MU_S_MAX@": repr(bounds["mu_s"][1]),
        "@MU_R_MAX@": repr(bounds["mu_r"][1]),
        "@VALUES@": values_line,
        "@TARGET_SD_LINE@": (
            f"TARGET_SD = {target_sd!r}  # the lab's standard deviation, degrees"
            if target_sd is not None else
            "TARGET_SD = 1.0  # no standard deviation given: error is in degrees squared"),
        "@SEEDS@": repr(seeds),
        "@JOBS@": repr(jobs),
        "@SCENARIO@": scenario_code,
        # json reads a scenario written into the script whole; a preset needs none.
        "@IMPORTS@": "import json\n" if "json.loads" in scenario_code else "",
    }
    # One pass over the template, so that no inserted text (a scenario's JSON, a name) is
    # itself searched for placeholders.
    return re.sub(r"@[A-Z_]+@", lambda m: replacements[m.group(0)], _TEMPLATE)


def write_script(
    path: str | os.PathLike[str],
    group_or_scenario: Any,
    target: float,
    target_sd: float | None = None,
    mu_s: tuple[float, float] = (0.1, 0.6),
    mu_r: tuple[float, float] = (0.05, 0.55),
    seeds: int = 1,
    jobs: int = 1,
    start: tuple[float, float] | None = None,
) -> Path:
    """Write `script_text`'s script to `path` (see there for the arguments); returns the path."""
    path = Path(path)
    text = script_text(group_or_scenario, target, target_sd=target_sd, mu_s=mu_s, mu_r=mu_r,
                       seeds=seeds, jobs=jobs, start=start, script_name=path.name)
    path.write_text(text, encoding="utf-8")
    return path


def _scenario_source(group_or_scenario: Any) -> tuple[str, Any, str]:
    """(label, the scenario, the script's code that builds it)."""
    if isinstance(group_or_scenario, str) and group_or_scenario in repose.presets():
        scenario = repose.Scenario.preset(group_or_scenario)
        return (group_or_scenario, scenario,
                f"scenario = repose.Scenario.preset({group_or_scenario!r})")
    scenario = as_scenario(group_or_scenario)
    # JSON in a raw string: what result.json holds, read back to the same numbers; JSON text
    # cannot hold three double quotes in a row, so the string cannot end early.
    text = json.dumps(scenario.to_dict(), indent=4)
    code = ('scenario = repose.Scenario.from_dict(json.loads(r"""\n' + text + '\n"""))')
    return scenario.name, scenario, code


def _finite(name: str, value: Any) -> float:
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"{name} must be a finite number (got {value!r})")
    return number


def _range(name: str, bounds: Sequence[float]) -> tuple[float, float]:
    if len(bounds) != 2:
        raise ValueError(f"{name} must be (min, max), got {bounds!r}")
    low, high = _finite(name, bounds[0]), _finite(name, bounds[1])
    if not low < high:
        raise ValueError(f"{name}: the minimum {low} must be below the maximum {high}")
    return low, high


_TEMPLATE = '''"""ACCES simulation script: @LABEL@ against its lab angle of repose, @TARGET@ degrees.

Written by repose.acces.write_script(path, @CALL@).

ACCES finds the varied pair's (mu_s, mu_r) that minimises the `error` this script sets:

    import coexist
    coexist.Access("@SCRIPT@").learn(num_solutions=8, target_sigma=0.1, random_seed=42)

runs it once per pair it tries, each in a Python process of its own (so PYTHONPATH must reach
repose, e.g. PYTHONPATH=build/python). Run directly, it evaluates the starting pair once; then
coexist need not be installed.
"""

@START@
try:
    import coexist
except ImportError:  # outside ACCES without coexist: repose's stand-in builds the same table
    from repose import acces as coexist

parameters = coexist.create_parameters(
    variables=["mu_s", "mu_r"],
    minimums=[@MU_S_MIN@, @MU_R_MIN@],
    maximums=[@MU_S_MAX@, @MU_R_MAX@],
@VALUES@)

access_id = 0  # ACCES sets it to each run's index
@END@

@IMPORTS@import math

import repose

TARGET = @TARGET@  # the lab's angle of repose, degrees
@TARGET_SD_LINE@
SEEDS = @SEEDS@  # replicates per pair, seeds scenario.seed onwards: the same piles for every pair
JOBS = @JOBS@  # threads of the one run, or replicates at once

@SCENARIO@
pair = scenario.varied_pair  # the pile material against the base
mu_s = float(parameters.at["mu_s", "value"])
mu_r = float(parameters.at["mu_r", "value"])
scenario.set(pair + ".mu_s", mu_s).set(pair + ".mu_r", mu_r)

if SEEDS == 1:
    results = [repose.run(scenario, threads=JOBS)]  # a failed run raises
else:
    results = repose.run_many(
        [scenario.copy().set("seed", scenario.seed + k) for k in range(SEEDS)], jobs=JOBS)
failures = [str(r) for r in results if isinstance(r, BaseException)]
angles = [r.angle.mean for r in results if not isinstance(r, BaseException)]
angles = [a for a in angles if math.isfinite(a)]
if not angles:
    # Raising leaves no error: ACCES records this run as crashed, with NaN.
    raise repose.SimulationError("no angle measured: " + ("; ".join(failures) or "not finite"))

angle = sum(angles) / len(angles)
# CMA-ES minimises one number: the squared standardised miss, zero at the lab's angle.
error = ((angle - TARGET) / TARGET_SD) ** 2
extra = {"mu_s": mu_s, "mu_r": mu_r, "angle": angle, "angles": angles, "failures": failures}
print(f"run {access_id}: {pair}.mu_s = {mu_s:.4f}, {pair}.mu_r = {mu_r:.4f}: "
      f"angle {angle:.2f} deg over {len(angles)} run(s), error {error:.4g}")
'''
