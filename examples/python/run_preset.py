"""Run one lifting-cylinder test from Python and plot the final pile's surface profile.

What it shows:

- building a scenario from a preset (``repose.Scenario.preset``) and changing keys on it
  (``sc.set``, the same keys and checks as ``repose run --set``);
- ``repose.run`` with a progress callback, and reading its result: the headline angle with
  its standard error (``r.angle.mean``, ``r.angle.sem``), the named directions
  (``r.angle.directions``), the silhouettes' Gaussian bell (``r.bell_a``, ``r.bell_c``), the
  phases, and the particle arrays (``r.positions``, ``r.radii``, ``r.sample_mask``);
- a matplotlib figure of the pile made from those arrays: every sample grain's top
  (z + R above the base) against its horizontal distance from the pile's axis (the centroid
  of the sample's x, y), the upper envelope, and a line at the measured angle through it.

The defaults run the study's P-Steel test at full size (2000 pellets, under a minute on two
cores)::

    PYTHONPATH=build/python /usr/bin/python3 examples/python/run_preset.py

and a small pile, in seconds::

    PYTHONPATH=build/python /usr/bin/python3 examples/python/run_preset.py --count 150 \\
        --set container.inner_diameter=0.08 --set protocol.final_time=0.3 --out /tmp/pile

It writes ``profile-<preset>.png`` into ``--out`` (``--keep-run`` also keeps the run's own
folder, the one ``repose run --out`` writes, as ``<out>/run``).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from pathlib import Path

import numpy as np

import repose


def load_scenario(name: str) -> repose.Scenario:
    """A preset by name, or a TOML file by its path."""
    if name.endswith(".toml") or os.path.sep in name:
        return repose.Scenario.from_toml(name)
    return repose.Scenario.preset(name)


class PhasePrinter:
    """A progress callback: one line on stderr each time the run enters a new phase."""

    def __init__(self) -> None:
        self.phase = None

    def __call__(self, p) -> None:
        if p.phase != self.phase:
            self.phase = p.phase
            print(f"  phase {p.phase} at t = {p.time:.3f} s", file=sys.stderr, flush=True)


def surface_points(r, base_z: float):
    """(distance from the axis, top height above the base) of every sample grain, and the axis."""
    mask = np.asarray(r.sample_mask, dtype=bool)
    xyz = r.positions[mask]  # (n, 3) float64, metres, rows in particle id order
    radius = r.radii[mask]  # (n,) float64, metres
    axis = xyz[:, :2].mean(axis=0)  # the pile's axis: centroid of the sample's x, y
    distance = np.hypot(xyz[:, 0] - axis[0], xyz[:, 1] - axis[1])
    top = xyz[:, 2] + radius - base_z
    return distance, top, axis


def envelope(distance, top, width):
    """The highest grain top in each ring of the given width: the surface profile."""
    rings = np.floor(distance / width).astype(int)
    r_env, h_env = [], []
    for ring in np.unique(rings):
        inside = rings == ring
        k = np.argmax(top[inside])
        r_env.append(distance[inside][k])
        h_env.append(top[inside][k])
    return np.array(r_env), np.array(h_env)


def plot_profile(r, path: Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    base_z = float((r.result.get("method") or {}).get("base_z") or 0.0)
    distance, top, _ = surface_points(r, base_z)
    diameter = 2.0 * float(np.mean(r.radii[np.asarray(r.sample_mask, dtype=bool)]))
    r_env, h_env = envelope(distance, top, 0.5 * diameter)

    fig, ax = plt.subplots(figsize=(8.0, 4.0), dpi=120)
    ax.scatter(distance * 1e3, top * 1e3, s=4, c="0.7", label="grain tops")
    ax.plot(r_env * 1e3, h_env * 1e3, "k.-", lw=0.8, ms=3, label="surface (highest per ring)")

    angle = r.angle.mean
    if math.isfinite(angle) and len(h_env) >= 3:
        # A line at the measured angle through the envelope's middle heights (20-80 % of the
        # pile's height): the slope is the measurement's, only its offset is fitted here.
        slope = -math.tan(math.radians(angle))
        height = float(h_env.max())
        middle = (h_env > 0.2 * height) & (h_env < 0.8 * height)
        if middle.sum() >= 2:
            offset = float(np.mean(h_env[middle] - slope * r_env[middle]))
            rr = np.linspace(r_env[middle].min(), r_env[middle].max(), 2)
            ax.plot(rr * 1e3, (offset + slope * rr) * 1e3, "r-", lw=2,
                    label=f"flank at {angle:.2f}°")
    ax.set_xlabel("distance from the pile's axis (mm)")
    ax.set_ylabel("height above the base (mm)")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.set_aspect("equal")  # slopes on the figure are the pile's own
    ax.set_title(title)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenario", nargs="?", default="P-Steel",
                        help="a preset (repose presets) or a .toml file; default P-Steel")
    parser.add_argument("--count", type=int, help="sample.count: grains in the pile")
    parser.add_argument("--set", dest="sets", action="append", default=[],
                        metavar="KEY=VALUE",
                        help="a scenario key, as repose run --set (repeatable)")
    parser.add_argument("--seed", type=int, help="the run's seed (default: the scenario's)")
    parser.add_argument("--threads", type=int, default=os.cpu_count() or 1,
                        help="threads of the run (default: one per core)")
    parser.add_argument("--out", type=Path, default=Path("."),
                        help="folder for the figure (default: the current one)")
    parser.add_argument("--keep-run", action="store_true",
                        help="also write the run's folder (result.json, final.csv, ...) as OUT/run")
    parser.add_argument("--quiet", action="store_true", help="no progress lines")
    args = parser.parse_args(argv)

    try:
        sc = load_scenario(args.scenario)
        if args.count is not None:
            sc.set("sample.count", args.count)
        for assignment in args.sets:
            sc.apply(assignment)  # read and refused as the command line's --set
    except repose.InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2

    args.out.mkdir(parents=True, exist_ok=True)
    print(f"running {sc.name}: {sc.get('sample.count')} grains, seed "
          f"{sc.seed if args.seed is None else args.seed}, {args.threads} thread(s)", flush=True)
    try:
        r = repose.run(sc, seed=args.seed, threads=args.threads,
                       progress=None if args.quiet else PhasePrinter(),
                       out=str(args.out / "run") if args.keep_run else None)
    except repose.InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except repose.SimulationError as e:
        print(f"the run failed: {e}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:
        print("stopped: nothing was written", file=sys.stderr)
        return 130

    # The headline: the mean over the valid directions, with its standard error.
    a = r.angle
    print(f"angle of repose: {a.mean:.2f} deg +- {a.sem:.2f} (standard error; "
          f"direction-to-direction std {a.std:.2f})")
    print(f"  mean of +x, -x, +y, -y: {a.four_mean:.2f} deg; cone fit: {a.cone:.2f} deg")
    valid = [d for d in a.directions if d["valid"]]
    print(f"  {len(valid)} of {len(a.directions)} directions valid; the study's four:")
    for d in a.directions:
        if d["name"] in ("+x", "-x", "+y", "-y"):
            print(f"    {d['name']:>3}: {d['angle']:.2f} deg" if d["valid"]
                  else f"    {d['name']:>3}: not measured")
    image = (r.image or {}).get("angle") or {}
    if image.get("mean") is not None:
        print(f"  silhouettes: {image['mean']:.2f} deg")
    print(f"  Gaussian bell of the silhouettes: a = {r.bell_a:.1f} mm, c = {r.bell_c:.1f} mm")
    print(f"  pile height {r.height * 1e3:.1f} mm, base radius {r.base_radius * 1e3:.1f} mm")
    for phase in r.phases:
        print(f"  {phase['name']:>6}: {phase['simulated_seconds']:.3f} s simulated, "
              f"{phase['wall_seconds']:.2f} s wall, {phase['steps']} steps"
              + ("" if phase["at_rest"] else ", not at rest"))
    for w in r.warnings:
        print(f"  warning: {w}")
    print(f"  arrays: positions {r.positions.shape} {r.positions.dtype}, "
          f"{int(np.count_nonzero(r.sample_mask))} sample grains of {len(r.radii)}")

    figure = args.out / f"profile-{sc.name}.png"
    plot_profile(r, figure, f"{sc.name}: angle of repose {a.mean:.2f}° ± {a.sem:.2f}°")
    print(f"figure: {figure}")
    if r.folder:
        print(f"run folder: {r.folder}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
