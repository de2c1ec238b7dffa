"""Sweep the static and rolling friction of a group's varied pair; tabulate the angle with pandas.

What it shows:

- ``repose.sweep(sc, mu_s=(from, to, step), mu_r=(from, to, step), replicates=R, jobs=J,
  out=DIR)``: the product of the two ranges, every case x replicate one one-thread run,
  ``jobs`` at a time, into a folder that resumes (the same command again runs only what is
  missing), exactly as ``repose sweep``;
- its tables as pandas DataFrames: ``result.table()`` (one row per run, sweep.csv) and
  ``result.mean_table()`` (one row per case with n, mean, sem, seed_std and the 95 %
  interval, sweep-mean.csv);
- a pivot of the mean angle over (mu_s, mu_r), printed and saved as CSV
  (``<folder>/mean-angle-pivot.csv`` unless ``--csv`` says otherwise).

The defaults are the study's sweep of one group, ``repose sweep P-Steel --mu-s 0.1:0.6:0.1
--mu-r 0.05:0.55:0.1 --replicates 3`` (108 runs, about a quarter of an hour on two
cores)::

    PYTHONPATH=build/python /usr/bin/python3 examples/python/sweep_table.py --out runs/sweep-P-Steel

and a 2 x 2 sweep of small piles, in seconds::

    PYTHONPATH=build/python /usr/bin/python3 examples/python/sweep_table.py --steps 2 \\
        --replicates 1 --count 150 --set container.inner_diameter=0.08 \\
        --set protocol.final_time=0.3 --out /tmp/sweep
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import pandas as pd

import repose


def value_range(text: str) -> tuple[float, float, float]:
    """FROM:TO:STEP, as repose sweep --mu-s reads it."""
    parts = text.split(":")
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(f"expected FROM:TO:STEP, got {text!r}")
    try:
        return tuple(float(p) for p in parts)  # type: ignore[return-value]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected three numbers FROM:TO:STEP, got {text!r}")


def with_steps(bounds: tuple[float, float, float], steps: int) -> tuple[float, float, float]:
    """The same FROM and TO, with `steps` values from one to the other."""
    low, high, _ = bounds
    if steps == 1:
        return (low, low, 1.0)
    return (low, high, float(f"{(high - low) / (steps - 1):.12g}"))


def colon(bounds: tuple[float, float, float]) -> str:
    return ":".join(f"{v:g}" for v in bounds)


def load_scenario(name: str) -> repose.Scenario:
    """A preset by name, or a TOML file by its path."""
    if name.endswith(".toml") or os.path.sep in name:
        return repose.Scenario.from_toml(name)
    return repose.Scenario.preset(name)


class JobPrinter:
    """A progress callback: one line on stderr each time another run finishes."""

    def __init__(self) -> None:
        self.done = None

    def __call__(self, p) -> None:
        if p.done != self.done:
            self.done = p.done
            eta = f", about {p.eta_seconds:.0f} s left" if p.eta_seconds > 0 else ""
            print(f"  {p.done}/{p.total} runs done{eta}", file=sys.stderr, flush=True)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenario", nargs="?", default="P-Steel",
                        help="a preset (repose presets) or a .toml file; default P-Steel")
    parser.add_argument("--mu-s", type=value_range, default=(0.1, 0.6, 0.1),
                        metavar="FROM:TO:STEP",
                        help="mu_s of the varied pair (default 0.1:0.6:0.1)")
    parser.add_argument("--mu-r", type=value_range, default=(0.05, 0.55, 0.1),
                        metavar="FROM:TO:STEP",
                        help="mu_r of the varied pair (default 0.05:0.55:0.1)")
    parser.add_argument("--steps", type=int,
                        help="values per key from FROM to TO, instead of STEP "
                             "(e.g. 2: a 2 x 2 sweep)")
    parser.add_argument("--replicates", type=int, default=3, help="seeds per case (default 3)")
    parser.add_argument("--jobs", type=int, default=0,
                        help="runs at once (default 0: one per core)")
    parser.add_argument("--count", type=int, help="sample.count: grains in each pile")
    parser.add_argument("--set", dest="sets", action="append", default=[],
                        metavar="KEY=VALUE",
                        help="a scenario key, as repose sweep --set (repeatable)")
    parser.add_argument("--out", type=Path,
                        help="the sweep's folder (default: runs/sweep-<name>-<time>); resumable")
    parser.add_argument("--csv", type=Path, help="where to save the pivot (default: in the folder)")
    parser.add_argument("--quiet", action="store_true", help="no progress lines")
    args = parser.parse_args(argv)
    if args.steps is not None:
        if args.steps < 1:
            parser.error("--steps must be at least 1")
        args.mu_s = with_steps(args.mu_s, args.steps)
        args.mu_r = with_steps(args.mu_r, args.steps)

    try:
        sc = load_scenario(args.scenario)
        if args.count is not None:
            sc.set("sample.count", args.count)
        for assignment in args.sets:
            sc.apply(assignment)
        # The varied pair: the pile's material against the base, e.g. "pairs.pellet-steel".
        pair = sc.varied_pair
        print(f"sweeping {pair}.mu_s over {colon(args.mu_s)} and {pair}.mu_r over "
              f"{colon(args.mu_r)}, {args.replicates} replicate(s) each", flush=True)
        result = repose.sweep(sc, mu_s=args.mu_s, mu_r=args.mu_r, replicates=args.replicates,
                              jobs=args.jobs, out=None if args.out is None else str(args.out),
                              progress=None if args.quiet else JobPrinter())
    except repose.InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except repose.SimulationError as e:
        print(f"the sweep failed: {e}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:
        print("stopped: the finished runs are kept; the same command again goes on",
              file=sys.stderr)
        return 130

    print(f"{result.jobs} jobs, {result.skipped} already done, {result.ran} run, "
          f"{result.failed} failed; folder {result.folder}")

    runs = result.table()  # one row per run: the varied keys, seed, status, angle, ...
    means = result.mean_table()  # one row per case: the varied keys, n, mean, sem, ci95_low, ...
    failed = runs[runs["status"] != "ok"]
    if len(failed):
        print(f"{len(failed)} run(s) failed:")
        print(failed.to_string(index=False))

    mu_s, mu_r = f"{pair}.mu_s", f"{pair}.mu_r"
    with pd.option_context("display.width", 120, "display.max_columns", 20):
        print("\nper case:")
        print(means[[mu_s, mu_r, "n", "mean", "sem", "ci95_low", "ci95_high"]]
              .to_string(index=False, float_format=lambda v: f"{v:.3f}"))

    # The study's figure 7 as a table: mean angle, mu_s down, mu_r across.
    pivot = means.pivot(index=mu_s, columns=mu_r, values="mean")
    pivot.index.name, pivot.columns.name = "mu_s", "mu_r"
    print("\nmean angle of repose (deg), mu_s down, mu_r across:")
    print(pivot.to_string(float_format=lambda v: f"{v:.2f}"))

    path = args.csv if args.csv is not None else Path(result.folder) / "mean-angle-pivot.csv"
    pivot.to_csv(path)
    print(f"\npivot: {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
