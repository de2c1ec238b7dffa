"""Tests of the calibration-framework adapters, repose.grainlearning and repose.acces.

GrainLearning and coexist are not needed: stand-ins carry the attributes and shapes of
GrainLearning 2.0.x's calibration and DynamicSystem and of coexist 0.3.2's parameters table.
Most tests replace repose.run / repose.run_many by fakes whose angle is a known function of the
scenario, so that each value can be traced to its sample; one runs two small real piles.
"""

from __future__ import annotations

import ast
import math
import re
import runpy
import sys
import types
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import repose
import repose.acces
import repose.grainlearning

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "python" / "acces_simulation.py"

# ACCES finds its markers with this pattern at the start of each line (coexist 0.3.2).
ACCES_MARKER = re.compile(r"#+\s*ACCES{1,2}\s+PARAMETERS\s+(START|END)")


# --- fakes of repose's runs ---------------------------------------------------------------


def fake_angle(scenario) -> float:
    """A made-up angle that depends on every value the adapters set."""
    pair = scenario.varied_pair
    return (10.0 + 20.0 * scenario.get(pair + ".mu_s") + 7.0 * scenario.get(pair + ".mu_r")
            + 3.0 * scenario.get("protocol.lift_speed") + 0.01 * scenario.seed)


def fake_bell_a(scenario) -> float:
    return 40.0 + 50.0 * scenario.get(scenario.varied_pair + ".mu_s")


class FakeResult:
    def __init__(self, scenario):
        self.angle = types.SimpleNamespace(mean=fake_angle(scenario))
        self.bell_a = fake_bell_a(scenario)
        self.bell_c = 20.0
        self.image = {"angle": {"mean": self.angle.mean - 0.5}}


@pytest.fixture
def fake_runs(monkeypatch):
    """repose.run_many and repose.run replaced; `fail` holds the slots that fail."""
    record = types.SimpleNamespace(calls=[], single=[], fail=set())

    def run_many(scenarios, jobs=0, progress=None):
        scenarios = list(scenarios)
        record.calls.append({"scenarios": scenarios, "jobs": jobs})
        return [repose.SimulationError(f"slot {n} blew up") if n in record.fail
                else FakeResult(sc) for n, sc in enumerate(scenarios)]

    def run(scenario, seed=None, threads=1, progress=None, out=None):
        record.single.append({"scenario": scenario.copy(), "threads": threads})
        if record.fail:
            raise repose.SimulationError("the pile blew up")
        return FakeResult(scenario)

    monkeypatch.setattr(repose, "run_many", run_many)
    monkeypatch.setattr(repose, "run", run)
    return record


# --- stand-ins of GrainLearning's objects --------------------------------------------------


class StandInSystem:
    """What a callback sees of grainlearning.dynamic_systems.DynamicSystem (2.0.x)."""

    def __init__(self, param_names, param_data, obs_data, ctrl_data=None, obs_names=None):
        self.param_names = list(param_names)
        self.param_data = np.asarray(param_data, dtype=float)  # (samples, parameters)
        self.num_samples = self.param_data.shape[0]
        self.obs_data = np.array(obs_data, ndmin=2)  # (observables, steps), as DynamicSystem
        self.num_obs, self.num_steps = self.obs_data.shape
        self.ctrl_data = ctrl_data
        self.obs_names = obs_names
        self.sim_data = None
        self.received = []

    def set_sim_data(self, data):
        self.received.append(data)
        self.sim_data = np.array(data)


class StandInCalibration:
    def __init__(self, system):
        self.system = system
        self.curr_iter = 0
        self.threads = 4


def base_scenario():
    return repose.Scenario.preset("P-Steel")


def table(*rows):
    return np.array(rows, dtype=float)


# --- repose.grainlearning -----------------------------------------------------------------


def test_callback_runs_the_table_in_one_call_with_each_samples_values(fake_runs):
    base = base_scenario()
    pair = base.varied_pair
    params = table([0.2, 0.1], [0.35, 0.25], [0.5, 0.4])
    system = StandInSystem([pair + ".mu_s", pair + ".mu_r"], params, [17.68], ctrl_data=[0.4])
    repose.grainlearning.pile_callback(base, jobs=2)(StandInCalibration(system))

    assert len(fake_runs.calls) == 1
    call = fake_runs.calls[0]
    assert call["jobs"] == 2
    assert len(call["scenarios"]) == len(params)
    for sc, (mu_s, mu_r) in zip(call["scenarios"], params):
        assert sc.get(pair + ".mu_s") == pytest.approx(mu_s)
        assert sc.get(pair + ".mu_r") == pytest.approx(mu_r)

    assert len(system.received) == 1
    sim = system.received[0]
    assert isinstance(sim, np.ndarray) and sim.dtype == np.float64
    assert sim.shape == (3, 1, 1)
    lift = base.get("protocol.lift_speed")
    expected = 10 + 20 * params[:, 0] + 7 * params[:, 1] + 3 * lift + 0.01 * base.seed
    np.testing.assert_allclose(sim[:, 0, 0], expected)


def test_short_names_stand_for_the_varied_pair_in_column_order(fake_runs):
    base = base_scenario()
    pair = base.varied_pair
    params = table([0.3, 0.45], [0.1, 0.2])  # columns: mu_r, then mu_s
    system = StandInSystem(["mu_r", "mu_s"], params, [17.68])
    repose.grainlearning.pile_callback(base)(StandInCalibration(system))
    for sc, (mu_r, mu_s) in zip(fake_runs.calls[0]["scenarios"], params):
        assert sc.get(pair + ".mu_s") == pytest.approx(mu_s)
        assert sc.get(pair + ".mu_r") == pytest.approx(mu_r)


def test_keys_map_names_to_scenario_keys(fake_runs):
    base = base_scenario()
    pair = base.varied_pair
    params = table([0.3, 0.7])
    system = StandInSystem(["friction", "speed"], params, [17.68])
    keys = {"friction": "mu_s", "speed": "protocol.lift_speed"}
    repose.grainlearning.pile_callback(base, keys=keys)(StandInCalibration(system))
    sc = fake_runs.calls[0]["scenarios"][0]
    assert sc.get(pair + ".mu_s") == pytest.approx(0.3)
    assert sc.get("protocol.lift_speed") == pytest.approx(0.7)


def test_a_sample_outside_a_keys_range_is_refused_naming_it(fake_runs):
    system = StandInSystem(["mu_s", "mu_r"], table([0.2, 0.1], [0.3, -0.2]), [17.68])
    with pytest.raises(repose.InputError) as refused:
        repose.grainlearning.pile_callback(base_scenario(), keys=["mu_s", "mu_r"])(
            StandInCalibration(system))
    assert any("sample 1" in note for note in refused.value.__notes__)
    assert fake_runs.calls == []


def test_a_failed_run_gives_nan_for_its_sample_and_a_warning(fake_runs):
    base = base_scenario()
    params = table([0.2, 0.1], [0.35, 0.25], [0.5, 0.4])
    system = StandInSystem(["mu_s", "mu_r"], params, [17.68])
    fake_runs.fail.add(1)
    with pytest.warns(RuntimeWarning, match="sample 1"):
        repose.grainlearning.pile_callback(base)(StandInCalibration(system))
    sim = system.sim_data
    assert sim.shape == (3, 1, 1)
    assert math.isnan(sim[1, 0, 0])
    assert np.isfinite(sim[[0, 2], 0, 0]).all()
    assert sim[2, 0, 0] == pytest.approx(fake_angle(fake_runs.calls[0]["scenarios"][2]))


def test_failed_value_replaces_nan(fake_runs):
    params = table([0.2, 0.1], [0.35, 0.25])
    system = StandInSystem(["mu_s", "mu_r"], params, [17.68])
    fake_runs.fail.add(0)
    with pytest.warns(RuntimeWarning):
        repose.grainlearning.pile_callback(base_scenario(), failed_value=90.0)(
            StandInCalibration(system))
    assert system.sim_data[0, 0, 0] == 90.0
    assert system.sim_data[1, 0, 0] != 90.0


def test_seeds_replicate_each_sample_and_average_what_ran(fake_runs):
    base = base_scenario()
    pair = base.varied_pair
    params = table([0.2, 0.1], [0.5, 0.4])
    system = StandInSystem(["mu_s", "mu_r"], params, [17.68])
    fake_runs.fail.add(4)  # sample 1's second seed
    with pytest.warns(RuntimeWarning, match="sample 1"):
        repose.grainlearning.pile_callback(base, seeds=3)(StandInCalibration(system))

    assert len(fake_runs.calls) == 1
    scenarios = fake_runs.calls[0]["scenarios"]
    assert len(scenarios) == 6
    for i, (mu_s, _) in enumerate(params):
        mine = scenarios[3 * i:3 * i + 3]
        assert [sc.seed for sc in mine] == [base.seed, base.seed + 1, base.seed + 2]
        assert all(sc.get(pair + ".mu_s") == pytest.approx(mu_s) for sc in mine)
    sim = system.sim_data
    assert sim.shape == (2, 1, 1)
    assert sim[0, 0, 0] == pytest.approx(np.mean([fake_angle(sc) for sc in scenarios[0:3]]))
    assert sim[1, 0, 0] == pytest.approx((fake_angle(scenarios[3]) + fake_angle(scenarios[5])) / 2)


def test_steps_set_the_control_key_for_every_sample(fake_runs):
    base = base_scenario()
    params = table([0.2, 0.1], [0.5, 0.4])
    speeds = [0.2, 0.6]
    system = StandInSystem(["mu_s", "mu_r"], params, [[17.0, 18.0]], ctrl_data=np.array(speeds))
    repose.grainlearning.pile_callback(base, ctrl_key="protocol.lift_speed")(
        StandInCalibration(system))
    scenarios = fake_runs.calls[0]["scenarios"]
    assert len(scenarios) == 4
    sim = system.sim_data
    assert sim.shape == (2, 1, 2)
    for i in range(2):
        for j, speed in enumerate(speeds):
            sc = scenarios[2 * i + j]
            assert sc.get("protocol.lift_speed") == pytest.approx(speed)
            assert sim[i, 0, j] == pytest.approx(fake_angle(sc))


def test_several_steps_without_a_control_key_are_refused(fake_runs):
    system = StandInSystem(["mu_s", "mu_r"], table([0.2, 0.1]), [[17.0, 18.0]],
                           ctrl_data=[0.2, 0.6])
    with pytest.raises(ValueError, match="ctrl_key"):
        repose.grainlearning.pile_callback(base_scenario())(StandInCalibration(system))
    assert fake_runs.calls == []


def test_observables_fill_their_rows_and_must_match_obs_data(fake_runs):
    params = table([0.2, 0.1], [0.5, 0.4])
    system = StandInSystem(["mu_s", "mu_r"], params, [[17.68], [45.0]])
    with pytest.raises(ValueError, match="observables"):
        repose.grainlearning.pile_callback(base_scenario())(StandInCalibration(system))

    repose.grainlearning.pile_callback(base_scenario(), observables=("angle", "bell_a"))(
        StandInCalibration(system))
    sim = system.sim_data
    assert sim.shape == (2, 2, 1)
    scenarios = fake_runs.calls[0]["scenarios"]
    np.testing.assert_allclose(sim[:, 0, 0], [fake_angle(sc) for sc in scenarios])
    np.testing.assert_allclose(sim[:, 1, 0], [fake_bell_a(sc) for sc in scenarios])


def io_system(directory, extension):
    system = StandInSystem(["mu_s", "mu_r"], table([0.2, 0.1], [0.35, 0.25], [0.5, 0.4]),
                           [17.68], obs_names=["angle"])
    # What IODynamicSystem.set_up_sim_dir leaves before the callback.
    system.sim_data_sub_dir = str(directory)
    system.sim_data_file_ext = extension
    system.sim_name = "pile"
    system.curr_iter = 2
    return system


def test_io_system_gets_its_text_data_files(fake_runs, tmp_path):
    system = io_system(tmp_path, ".txt")
    repose.grainlearning.pile_callback(base_scenario())(StandInCalibration(system))
    assert len(list(tmp_path.iterdir())) == 2 * system.num_samples
    for i, row in enumerate(system.param_data):
        sim_file = (tmp_path / f"pile_Iter2_Sample{i}_sim.txt").read_text().splitlines()
        param_file = (tmp_path / f"pile_Iter2_Sample{i}_param.txt").read_text().splitlines()
        assert sim_file[0].split() == ["#", "angle"]
        assert float(sim_file[1]) == system.sim_data[i, 0, 0]
        assert param_file[0].split() == ["#", "mu_s", "mu_r"]
        assert [float(v) for v in param_file[1].split()] == list(row)


def test_io_system_with_npy_gets_a_warning_and_no_files(fake_runs, tmp_path):
    system = io_system(tmp_path, ".npy")
    with pytest.warns(RuntimeWarning, match="no data files"):
        repose.grainlearning.pile_callback(base_scenario())(StandInCalibration(system))
    assert list(tmp_path.iterdir()) == []
    assert system.sim_data.shape == (3, 1, 1)


def test_callback_against_grainlearnings_own_system(fake_runs):
    dynamic_systems = pytest.importorskip("grainlearning.dynamic_systems")
    system = dynamic_systems.DynamicSystem.from_dict({
        "param_names": ["mu_s", "mu_r"], "param_min": [0.1, 0.05], "param_max": [0.6, 0.55],
        "num_samples": 3, "obs_data": [17.68], "ctrl_data": [0.4], "obs_names": ["angle"],
    })
    system.param_data = table([0.2, 0.1], [0.35, 0.25], [0.5, 0.4])
    repose.grainlearning.pile_callback(base_scenario())(types.SimpleNamespace(system=system))
    assert system.sim_data.shape == (system.num_samples, system.num_obs, system.num_steps)


def test_two_small_real_piles_fill_finite_angles():
    # A quick pile, as the C++ integration tests use: 150 pellets in a narrow cylinder.
    base = (repose.Scenario.preset("P-Steel").set("sample.count", 150)
            .set("container.inner_diameter", 0.08).set("protocol.final_time", 0.3))
    params = table([0.3, 0.1], [0.5, 0.3])
    system = StandInSystem(["mu_s", "mu_r"], params, [17.68], ctrl_data=[0.4])
    repose.grainlearning.pile_callback(base, jobs=2)(StandInCalibration(system))
    sim = system.sim_data
    assert sim.shape == (2, 1, 1) and sim.dtype == np.float64
    assert np.isfinite(sim).all()
    assert ((sim > 0) & (sim < 90)).all()
    # Same seed, different friction: equal angles would mean the values never reached the runs.
    assert sim[0, 0, 0] != sim[1, 0, 0]


# --- repose.acces -------------------------------------------------------------------------


def coexist_standin() -> types.ModuleType:
    """A `coexist` module whose create_parameters builds coexist 0.3.2's table and counts calls."""
    module = types.ModuleType("coexist")
    module.calls = 0

    def create_parameters(variables=(), minimums=(), maximums=(), values=None, sigma=None):
        module.calls += 1
        lows, highs = np.array(minimums, float), np.array(maximums, float)
        return pd.DataFrame({
            "value": (lows + highs) / 2 if values is None else np.array(values, float),
            "min": lows, "max": highs,
            "sigma": 0.4 * (highs - lows) if sigma is None else np.array(sigma, float),
        }, index=list(variables))

    module.create_parameters = create_parameters
    return module


def block_of(text: str) -> tuple[int, int, list[str]]:
    lines = text.splitlines(keepends=True)
    starts = [i for i, line in enumerate(lines)
              if line.rstrip("\n") == repose.acces.PARAMETERS_START]
    ends = [i for i, line in enumerate(lines)
            if line.rstrip("\n") == repose.acces.PARAMETERS_END]
    assert len(starts) == 1 and len(ends) == 1
    return starts[0], ends[0], lines


def test_create_parameters_standin_has_coexists_table():
    # The example of coexist's own documentation: value is the middle, sigma 40 % of the range.
    table_ = repose.acces.create_parameters(
        variables=["cor", "separation"], minimums=[-3, -7], maximums=[+5, +3])
    assert list(table_.columns) == ["value", "min", "max", "sigma"]
    assert list(table_.index) == ["cor", "separation"]
    np.testing.assert_allclose(table_["value"], [1.0, -2.0])
    np.testing.assert_allclose(table_["sigma"], [3.2, 4.0])
    given = repose.acces.create_parameters(["a", "b"], [0, 0], [1, 2], values=[0.2, 0.3],
                                           sigma=[0.1, 0.1], note=["x", "y"])
    assert given.at["b", "value"] == 0.3 and given.at["a", "note"] == "x"
    with pytest.raises(ValueError):
        repose.acces.create_parameters(["a", "b"], [0, 1], [1, 1])
    with pytest.raises(ValueError):
        repose.acces.create_parameters(["a", "b"], [0], [1, 2])


def test_parameters_block_is_exactly_delimited_and_self_contained(monkeypatch):
    text = repose.acces.script_text("P-Steel", 17.68, mu_s=(0.15, 0.55), mu_r=(0.05, 0.45))
    start, end, lines = block_of(text)
    assert start < end
    # ACCES takes the last line that matches each marker: no other line may match.
    matched = [i for i, line in enumerate(lines) if ACCES_MARKER.match(line)]
    assert matched == [start, end]

    # ACCES runs the block alone, START line to before END, to read the table.
    coexist = coexist_standin()
    monkeypatch.setitem(sys.modules, "coexist", coexist)
    namespace: dict = {}
    exec("".join(lines[start:end]), namespace)
    assert coexist.calls == 1
    parameters = namespace["parameters"]
    assert list(parameters.index) == ["mu_s", "mu_r"]
    assert {"value", "min", "max", "sigma"} <= set(parameters.columns)
    assert parameters.at["mu_s", "min"] == 0.15 and parameters.at["mu_s", "max"] == 0.55
    assert parameters.at["mu_r", "min"] == 0.05 and parameters.at["mu_r", "max"] == 0.45

    # ACCES replaces the block's top-level `parameters` assignment and reads a top-level `error`.
    def assigned(code: str) -> set[str]:
        return {t.id for node in ast.parse(code).body if isinstance(node, ast.Assign)
                for t in node.targets if isinstance(t, ast.Name)}

    assert "parameters" in assigned("".join(lines[start:end]))
    assert "error" in assigned(text)


def test_script_run_sets_the_squared_standardised_miss(fake_runs, monkeypatch, tmp_path):
    coexist = coexist_standin()
    monkeypatch.setitem(sys.modules, "coexist", coexist)
    path = repose.acces.write_script(tmp_path / "sim.py", "P-Steel", 17.68, target_sd=1.3, jobs=2)
    namespace = runpy.run_path(str(path), run_name="__main__")

    assert coexist.calls == 1
    assert len(fake_runs.single) == 1 and fake_runs.calls == []
    ran = fake_runs.single[0]["scenario"]
    assert fake_runs.single[0]["threads"] == 2
    pair = ran.varied_pair
    assert ran.get(pair + ".mu_s") == pytest.approx((0.1 + 0.6) / 2)
    assert ran.get(pair + ".mu_r") == pytest.approx((0.05 + 0.55) / 2)
    error = namespace["error"]
    assert math.isfinite(error)
    assert error == pytest.approx(((fake_angle(ran) - 17.68) / 1.3) ** 2)
    assert namespace["extra"]["angle"] == pytest.approx(fake_angle(ran))


def test_script_run_as_acces_runs_it_uses_the_tables_values(fake_runs, monkeypatch, tmp_path):
    # What ACCES does: the block's `parameters = ...` replaced by its own table.
    monkeypatch.setitem(sys.modules, "coexist", coexist_standin())
    text = repose.acces.script_text("P-Steel", 20.0, start=(0.4, 0.2))
    start, end, lines = block_of(text)
    block = ast.parse("".join(lines[start:end]))
    block.body = [ast.parse("parameters = INJECTED").body[0] if isinstance(node, ast.Assign)
                  and any(getattr(t, "id", None) == "parameters" for t in node.targets)
                  else node for node in block.body]
    generated = "".join(lines[:start + 1]) + ast.unparse(block) + "\n" + "".join(lines[end:])
    path = tmp_path / "generated.py"
    path.write_text(generated)
    injected = repose.acces.create_parameters(["mu_s", "mu_r"], [0.1, 0.05], [0.6, 0.55],
                                              values=[0.31, 0.17])
    namespace = runpy.run_path(str(path), init_globals={"INJECTED": injected})
    ran = fake_runs.single[0]["scenario"]
    assert ran.get(ran.varied_pair + ".mu_s") == pytest.approx(0.31)
    assert ran.get(ran.varied_pair + ".mu_r") == pytest.approx(0.17)
    assert namespace["error"] == pytest.approx((fake_angle(ran) - 20.0) ** 2)


def test_script_without_coexist_falls_back_to_the_standin(fake_runs, monkeypatch, tmp_path):
    monkeypatch.setitem(sys.modules, "coexist", None)  # `import coexist` raises ImportError
    path = repose.acces.write_script(tmp_path / "sim.py", "P-Steel", 17.68, start=(0.3, 0.2))
    namespace = runpy.run_path(str(path))
    assert namespace["coexist"] is repose.acces
    ran = fake_runs.single[0]["scenario"]
    assert ran.get(ran.varied_pair + ".mu_s") == pytest.approx(0.3)
    assert math.isfinite(namespace["error"])


def test_script_replicates_average_and_failures(fake_runs, monkeypatch, tmp_path):
    monkeypatch.setitem(sys.modules, "coexist", coexist_standin())
    path = repose.acces.write_script(tmp_path / "sim.py", "P-Steel", 17.68, target_sd=1.3, seeds=3)
    fake_runs.fail.add(1)
    namespace = runpy.run_path(str(path))
    assert len(fake_runs.calls) == 1
    scenarios = fake_runs.calls[0]["scenarios"]
    first = scenarios[0].seed
    assert [sc.seed for sc in scenarios] == [first, first + 1, first + 2]
    mean = (fake_angle(scenarios[0]) + fake_angle(scenarios[2])) / 2
    assert namespace["error"] == pytest.approx(((mean - 17.68) / 1.3) ** 2)
    assert len(namespace["extra"]["failures"]) == 1

    fake_runs.fail.update({0, 2})
    with pytest.raises(repose.SimulationError):  # ACCES counts the run as crashed
        runpy.run_path(str(path))


def test_a_failed_single_run_leaves_no_error(fake_runs, monkeypatch, tmp_path):
    monkeypatch.setitem(sys.modules, "coexist", coexist_standin())
    path = repose.acces.write_script(tmp_path / "sim.py", "P-Steel", 17.68)
    fake_runs.fail.add(0)
    with pytest.raises(repose.SimulationError):
        runpy.run_path(str(path))


def test_a_scenario_is_written_into_the_script_whole(fake_runs, monkeypatch, tmp_path):
    monkeypatch.setitem(sys.modules, "coexist", coexist_standin())
    scenario = repose.Scenario.preset("P-Steel").set("sample.count", 150)
    path = repose.acces.write_script(tmp_path / "sim.py", scenario, 17.68)
    scenario.set("sample.count", 300)  # a later change must not reach the script
    runpy.run_path(str(path))
    assert fake_runs.single[0]["scenario"].get("sample.count") == 150


def test_bad_ranges_are_refused_when_writing(tmp_path):
    with pytest.raises(ValueError):
        repose.acces.script_text("P-Steel", 17.68, mu_s=(0.5, 0.2))
    with pytest.raises(repose.InputError):  # friction is never negative: refused as --set is
        repose.acces.script_text("P-Steel", 17.68, mu_r=(-0.1, 0.3))
    with pytest.raises(ValueError):
        repose.acces.script_text("P-Steel", 17.68, start=(0.9, 0.2))
    with pytest.raises(ValueError):
        repose.acces.script_text("P-Steel", 17.68, target_sd=0.0)


def test_example_is_what_write_script_writes(tmp_path):
    written = repose.acces.write_script(tmp_path / EXAMPLE.name, "P-Steel", 17.68, target_sd=1.326)
    assert EXAMPLE.read_text() == written.read_text()
