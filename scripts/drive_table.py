#!/usr/bin/python3
"""How the claims statistics move with the drive (issue 24; docs/reproduction.md, "How the
findings change with the drive"): one row per run of a velocity-step experiment, then the verdict
of each pre-written rule, comparing the slowest run with the fastest.

Per run: the drive velocity, the mean inertial number I, the continuation's displacement, its
slip events and major slips (and per mm), the duty cycle (the share of time in slip events), and
for the major slips: the S > 0 fraction of b-bar (Wilson 95%) beside its null, the peaks of the
stacked ln f_conn and ln(l - 1) through the slip (bootstrap 95%), the share of the ln b-bar peak
that ln(l - 1) carries (its interval from the two peaks' bounds combined: conservative, not a
bootstrap of the ratio), z-bar's dip less the null's, b-bar's stick slope, and the precursor AUC of
detrended b-bar at 100 us beside mu's. All from results_schema/queries/drive_series.sql and the
run_epoch_profiles view, for the experiment's newest recording. Usage:

    scripts/drive_table.py -w W [--experiment velocity_steps_scaled]

Writes Markdown to stdout. Reads the database with Python's sqlite3 only.
"""
import argparse
import sqlite3
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
DRIVE_SERIES = HERE.parent / "results_schema" / "queries" / "drive_series.sql"

# The rules' statistics: (name, column, low, high, the direction that goes toward the paper).
RULES = [
    ("major slips' S > 0 fraction of b-bar", "b_fraction", "b_lo", "b_hi", +1),
    ("share of the b-bar peak carried by ln(l - 1)", "path_share", "share_lo", "share_hi", +1),
    ("z-bar's dip less the null's", "z_dip", "z_dip_lo", "z_dip_hi", -1),
    ("b-bar's stick slope", "b_stick_slope", "b_slope_lo", "b_slope_hi", +1),
    ("b-bar's precursor AUC at 100 us", "b_auc", "b_auc_lo", "b_auc_hi", +1),
]


def stacked_peak(db, experiment, run, signal):
    """The largest mean of the stacked signal through the slip (normalised time in [0, 1])."""
    row = db.execute(
        "SELECT p.mean, p.lo, p.hi FROM run_epoch_profiles p "
        "JOIN runs r ON r.run_id = p.run_id "
        "WHERE r.experiment_id = (SELECT experiment_id FROM experiments WHERE name = ?1 "
        "                         ORDER BY last_run_at DESC LIMIT 1) "
        "  AND p.run_label = ?2 AND p.event_class = 'major' AND p.signal = ?3 "
        "  AND p.alignment = 'normalised' AND p.center BETWEEN 0 AND 1 "
        "ORDER BY p.mean DESC LIMIT 1", (experiment, run, signal)).fetchone()
    return tuple(row) if row else (None, None, None)


def number(value, digits=3):
    if value is None:
        return "–"
    return f"{value:.{digits}g}"


def interval(row, column, low, high, digits=3):
    if row.get(column) is None:
        return "–"
    return f"{number(row[column], digits)} [{number(row[low], digits)}, {number(row[high], digits)}]"


def verdict(slow, fast, column, low, high, toward):
    if any(r.get(k) is None for r in (slow, fast) for k in (column, low, high)):
        return "not decided (a statistic is missing)"
    overlap = slow[low] <= fast[high] and fast[low] <= slow[high]
    if overlap:
        return "does not move"
    moved = 1 if slow[column] > fast[column] else -1
    return "moves toward the paper" if moved == toward else "moves away from the paper"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-w", "--workdir", required=True)
    parser.add_argument("--experiment", default="velocity_steps_scaled")
    args = parser.parse_args()
    uri = f"file:{Path(args.workdir) / 'gsx.sqlite'}?mode=ro"
    db = sqlite3.connect(uri, uri=True)
    db.row_factory = sqlite3.Row
    query = DRIVE_SERIES.read_text()
    rows = [dict(r) for r in db.execute(query, {"experiment": args.experiment, "horizon_us": 100})]
    if not rows:
        print(f"no runs of {args.experiment} in {args.workdir}", file=sys.stderr)
        return 1
    for r in rows:
        conn = stacked_peak(db, args.experiment, r["run_label"], "ln_connected")
        path = stacked_peak(db, args.experiment, r["run_label"], "ln_path")
        r["conn_peak"], r["conn_peak_lo"], r["conn_peak_hi"] = conn
        r["path_peak"], r["path_peak_lo"], r["path_peak_hi"] = path
        if None not in conn + path and conn[0] + path[0] > 0:
            r["path_share"] = path[0] / (conn[0] + path[0])
            r["share_lo"] = max(path[1], 0) / (max(path[1], 0) + conn[2])
            r["share_hi"] = path[2] / (path[2] + max(conn[1], 1e-300))
        r["majors_per_mm"] = r["major_events"] / (1e3 * r["displacement"]) if r["displacement"] else None

    print("| v (mm/s) | I | shear (mm) | events | major (per mm) | duty cycle | major S > 0 of b̄ (null) "
          "| ln f_conn peak | ln(ℓ−1) peak | ℓ share | z̄ dip − null | b̄ stick slope | AUC b̄ (μ) |")
    print("|" + "---|" * 13)
    for r in sorted(rows, key=lambda r: -r["shear_velocity"]):
        print(f"| {r['shear_velocity'] * 1e3:g} | {number(r['inertial_number'], 2)} "
              f"| {r['displacement'] * 1e3:.2f} | {r['events']} "
              f"| {r['major_events']} ({number(r['majors_per_mm'], 3)}) | {number(r['duty_cycle'], 2)} "
              f"| {interval(r, 'b_fraction', 'b_lo', 'b_hi', 2)} ({number(r['b_null'], 2)}; "
              f"{r['major_scored'] or 0} scored) "
              f"| {interval(r, 'conn_peak', 'conn_peak_lo', 'conn_peak_hi', 2)} "
              f"| {interval(r, 'path_peak', 'path_peak_lo', 'path_peak_hi', 2)} "
              f"| {interval(r, 'path_share', 'share_lo', 'share_hi', 2)} "
              f"| {interval(r, 'z_dip', 'z_dip_lo', 'z_dip_hi', 2)} "
              f"| {interval(r, 'b_stick_slope', 'b_slope_lo', 'b_slope_hi', 2)} "
              f"| {interval(r, 'b_auc', 'b_auc_lo', 'b_auc_hi', 2)} ({number(r['mu_auc'], 2)}) |")
    fast = max(rows, key=lambda r: r["shear_velocity"])
    slow = min(rows, key=lambda r: r["shear_velocity"])
    print()
    print(f"Slowest ({slow['shear_velocity'] * 1e3:g} mm/s) against fastest "
          f"({fast['shear_velocity'] * 1e3:g} mm/s), by the rules:")
    print()
    for name, column, low, high, toward in RULES:
        print(f"- {name}: {verdict(slow, fast, column, low, high, toward)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
