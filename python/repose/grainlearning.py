"""GrainLearning adapter: a ready simulator callback that runs repose piles for a table of samples.

GrainLearning calibrates by iterative Bayesian filtering: each iteration it draws a table of
parameter samples and calls the user's ``callback(calib)``, which must run the model for every
sample and hand the results back with ``calib.system.set_sim_data(array)``. This module writes
that callback for the lifting-cylinder test::

    import numpy as np
    from grainlearning import BayesianCalibration
    import repose, repose.grainlearning

    calibration = BayesianCalibration.from_dict({
        "num_iter": 4,
        "callback": repose.grainlearning.pile_callback("P-Steel", seeds=2),
        "system": {
            "param_names": ["mu_s", "mu_r"],       # or full keys: "pairs.pellet-steel.mu_s"
            "param_min": [0.1, 0.05],
            "param_max": [0.6, 0.55],
            "num_samples": 12,
            "obs_names": ["angle"],
            "obs_data": [17.68],                   # the lab angle, degrees
            "ctrl_name": "lift_speed",
            "ctrl_data": [0.4],                    # one lab condition: one step
        },
        "inference": {"Bayes_filter": {"ess_target": 0.3},
                      "sampling": {"max_num_components": 2}},
    })
    calibration.run()

The interface followed is GrainLearning 2.0.x's (read at tag v2.0.4 of March 2025 and at the
main branch of January 2026, version 2.0.5; the parts used here are the same in both):

- ``BayesianCalibration.run_one_iteration`` sets ``system.param_data`` (an ndarray of shape
  (samples, parameters), the columns in the order of ``system.param_names``) and
  ``system.num_samples``, clears ``system.sim_data`` and calls ``callback(calib)``; when the
  callback has set ``sim_data`` nothing is read from disk.
- ``system.set_sim_data(data)`` stores ``np.array(data)``, which must have the shape
  (samples, observables, steps): ``system.num_obs`` and ``system.num_steps`` come from
  ``obs_data`` (made two-dimensional, (observables, steps)), and ``ctrl_data`` holds the
  control value of each step.
- With ``"system_type": IODynamicSystem`` the calibration also creates
  ``system.sim_data_sub_dir`` before the callback; with ``"sim_data_file_ext": ".txt"`` the
  callback then also writes each sample's ``<sim_name>_Iter<i>_Sample<j>_sim.txt`` and
  ``_param.txt`` there, as ``IODynamicSystem.load_sim_data`` reads them, so that
  GrainLearning's ``load_all`` and ``load_and_run_one_iteration`` can reread the iteration.

GrainLearning's likelihood (a multivariate normal per step) is NaN for every sample as soon as
one simulated value is NaN, so a failed run, which gives NaN by default, spoils its iteration;
``failed_value`` replaces it with a number instead (one far from the lab's angle, e.g. 90°,
gives that sample a likelihood of nearly zero).
"""

from __future__ import annotations

import math
import os
import warnings
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

import repose
from repose._adapters import as_scenario, is_failure, parameter_key, replicate_seeds

Observable = str | Callable[[Any], float]


def _image_angle(result: Any) -> float:
    # result.json's "image" holds {"error": ...} instead of an angle when the silhouettes failed.
    angle = (result.image or {}).get("angle") or {}
    value = angle.get("mean")
    return math.nan if value is None else float(value)


# What a named observable reads from one run's RunResult.
OBSERVABLES: dict[str, Callable[[Any], float]] = {
    "angle": lambda r: float(r.angle.mean),  # the headline angle of repose, degrees
    "four_mean": lambda r: float(r.angle.four_mean),  # mean over +x, -x, +y, -y, degrees
    "image_angle": _image_angle,  # the silhouettes' angle, degrees
    "bell_a": lambda r: float(r.bell_a),  # the silhouettes' bell height, mm
    "bell_c": lambda r: float(r.bell_c),  # the silhouettes' bell width, mm
}


def pile_callback(
    scenario: Any,
    keys: Mapping[str, str] | Sequence[str] | None = None,
    jobs: int = 0,
    seeds: int = 1,
    observables: Sequence[Observable] = ("angle",),
    ctrl_key: str | None = None,
    failed_value: float = math.nan,
    progress: Callable[[Any], Any] | None = None,
) -> Callable[[Any], None]:
    """A GrainLearning simulator callback that runs `scenario` for every sample of a table.

    scenario: a repose.Scenario, a preset name ("P-Steel") or a TOML file's path; copied now.
    keys: the scenario key of each parameter, as a mapping from GrainLearning's param_names
        or as a list in column order; a name not mapped is used as it is, a bare "mu_s",
        "mu_r" or "restitution" standing for the scenario's varied pair
        (``scenario.varied_pair``, e.g. "pairs.pellet-steel").
    jobs: runs at once (0: one per core), passed to repose.run_many.
    seeds: replicates per sample, with seeds scenario.seed onwards; a sample's observables
        are the means over its replicates that ran. Every sample uses the same seeds, so
        the differences between samples are not blurred by different random piles.
    observables: what fills the observable axis, in the order of GrainLearning's obs_data:
        names of OBSERVABLES ("angle", "four_mean", "image_angle", "bell_a", "bell_c") or
        functions of a RunResult returning a number.
    ctrl_key: the scenario key that ``ctrl_data`` sets at each step, e.g.
        "protocol.lift_speed" for angles measured at several lifting speeds; needed when the
        calibration has more than one step, and then every sample runs at every step.
    failed_value: what a sample whose runs all failed gets (NaN by default); each failed run
        is reported by a RuntimeWarning.
    progress: passed to repose.run_many.

    The callback evaluates the whole table (samples x steps x seeds runs) with one call of
    repose.run_many and calls ``calib.system.set_sim_data`` with a float64 array of shape
    (num_samples, len(observables), num_steps).
    """
    base = as_scenario(scenario)
    seed_list = replicate_seeds(base, seeds)
    readers = [_observable(o) for o in observables]
    names_of_observables = [o if isinstance(o, str) else getattr(o, "__name__", "observable")
                            for o in observables]
    if not readers:
        raise ValueError("observables: give at least one")
    if isinstance(keys, str):
        raise TypeError("keys: give a mapping or a list of keys, not one string")

    def callback(calib: Any) -> None:
        system = calib.system
        params = np.asarray(system.param_data, dtype=float)
        if params.ndim != 2:
            raise ValueError(
                "calib.system.param_data must be a (samples, parameters) table, "
                f"got shape {params.shape}"
            )
        num_samples, num_params = params.shape
        declared = getattr(system, "num_samples", None)
        if declared is not None and int(declared) != num_samples:
            raise ValueError(
                f"calib.system.num_samples is {declared} but param_data has {num_samples} rows"
            )
        num_obs = getattr(system, "num_obs", None)
        if num_obs is not None and int(num_obs) != len(readers):
            raise ValueError(
                f"the calibration has {num_obs} observables (rows of obs_data) but the callback "
                f"computes {len(readers)}: {names_of_observables}; pass observables= to match"
            )
        names = _parameter_names(system, num_params)
        scenario_keys = _scenario_keys(base, names, keys, num_params)
        controls = _controls(system, ctrl_key)

        # One flat table, sample-major, then step, then seed, so that slot
        # ((i * steps) + j) * seeds + k is sample i at step j with seed k.
        runs = []
        for i, row in enumerate(params):
            sample = base.copy()
            for key, value in zip(scenario_keys, row):
                try:
                    sample.set(key, float(value))
                except ValueError as e:  # repose.InputError: unknown key or value out of range
                    e.add_note(f"in GrainLearning sample {i}: {key} = {float(value)!r}")
                    raise
            for control in controls:
                at_step = sample if control is None else sample.copy().set(ctrl_key, control)
                if len(seed_list) == 1:
                    runs.append(at_step.copy())
                else:
                    runs.extend(at_step.copy().set("seed", s) for s in seed_list)

        results = repose.run_many(runs, jobs=jobs, progress=progress)
        if len(results) != len(runs):
            raise RuntimeError(
                f"repose.run_many returned {len(results)} results for {len(runs)} runs")

        sim = np.full((num_samples, len(readers), len(controls)), np.nan, dtype=np.float64)
        nan_observables: set[str] = set()
        per_cell = len(seed_list)
        for i in range(num_samples):
            for j, control in enumerate(controls):
                first = (i * len(controls) + j) * per_cell
                values = []
                for k, result in enumerate(results[first:first + per_cell]):
                    if is_failure(result):
                        warnings.warn(
                            f"repose run failed for GrainLearning sample {i} "
                            f"({_describe(scenario_keys, params[i], ctrl_key, control)}, "
                            f"seed {seed_list[k]}): {result}",
                            RuntimeWarning,
                            stacklevel=2,
                        )
                        continue
                    values.append([reader(result) for reader in readers])
                if not values:
                    sim[i, :, j] = failed_value
                    continue
                table = np.asarray(values, dtype=np.float64)  # (runs that ran, observables)
                for o in range(len(readers)):
                    column = table[:, o][np.isfinite(table[:, o])]
                    if column.size:
                        sim[i, o, j] = column.mean()
                    else:
                        nan_observables.add(names_of_observables[o])
        if nan_observables:
            warnings.warn(
                f"no finite value of {sorted(nan_observables)} for some samples; they are NaN",
                RuntimeWarning,
                stacklevel=2,
            )

        system.set_sim_data(sim)
        _write_io_files(system, names, params, sim)

    return callback


def _observable(o: Observable) -> Callable[[Any], float]:
    if callable(o):
        return o
    try:
        return OBSERVABLES[o]
    except KeyError:
        raise ValueError(
            f"unknown observable {o!r}; named ones: {', '.join(OBSERVABLES)} (or pass a function)"
        ) from None


def _parameter_names(system: Any, num_params: int) -> list[str] | None:
    names = getattr(system, "param_names", None)
    if names is None:
        return None
    names = [str(n) for n in names]
    if len(names) != num_params:
        raise ValueError(
            f"calib.system.param_names has {len(names)} names "
            f"but param_data has {num_params} columns"
        )
    return names


def _scenario_keys(
    base: Any,
    names: list[str] | None,
    keys: Mapping[str, str] | Sequence[str] | None,
    num_params: int,
) -> list[str]:
    if keys is None or isinstance(keys, Mapping):
        if names is None:
            raise ValueError(
                "calib.system.param_names is not set: name the parameters, or pass keys=[...]")
        given = keys or {}
        resolved = [parameter_key(base, given.get(n, n)) for n in names]
    else:
        if len(keys) != num_params:
            raise ValueError(f"keys lists {len(keys)} keys but param_data has {num_params} columns")
        resolved = [parameter_key(base, k) for k in keys]
    seen: dict[str, int] = {}
    for column, key in enumerate(resolved):
        if key in seen:
            raise ValueError(f"parameters {seen[key]} and {column} both set {key}")
        seen[key] = column
    return resolved


def _num_steps(system: Any) -> int:
    ctrl = getattr(system, "ctrl_data", None)
    from_ctrl = None if ctrl is None else int(np.atleast_1d(np.asarray(ctrl)).shape[-1])
    steps = getattr(system, "num_steps", None)
    if steps is None:
        return 1 if from_ctrl is None else from_ctrl
    steps = int(steps)
    if from_ctrl is not None and from_ctrl != steps:
        raise ValueError(f"calib.system has {steps} steps in obs_data but {from_ctrl} in ctrl_data")
    return steps


def _controls(system: Any, ctrl_key: str | None) -> list[float | None]:
    """The value ctrl_key takes at each step, or [None] for one step run as the scenario is."""
    steps = _num_steps(system)
    if ctrl_key is None:
        if steps != 1:
            raise ValueError(
                f"the calibration has {steps} steps (ctrl_data) but no ctrl_key: name the scenario "
                "key that ctrl_data sets, e.g. ctrl_key='protocol.lift_speed'"
            )
        return [None]
    ctrl = getattr(system, "ctrl_data", None)
    if ctrl is None:
        raise ValueError(f"ctrl_key={ctrl_key!r} but calib.system.ctrl_data is not set")
    values = np.asarray(ctrl, dtype=float).reshape(-1)
    if values.size != steps:
        raise ValueError(f"ctrl_data holds {values.size} values for {steps} steps; give one row")
    return [float(v) for v in values]


def _describe(keys: list[str], row: np.ndarray, ctrl_key: str | None, control: float | None) -> str:
    parts = [f"{k} = {float(v):.6g}" for k, v in zip(keys, row)]
    if ctrl_key is not None and control is not None:
        parts.append(f"{ctrl_key} = {control:.6g}")
    return ", ".join(parts)


def _write_io_files(
    system: Any, names: list[str] | None, params: np.ndarray, sim: np.ndarray
) -> None:
    """Write each sample's data file as IODynamicSystem reads them, when there is its folder."""
    directory = getattr(system, "sim_data_sub_dir", None)
    if not directory or names is None:
        return
    extension = getattr(system, "sim_data_file_ext", ".npy")
    if extension != ".txt":
        # GrainLearning 2.0.x rereads .npy data inconsistently (its parameter table stays
        # outside the iteration's folder, and its two readers disagree on the parameters'
        # shape); its text layout is the one its own examples and tests use.
        warnings.warn(
            f"sim_data_file_ext is {extension!r}: no data files written (use '.txt' to keep "
            "each iteration's runs where GrainLearning can reread them)",
            RuntimeWarning,
            stacklevel=3,
        )
        return
    obs_names = list(getattr(system, "obs_names", None) or [])
    if len(obs_names) != sim.shape[1]:
        warnings.warn(
            f"IODynamicSystem.obs_names has {len(obs_names)} names for {sim.shape[1]} observables; "
            "no data files written",
            RuntimeWarning,
            stacklevel=3,
        )
        return
    num_samples = sim.shape[0]
    # The sample numbering of GrainLearning's own parameter table (tools.write_to_table).
    width = math.floor(math.log10(num_samples)) + 1
    for i in range(num_samples):
        name = f"{system.sim_name}_Iter{system.curr_iter}_Sample{i:0{width}d}"
        stem = os.path.join(directory, name)
        _write_columns(stem + "_sim.txt", obs_names, sim[i].T)
        _write_columns(stem + "_param.txt", names, params[i][np.newaxis, :])


def _write_columns(path: str, header: list[str], rows: np.ndarray) -> None:
    # The layout tools.get_keys_and_data reads: a '# name name ...' line, then one row per step.
    with open(path, "w", encoding="utf-8") as f:
        f.write("# " + " ".join(header) + "\n")
        for row in rows:
            f.write(" ".join(repr(float(v)) for v in row) + "\n")
