#!/usr/bin/python3
"""Orientation of the b chains and the PE chains of a run's stick snapshots (paper, Fig. 5).

The paper sees chains of high betweenness lying horizontal (along the shear, x) and chains of
high potential energy lying diagonal (the force chains of a sheared layer). Here a chain is the
set of contacts between two grains both in the top `--top` share (10%) of b, or of PE; its
orientation is the principal direction of the x-y fabric tensor F = <n n^T> of those contacts
(n the unit branch vector in the x-y plane, x periodic), as an angle from x in [0, 180) degrees,
with its anisotropy (l1 - l2)/(l1 + l2); all contacts are the reference. The decision rules are
in docs/reproduction.md. Usage:

    scripts/chain_orientation.py -w W [--run LABEL] [--snapshots 20] [--after-strain 0.3]

Reads the workdir with python/gsx_reader.py (pandas, numpy); writes a table to stdout.
"""
import argparse
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "python"))
import gsx_reader  # noqa: E402


def fabric(dx: np.ndarray, dy: np.ndarray) -> tuple[float, float, int]:
    """Principal angle from x (degrees, [0, 180)) and anisotropy of the branch vectors."""
    if len(dx) == 0:
        return math.nan, math.nan, 0
    length = np.hypot(dx, dy)
    nx, ny = dx / length, dy / length
    fxx, fyy, fxy = np.mean(nx * nx), np.mean(ny * ny), np.mean(nx * ny)
    angle = 0.5 * math.degrees(math.atan2(2 * fxy, fxx - fyy)) % 180.0
    spread = math.hypot(fxx - fyy, 2 * fxy)
    return angle, spread / (fxx + fyy), len(dx)


def stick_snapshots(wd: gsx_reader.Workdir, run: str | None, count: int,
                    after_strain: float) -> list[tuple[str, int]]:
    """`count` snapshots evenly spread over those after the strain, 50 us or more from a slip."""
    network = wd.network_measures(run)
    events = wd.slip_events(run)
    runs = wd.runs()
    chosen = []
    for label, rows in network.groupby("run_label"):
        h = runs.loc[runs["run_label"] == label, "ly"].iloc[0]
        slips = events[events["run_label"] == label]
        quiet = [
            (snapshot, t) for snapshot, t, u in
            zip(rows["snapshot"], rows["time"], rows["shear_displacement"])
            if u >= after_strain * h and not ((slips["t_start"] - 50e-6 <= t) &
                                              (t <= slips["t_end"] + 50e-6)).any()]
        picks = np.linspace(0, len(quiet) - 1, min(count, len(quiet))).round().astype(int)
        chosen += [(label, int(quiet[k][0])) for k in sorted(set(picks))]
    return chosen


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("-w", "--workdir", required=True)
    parser.add_argument("--run")
    parser.add_argument("--snapshots", type=int, default=20)
    parser.add_argument("--after-strain", type=float, default=0.3)
    parser.add_argument("--top", type=float, default=0.1)
    args = parser.parse_args()
    wd = gsx_reader.Workdir(args.workdir)
    runs = wd.runs()
    print("run\tsnapshot\tchain\tcontacts\tangle_deg\tanisotropy")
    for label, index in stick_snapshots(wd, args.run, args.snapshots, args.after_strain):
        lx = runs.loc[runs["run_label"] == label, "lx"].iloc[0]
        snap = wd.snapshot(label, index)
        grains = snap.grains.set_index("particle")
        gouge = grains[grains["body"] == -1]
        c = snap.contacts
        c = c[c["i"].isin(gouge.index) & c["j"].isin(gouge.index)]
        xi, xj = grains.loc[c["i"], "x"].to_numpy(), grains.loc[c["j"], "x"].to_numpy()
        dx = xj - xi
        dx -= lx * np.round(dx / lx)  # periodic in x
        dy = grains.loc[c["j"], "y"].to_numpy() - grains.loc[c["i"], "y"].to_numpy()
        for chain, column in (("all", None), ("b", "b"), ("pe", "pe")):
            if column is None:
                keep = np.ones(len(c), dtype=bool)
            else:
                top = set(gouge.index[gouge[column] >= gouge[column].quantile(1 - args.top)])
                keep = c["i"].isin(top).to_numpy() & c["j"].isin(top).to_numpy()
            angle, anisotropy, n = fabric(dx[keep], dy[keep])
            print(f"{label}\t{index}\t{chain}\t{n}\t{angle:.1f}\t{anisotropy:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
