#!/usr/bin/python3
"""What still moves in a pile at the end of a run (physics.md 3.5, the evidence on chatter).

Reads a run folder written with VTK frames (`--set output.vtk_interval=...`): the last frame's
particles, and the frame before it. For the grains faster than the rest speed it prints how
many there are, their speed and spin, the spin against one step's chatter of a constant rolling
torque (dw = sum over contacts of mu_r R* Fn, times dt / I), their contacts and the normal force
they carry against the pile's, the translational against the rotational energy, and how far
they moved between the two frames against their speed times the frames' interval (a ratio near
1 is a steady creep or flow, near 0 a motion that goes back and forth), how much of their caps
the RVD torques (E19) apply, and for contacts of two moving grains the gear index
|(w_i + w_j)_t| / (|w_i,t| + |w_j,t|): 0 for neighbours that roll on each other like gears, which
RVD does not brake, 1 for neighbours that turn together.

    bench/what-moves.py RUN_DIR [--rest-speed 1e-3] [--json OUT]
"""
import argparse
import json
import math
import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np


def frames(run):
    pvd = ET.parse(run / "particles.pvd").getroot()
    return [(float(d.get("timestep")), run / d.get("file")) for d in pvd.iter("DataSet")]


def read_vtp(path):
    root = ET.parse(path).getroot()
    out = {}
    for a in root.iter("DataArray"):
        name = a.get("Name")
        if name is None:
            continue
        n = int(a.get("NumberOfComponents", "1"))
        v = np.array(a.text.split(), dtype=float)
        out[name] = v.reshape(-1, n) if n > 1 else v
    return out


def effective(scenario):
    """E*, the pair mu_r, by material name pair."""
    mats = scenario["materials"]
    def e_star(a, b):
        ea, na = mats[a]["youngs_modulus"], mats[a]["poisson_ratio"]
        eb, nb = mats[b]["youngs_modulus"], mats[b]["poisson_ratio"]
        return 1.0 / ((1 - na * na) / ea + (1 - nb * nb) / eb)
    return e_star, scenario["pairs"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--rest-speed", type=float, default=1e-3)
    ap.add_argument("--json", type=Path)
    a = ap.parse_args()
    result = json.loads((a.run / "result.json").read_text())
    scenario, dt = result["scenario"], result["time_step"]
    fr = frames(a.run)
    if len(fr) < 2:
        sys.exit(f"{a.run}: needs two particle frames or more (output.vtk_interval)")
    (t0, f0), (t1, f1) = fr[-2], fr[-1]
    p0, p1 = read_vtp(f0), read_vtp(f1)
    x, R, v, w = p1["Points"], p1["radius"], p1["velocity"], p1["omega"]
    mat, frozen, ids = p1["material"].astype(int), p1["frozen"].astype(bool), p1["id"].astype(int)
    by_id_before = np.full((ids.max() + 1, 3), np.nan)
    by_id_before[p0["id"].astype(int)] = p0["Points"]
    x_before = by_id_before[ids]  # the same grain in the frame before
    # The frames number the materials; final.csv names each particle's (by id).
    by_id = {}
    for line in (a.run / "final.csv").read_text().splitlines()[1:]:
        f = line.split(",")
        by_id[int(f[0])] = f[5]
    names = {}
    for m, i in zip(mat, ids):
        names.setdefault(m, by_id[i])
    e_star, pairs = effective(scenario)
    rho = np.array([scenario["materials"][names[m]]["density"] for m in mat])
    mass = 4.0 / 3.0 * math.pi * R**3 * rho
    inertia = 0.4 * mass * R**2

    # Contacts between particles: all pairs within R_i + R_j (blocks of rows, O(N^2)).
    n = len(R)
    coord = np.zeros(n, int)
    fn_sum = np.zeros(n)
    cap_sum = np.zeros(n)
    rvd_sum = np.zeros((n, 3))  # the RVD torques the contacts apply, E19
    gear = []  # per contact of two free grains: |(w_i + w_j)_t| / (|w_i,t| + |w_j,t|), both moving
    for s in range(0, n, 512):
        d = np.linalg.norm(x[s:s + 512, None, :] - x[None, :, :], axis=2)
        overlap = R[s:s + 512, None] + R[None, :] - d
        idx = np.arange(s, min(s + 512, n))
        overlap[np.arange(len(idx)), idx] = 0
        i, j = np.nonzero(overlap > 0)
        gi = idx[i]
        r_eff = R[gi] * R[j] / (R[gi] + R[j])
        es = np.array([e_star(names[mat[p]], names[mat[q]]) for p, q in zip(gi, j)])
        fn = 4.0 / 3.0 * es * np.sqrt(r_eff) * overlap[i, j] ** 1.5
        mu_r = np.array([
            (pairs.get(f"{names[mat[p]]}-{names[mat[q]]}") or pairs.get(f"{names[mat[q]]}-{names[mat[p]]}"))["mu_r"]
            for p, q in zip(gi, j)])
        np.add.at(coord, gi, 1)
        np.add.at(fn_sum, gi, fn)
        np.add.at(cap_sum, gi, mu_r * r_eff * fn)
        nrm = (x[j] - x[gi]) / np.linalg.norm(x[j] - x[gi], axis=1)[:, None]
        def tang(a):
            return a - np.sum(a * nrm, axis=1)[:, None] * nrm
        wsum = tang(w[gi] + w[j])
        mag = np.linalg.norm(wsum, axis=1)
        unit = wsum / np.maximum(mag, 1e-300)[:, None]
        np.add.at(rvd_sum, gi, -(mu_r * r_eff * fn)[:, None] * unit * (mag > 1e-12)[:, None])
        both = ~frozen[gi] & ~frozen[j] & (np.linalg.norm(v[gi], axis=1) > a.rest_speed) & \
            (np.linalg.norm(v[j], axis=1) > a.rest_speed)
        den = np.linalg.norm(tang(w[gi]), axis=1) + np.linalg.norm(tang(w[j]), axis=1)
        gear.extend((mag / np.maximum(den, 1e-300))[both & (den > 0)].tolist())

    free = ~frozen
    speed, spin = np.linalg.norm(v, axis=1), np.linalg.norm(w, axis=1)
    moving = free & (speed > a.rest_speed)
    chatter = cap_sum * dt / inertia
    moved = np.linalg.norm(x - x_before, axis=1)
    interval = t1 - t0
    e_trans = 0.5 * mass * speed**2
    e_rot = 0.5 * inertia * spin**2
    top = x[free, 2].max()

    def pct(q, sel):
        return [float(np.percentile(q[sel], p)) for p in (10, 50, 90)] if sel.any() else []

    report = {
        "run": str(a.run), "time": t1, "frame_interval": interval, "dt": dt,
        "free": int(free.sum()), "moving": int(moving.sum()),
        "speed_p10_50_90": pct(speed, moving),
        "spin_p10_50_90": pct(spin, moving),
        "spin_over_chatter_p10_50_90": pct(spin / np.maximum(chatter, 1e-300), moving),
        "spin_R_over_speed_p10_50_90": pct(spin * R / np.maximum(speed, 1e-300), moving),
        "contacts_moving_p10_50_90": pct(coord.astype(float), moving),
        "contacts_all_p10_50_90": pct(coord.astype(float), free),
        "fn_over_weight_moving_p10_50_90": pct(fn_sum / (mass * 9.81), moving),
        "fn_over_weight_all_p10_50_90": pct(fn_sum / (mass * 9.81), free),
        "depth_below_top_moving_p10_50_90_in_d": pct((top - x[:, 2]) / (2 * R), moving),
        "rvd_torque_over_cap_moving_p10_50_90": pct(np.linalg.norm(rvd_sum, axis=1) / np.maximum(cap_sum, 1e-300), moving & (cap_sum > 0)),
        "rvd_torque_over_cap_all_p10_50_90": pct(np.linalg.norm(rvd_sum, axis=1) / np.maximum(cap_sum, 1e-300), free & (cap_sum > 0) & (spin > 0)),
        "gear_index_moving_pairs_p10_50_90": [float(np.percentile(gear, q)) for q in (10, 50, 90)] if gear else [],
        "moving_pairs": len(gear),
        "energy_translational_J": float(e_trans[free].sum()),
        "energy_rotational_J": float(e_rot[free].sum()),
        "moved_over_speed_times_interval_p10_50_90": pct(moved / np.maximum(speed * interval, 1e-300), moving),
    }
    for k, val in report.items():
        print(f"{k:45s} {val if not isinstance(val, list) else ' '.join(f'{u:.3g}' for u in val)}")
    if a.json:
        a.json.write_text(json.dumps(report, indent=1))


if __name__ == "__main__":
    main()
