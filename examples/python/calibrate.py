"""Calibrate one group's friction against a lab angle of repose and its spread, from Python.

What it shows:

- ``repose.calibrate(scenario, target=T, target_sd=SD, budget=N, replicates=R, out=DIR)``:
  the (mu_s, mu_r) of the group's varied pair (the pile material against the base) that
  reproduce the lab angle, found by an adaptive design of N runs (verification included)
  and a Gaussian-process surface, as ``repose calibrate --budget N``; the folder resumes;
- a group given as a preset name or as a Scenario with keys changed (``--set``);
- reading the answer: ``result.chosen`` (the chosen pair, or None when no candidate passes
  the study's rules) and ``result.calibration["verification"]`` (the fresh replicates at
  the chosen pair: mean, 95 % interval, whether it lies within the tolerance).

The defaults are the study's P-Steel calibration against its lab angle, 17.68 deg with a
standard deviation of 1.3 deg, in 60 runs with a verification of 10 replicates (about a
quarter of an hour on two cores)::

    PYTHONPATH=build/python /usr/bin/python3 examples/python/calibrate.py --out runs/cal-P-Steel

and one on small piles, in well under a minute (13 runs, 2 of them the verification)::

    PYTHONPATH=build/python /usr/bin/python3 examples/python/calibrate.py --count 150 \\
        --set container.inner_diameter=0.08 --set protocol.final_time=0.3 \\
        --target 15 --budget 13 --replicates 2 --out /tmp/cal
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import repose


class LogPrinter:
    """A progress callback: the calibration's log on stderr, a line as each run finishes."""

    def __init__(self) -> None:
        self.message = None

    def __call__(self, p) -> None:
        if p.message and p.message != self.message:
            self.message = p.message
            print(f"  {p.message.strip()}", file=sys.stderr, flush=True)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("group", nargs="?", default="P-Steel",
                        help="a group's preset (repose presets) or a .toml file; default P-Steel")
    parser.add_argument("--target", type=float, default=17.68,
                        help="the lab's angle of repose, degrees (default 17.68, P-Steel's)")
    parser.add_argument("--target-sd", type=float, default=1.3,
                        help="its standard deviation over the lab's repeats, degrees (default 1.3)")
    parser.add_argument("--tolerance", type=float, default=1.0,
                        help="how close the verified angle must be, degrees (default 1)")
    parser.add_argument("--budget", type=int, default=60,
                        help="runs of the adaptive design, verification included "
                             "(default 60; at least 11 + --replicates)")
    parser.add_argument("--replicates", type=int, default=10,
                        help="fresh runs verifying the chosen pair (default 10, at least 2)")
    parser.add_argument("--mu-s", default="0.1:0.6", metavar="MIN:MAX",
                        help="the box's mu_s (default 0.1:0.6)")
    parser.add_argument("--mu-r", default="0.05:0.55", metavar="MIN:MAX",
                        help="the box's mu_r (default 0.05:0.55)")
    parser.add_argument("--jobs", type=int, default=0,
                        help="runs at once (default 0: one per core)")
    parser.add_argument("--count", type=int, help="sample.count: grains in each pile")
    parser.add_argument("--set", dest="sets", action="append", default=[],
                        metavar="KEY=VALUE",
                        help="a scenario key, as repose calibrate --set (repeatable)")
    parser.add_argument("--out", type=Path, help="the calibration's folder; resumable")
    parser.add_argument("--quiet", action="store_true", help="no progress lines")
    args = parser.parse_args(argv)

    try:
        # A preset name alone would do (repose.calibrate("P-Steel", ...)); a Scenario carries
        # the keys changed on it into every run of the calibration.
        if args.group.endswith(".toml") or os.path.sep in args.group:
            scenario = repose.Scenario.from_toml(args.group)
        else:
            scenario = repose.Scenario.preset(args.group)
        if args.count is not None:
            scenario.set("sample.count", args.count)
        for assignment in args.sets:
            scenario.apply(assignment)
        pair = scenario.varied_pair
        print(f"calibrating {pair} of {scenario.name} against {args.target} deg "
              f"(sd {args.target_sd}), {args.budget} runs at most", flush=True)
        result = repose.calibrate(
            scenario, target=args.target, target_sd=args.target_sd, tolerance=args.tolerance,
            budget=args.budget, mu_s=args.mu_s, mu_r=args.mu_r, replicates=args.replicates,
            jobs=args.jobs, out=None if args.out is None else str(args.out),
            progress=None if args.quiet else LogPrinter())
    except repose.InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except repose.SimulationError as e:
        print(f"the calibration failed: {e}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:
        print("stopped: the finished runs are kept; the same command again goes on",
              file=sys.stderr)
        return 130

    cal = result.calibration  # calibration.json's content
    print(f"folder: {result.folder} ({cal.get('simulations')} simulations)")
    chosen = result.chosen
    if chosen is None:
        print("no candidate passes the rules: see report.md for the region of consistent pairs")
        return 0
    print(f"chosen: {pair}.mu_s = {chosen['mu_s']:.4f}, {pair}.mu_r = {chosen['mu_r']:.4f}")
    v = cal.get("verification")
    if v:
        lo, hi = v["ci95"]
        print(f"verification: mean {v['mean']:.2f} deg, 95 % interval [{lo:.2f}, {hi:.2f}] "
              f"over {v['n']} runs; within {args.target} +- {args.tolerance}: "
              f"{'yes' if v['within_tolerance'] else 'no'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
