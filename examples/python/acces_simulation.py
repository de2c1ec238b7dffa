"""ACCES simulation script: P-Steel against its lab angle of repose, 17.68 degrees.

Written by repose.acces.write_script(path, 'P-Steel', 17.68, target_sd=1.326).

ACCES finds the varied pair's (mu_s, mu_r) that minimises the `error` this script sets:

    import coexist
    coexist.Access("acces_simulation.py").learn(num_solutions=8, target_sigma=0.1, random_seed=42)

runs it once per pair it tries, each in a Python process of its own (so PYTHONPATH must reach
repose, e.g. PYTHONPATH=build/python). Run directly, it evaluates the starting pair once; then
coexist need not be installed.
"""

#### ACCESS PARAMETERS START
try:
    import coexist
except ImportError:  # outside ACCES without coexist: repose's stand-in builds the same table
    from repose import acces as coexist

parameters = coexist.create_parameters(
    variables=["mu_s", "mu_r"],
    minimums=[0.1, 0.05],
    maximums=[0.6, 0.55],
)

access_id = 0  # ACCES sets it to each run's index
#### ACCESS PARAMETERS END

import math

import repose

TARGET = 17.68  # the lab's angle of repose, degrees
TARGET_SD = 1.326  # the lab's standard deviation, degrees
SEEDS = 1  # replicates per pair, seeds scenario.seed onwards: the same piles for every pair
JOBS = 1  # threads of the one run, or replicates at once

scenario = repose.Scenario.preset('P-Steel')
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
