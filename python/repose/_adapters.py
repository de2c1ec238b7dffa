"""Small helpers shared by the calibration-framework adapters (repose.grainlearning, repose.acces).

Private: the adapters' public functions are the interface; these only keep the rules they
share (what a short parameter name means, which seeds replicate a run) in one place.
"""

from __future__ import annotations

import os
from typing import Any

import repose

# Coefficients of a material pair. A bare one of these names stands for the scenario's varied
# pair (the pile material against the base), the pair `repose sweep --mu-s/--mu-r` and
# `repose calibrate` vary; any other name is taken as a full scenario key.
PAIR_COEFFICIENTS = ("mu_s", "mu_r", "restitution")


def as_scenario(scenario: Any) -> Any:
    """A repose.Scenario from a Scenario (copied), a preset name or a TOML file's path."""
    if isinstance(scenario, (str, os.PathLike)):
        text = os.fspath(scenario)
        # A preset name has no path separator and no .toml suffix; anything else is a file,
        # so that a misspelt file name is reported as a missing file, not as an unknown preset.
        if text.endswith(".toml") or os.sep in text or os.path.isfile(text):
            return repose.Scenario.from_toml(text)
        return repose.Scenario.preset(text)
    if not hasattr(scenario, "copy") or not hasattr(scenario, "set"):
        raise TypeError(
            "expected a repose.Scenario, a preset name or a .toml path, "
            f"got {type(scenario).__name__}"
        )
    # A copy, so that later changes to the caller's scenario do not change what is run.
    return scenario.copy()


def parameter_key(scenario: Any, name: str) -> str:
    """The scenario key a calibration parameter name stands for."""
    if "." in name:
        return name
    if name in PAIR_COEFFICIENTS:
        return f"{scenario.varied_pair}.{name}"
    return name


def replicate_seeds(scenario: Any, seeds: int) -> list[int]:
    """The seeds of `seeds` replicates: the scenario's own onwards, as `repose run --replicates`."""
    if isinstance(seeds, bool) or not isinstance(seeds, int) or seeds < 1:
        raise ValueError(f"seeds must be a whole number of replicates, at least 1 (got {seeds!r})")
    first = int(scenario.seed)
    return [first + k for k in range(seeds)]


def is_failure(result: Any) -> bool:
    """Whether a slot of repose.run_many's answer holds the exception of a failed run."""
    return isinstance(result, BaseException)
