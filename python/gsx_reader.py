"""Read a gsx workdir from Python: runs, time series, network measures, slip events and snapshots
as pandas DataFrames, straight from ``W/gsx.sqlite`` and the stage directories.

    import sys; sys.path.insert(0, "python")   # from the gsx source tree
    from gsx_reader import Workdir

    wd = Workdir("runs/quickstart")
    wd.runs()                                  # one row per run, parameters as columns
    ts = wd.time_series("base")                # μ, h, z̄, ... against time
    s = wd.snapshot("base", 12)                # grains and contacts of snapshot 12
    wd.query("SELECT count(*) AS n FROM slip_events")

Columns and units are those of the database (SI; results_schema/README.md). The database is
opened read-only and nothing is written next to it: no -wal, -shm or -journal file (see
``Workdir.in_use``). Only the standard library, numpy and pandas are needed. Guide:
docs/python.md.
"""

from __future__ import annotations

import difflib
import hashlib
import io
import json
import os
import sqlite3
import urllib.parse
import warnings
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterator, Mapping, Sequence, Union

try:
    import numpy as np
    import pandas as pd
except ImportError as error:  # pragma: no cover - depends on the machine
    raise ImportError(
        "gsx_reader needs numpy and pandas (" + str(error) + "): on Debian "
        "`apt-get install python3-pandas`, elsewhere `pip install pandas`"
    ) from error

try:
    import fcntl
except ImportError:  # pragma: no cover - Windows has no flock; a workdir counts as not in use
    fcntl = None  # type: ignore[assignment]

__all__ = ["Workdir", "Snapshot", "read_snapshot_file", "SCHEMA_VERSION"]

# The newest migration of results_schema/migrations/ this reader knows; a newer database is still
# read, with a warning (migrations so far have added columns and tables and redefined views).
SCHEMA_VERSION = 7

DATABASE_NAME = "gsx.sqlite"
LOCK_NAME = "gsx.lock"

# A run: its run_label (str) or its run_id (int).
RunKey = Union[str, int]

# Columns of the snapshot format (pipeline/layer/snapshot_file.hpp, docs/layer.md), by version.
_GRAIN_COLUMNS = {
    1: ["x", "y", "z", "radius", "body"],
    2: ["x", "y", "z", "radius", "body", "vx", "vy", "vz", "wx", "wy", "wz"],
}
_CONTACT_COLUMNS = {
    1: ["i", "j", "fn", "ft", "kn", "kt"],
    2: ["i", "j", "overlap", "fn", "ft", "kn", "kt"],
}

# Stage roles of a run (run_stages.role): "shear/<segment>", "analyze/<segment>", "consolidate",
# "events"; a run imported from LIGGGHTS has "import" in place of its shear segments. Rows of
# several segments are put in segment order, the consolidation first.
_SHEAR_ROLES = "(rs.role LIKE 'shear/%' OR rs.role = 'import')"
_SEGMENT_ORDER = (
    "CASE WHEN rs.role = 'consolidate' THEN -1 "
    "ELSE CAST(substr(rs.role, instr(rs.role, '/') + 1) AS INTEGER) END"
)

# An experiment row is the current version of its name: the one run last.
_CURRENT = ("(e.experiment_id = (SELECT e2.experiment_id FROM experiments e2 "
            "WHERE e2.name = e.name ORDER BY e2.last_run_at DESC, e2.experiment_id DESC "
            "LIMIT 1))")


@dataclass
class Snapshot:
    """One snapshot of a sheared layer, as the shear stage wrote it.

    Attributes:
        path: the snapshot file.
        version: version of the snapshot format (1 or 2).
        step: timestep index of the engine.
        time: s since the start of shear, as ``network_measures.time``; None when the file was
            read on its own (``read_snapshot_file``) or its segment.json is missing.
        engine_time: s, the engine's clock as the file gives it (since packing).
        shear_displacement: m, top plate in x since the start of shear.
        grain_count: number of gouge grains (they come first; the plates' grains follow).
        grains: one row per particle: ``particle`` (id = line number from 0), x, y, z, radius (m),
            ``body`` (-1 gouge grain, 0 bottom plate, 1 top plate), and in version 2 vx, vy, vz
            (m/s), wx, wy, wz (rad/s). From ``Workdir.snapshot`` with ``measures=True`` and an
            analysed snapshot also ``b`` (normalised betweenness), ``z_contacts`` (coordination
            number) and ``pe`` (J): the analyze stage's values, missing (NaN) for plate grains.
        contacts: one row per grain-grain and grain-plate contact: i, j (particle ids), overlap
            (m, version 2 only), fn, ft (N), kn, kt (N/m). The z walls' contacts are not in it.
    """

    path: Path
    version: int
    step: int
    time: float | None
    engine_time: float
    shear_displacement: float
    grain_count: int
    grains: pd.DataFrame
    contacts: pd.DataFrame

    @property
    def gouge(self) -> pd.DataFrame:
        """The gouge grains only (``body == -1``), the nodes of the contact network."""
        return self.grains[self.grains["body"] == -1]


def read_snapshot_file(path: str | os.PathLike[str],
                       expected_sha256: str | None = None) -> Snapshot:
    """Reads a gsx snapshot file (``snapshots/snapshot_<k>.tsv``, versions 1 and 2).

    Works on any such file, also those of a ``gsx simulate`` layer scene. With
    ``expected_sha256`` the file's bytes are checked against it first. Raises ValueError naming
    the file when it is missing, damaged (SHA-256), not a snapshot or truncated.
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as error:
        raise ValueError(f"cannot read snapshot {path}: {error.strerror}") from error
    _check_sha256(path, data, expected_sha256)
    lines = data.decode("utf-8", errors="replace").splitlines()
    header = lines[0].split() if lines else []
    if len(header) != 8 or header[0] != "gsx-snapshot" or header[1] not in ("1", "2"):
        raise ValueError(f"{path} is not a gsx snapshot (versions 1 and 2)")
    try:
        version, step, grain_count, particles, contacts = (
            int(header[k]) for k in (1, 2, 5, 6, 7))
        engine_time, shear_displacement = float(header[3]), float(header[4])
    except ValueError as error:
        raise ValueError(f"{path}: malformed header line: {lines[0]!r}") from error
    if grain_count > particles:
        raise ValueError(f"{path}: more gouge grains than particles in its header")
    if len(lines) < 1 + particles + contacts:
        raise ValueError(f"{path} is truncated: its header announces {particles} particles and "
                         f"{contacts} contacts, it has {len(lines) - 1} lines after the header")
    grain_columns = _GRAIN_COLUMNS[version]
    contact_columns = _CONTACT_COLUMNS[version]
    grain_values = _numbers(path, lines[1:1 + particles], len(grain_columns), "particle")
    contact_values = _numbers(path, lines[1 + particles:1 + particles + contacts],
                              len(contact_columns), "contact")

    grains = pd.DataFrame(grain_values, columns=grain_columns)
    grains.insert(0, "particle", np.arange(particles, dtype=np.int64))
    grains["body"] = grains["body"].astype(np.int64)
    contact_frame = pd.DataFrame(contact_values, columns=contact_columns)
    contact_frame[["i", "j"]] = contact_frame[["i", "j"]].astype(np.int64)
    if len(contact_frame) and int(contact_frame[["i", "j"]].to_numpy().max()) >= particles:
        raise ValueError(f"{path}: a contact names a particle beyond the {particles} listed")
    return Snapshot(path=path, version=version, step=step, time=None, engine_time=engine_time,
                    shear_displacement=shear_displacement, grain_count=grain_count,
                    grains=grains, contacts=contact_frame)


class Workdir:
    """A gsx workdir (the directory that holds gsx.sqlite and stages/), read-only.

    ``run`` arguments take a run_label (``"base"``, ``"loading.confining_stress=1e+06"``) or a
    run_id (int). A workdir can hold several versions of an experiment (it was edited and run
    again) and several experiments: a label means the run of the version run last, as for
    ``gsx report``; a label that several experiments use needs the run_id. ``run=None`` means
    every run of ``runs()``: the runs of each experiment's latest version.

    Every call opens the database afresh, so a Workdir may be kept while gsx runs there and each
    call sees what is committed by then. Raises ValueError (naming the path) when there is no
    such directory, it holds no gsx.sqlite, or that file is not a gsx results database.
    """

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path).expanduser()
        if not self.path.exists():
            raise ValueError(f"no workdir at {self.path}")
        if not self.path.is_dir():
            raise ValueError(f"{self.path} is not a directory; a workdir is the directory that "
                             f"holds {DATABASE_NAME}")
        self.database = self.path / DATABASE_NAME
        if not self.database.is_file():
            raise ValueError(f"{self.path} holds no results database ({DATABASE_NAME}): not a "
                             f"gsx workdir, or no gsx run has started there")
        with self._connect() as db:
            try:
                version = db.execute("PRAGMA user_version").fetchone()[0]
                tables = {name for name, in db.execute(
                    "SELECT name FROM sqlite_master WHERE type IN ('table', 'view')")}
            except sqlite3.DatabaseError as error:
                raise ValueError(f"{self.database} is not a readable SQLite database: "
                                 f"{error}") from error
        missing = sorted({"experiments", "runs", "stages"} - tables)
        if missing:
            raise ValueError(f"{self.database} is not a gsx results database (it has no table "
                             f"{', '.join(missing)}): emptied or damaged, or not written by gsx; "
                             f"gsx run rebuilds it from the stage directories")
        if version > SCHEMA_VERSION:
            warnings.warn(f"{self.database} has schema version {version}, newer than this "
                          f"reader's {SCHEMA_VERSION}; newer columns are read, their meaning "
                          f"is in results_schema/README.md", stacklevel=2)

    def __repr__(self) -> str:
        return f"Workdir({str(self.path)!r})"

    # --- the database ------------------------------------------------------------------------

    def in_use(self) -> bool:
        """True while a gsx run owns the workdir (holds the flock on gsx.lock).

        Then the database may change between calls and is read as any SQLite reader does
        (``mode=ro``), through the running gsx's own -wal and -shm files. Otherwise it is read as
        immutable (``immutable=1``, as ``gsx query`` does): nothing is created beside it, and
        read-only media work.
        """
        if fcntl is None:
            return False
        try:
            fd = os.open(self.path / LOCK_NAME, os.O_RDONLY)
        except OSError:
            return False
        try:
            fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
        except OSError:
            return True
        finally:
            os.close(fd)  # also releases the shared lock, if taken
        return False

    def query(self, sql: str,
              params: Sequence[Any] | Mapping[str, Any] = ()) -> pd.DataFrame:
        """Runs one read-only SQL statement and returns its rows as a DataFrame.

        ``params`` binds ``?`` (a sequence) or ``:name`` (a mapping), as sqlite3 does, e.g. the
        queries of results_schema/queries/ with ``{"experiment": None, "run": "base"}``. SQL that
        writes fails (the connection is read-only) with sqlite3.OperationalError; SQL errors are
        sqlite3 errors.
        """
        with self._connect() as db:
            return _frame(db, sql, params)

    def tables(self) -> list[str]:
        """Names of the tables and views of the database."""
        with self._connect() as db:
            return [row[0] for row in db.execute(
                "SELECT name FROM sqlite_master WHERE type IN ('table', 'view') ORDER BY name")]

    # --- runs and their rows -----------------------------------------------------------------

    def runs(self, all_versions: bool = False) -> pd.DataFrame:
        """One row per run: ``experiment`` (its name), the columns of the runs table (run_id,
        run_label, sample_label, protocol, confining_stress in Pa, normal_force, shear_velocity,
        n_particles, seed, lx, ly, lz, config_json, experiment_id), ``experiment_hash``,
        ``last_run_at`` of the experiment and ``current`` (True for the version of the
        experiment run last). Only current ones unless ``all_versions``; ordered by run_id.

        A parameter outside the columns is in config_json:
        ``json.loads(row.config_json)["material"]["friction"]``.
        """
        sql = (f"SELECT e.name AS experiment, r.*, e.experiment_hash, e.last_run_at, "
               f"{_CURRENT} AS current FROM runs r JOIN experiments e USING (experiment_id)")
        if not all_versions:
            sql += f" WHERE {_CURRENT}"
        with self._connect() as db:
            frame = _numeric_columns(db, "runs", _frame(db, sql + " ORDER BY r.run_id"))
        frame["current"] = frame["current"].astype(bool)
        return frame

    def time_series(self, run: RunKey | None = None,
                    consolidation: bool = False) -> pd.DataFrame:
        """The time series (table time_series) of one run, or of every run for ``run=None``.

        Each row: ``experiment``, run_id, run_label, sample_label, protocol, confining_stress
        (Pa), ``role`` (the run's stage: ``shear/<segment>``, ``consolidate``, or ``import`` for
        a run imported from LIGGGHTS), then the table's columns: stage_key, step, time (s since the start of shear), shear_displacement (m), mu
        (τ/σ), normal_stress, shear_stress (Pa), thickness (m), porosity, z_mean, kinetic_energy
        (J), inertial_number, phase, drive_displacement (m), shear_force, normal_force (N),
        plate_velocity_x, plate_velocity_y (m/s), force_ratio. Ordered by run, segment and step.
        Shear rows only, unless ``consolidation``: then the consolidation's rows come first,
        their time since the start of loading (``phase`` compressing or settling).
        """
        roles = _SHEAR_ROLES
        if consolidation:
            roles = f"({_SHEAR_ROLES} OR rs.role = 'consolidate')"
        return self._run_rows("time_series", roles, "t.step", run)

    def network_measures(self, run: RunKey | None = None) -> pd.DataFrame:
        """The contact-network measures of every analysed snapshot (table network_measures).

        Each row: experiment, run_id, run_label, sample_label, protocol, confining_stress, role
        (``analyze/<segment>``), then stage_key, snapshot (index within the run, as in
        ``snapshot``), step,
        time (s since the start of shear), shear_displacement, nodes, contacts, b_mean, b_max,
        b_p50, b_p90, b_p99 (b normalised as networkx ``normalized=True``), z_mean,
        rattler_fraction, components, largest_component, mean_path_length (hops),
        connected_fraction and b_mean_giant (b-bar in parts: b_mean = connected_fraction x
        (mean_path_length - 1)/(nodes - 2)), z_bulk, bulk_grains, z_load_bearing, z_non_rattler
        (NaN in a workdir of an older gsx), pe_total (J), b_ccdf_json (text: ``json.loads`` gives ``[[threshold, fraction], ...]``).
        """
        return self._run_rows("network_measures", "rs.role LIKE 'analyze/%'", "t.snapshot", run)

    def slip_events(self, run: RunKey | None = None) -> pd.DataFrame:
        """The slip events of a run, or of every run (table slip_events).

        Each row: experiment, run_id, run_label, sample_label, protocol, confining_stress, role
        (``events``), then stage_key, event_index, t_start, t_end (s), mu_before, mu_after,
        mu_drop, b_mean_before, b_mean_peak, duration (s), thickness_change (m), z_mean_change,
        b_peak_delay (s), b_peak_robust_z, b_peak_above_stick (1, 0, or NaN when untested),
        event_class (major, intermediate, micro: analysis.major_mu_drop and micro_mu_drop).
        """
        return self._run_rows("slip_events", "rs.role = 'events'", "t.event_index", run)

    def slip_statistics(self, run: RunKey | None = None) -> pd.DataFrame:
        """One row of slip statistics per run (table slip_statistics, schema version 4 on).

        Each row: experiment, run_id, run_label, sample_label, protocol, confining_stress, role,
        then stage_key, events, peak_above_stick_fraction, mean_mu_drop, b_slip_rate_r, b_slip_rate_lag
        (s), mean_normal_stress (Pa, the stress carried), mean_mu.
        """
        return self._run_rows("slip_statistics", "rs.role = 'events'", "t.stage_key", run)

    def epoch_statistics(self, run: RunKey | None = None) -> pd.DataFrame:
        """The superposed-epoch test per event class and signal (table epoch_statistics).

        Each row: the run's columns, then event_class (major, intermediate, micro, all), signal
        (b_mean, ln_path, ln_connected, z_mean, z_bulk, z_load_bearing, z_non_rattler,
        thickness, mu), events, scored, positive, fraction (S > 0) with fraction_lo/hi (Wilson
        95%), the same at random stick times (null_scored, null_positive, null_fraction,
        null_lo, null_hi), noise (signal units), mean_s_scaled, mean_step, mean_dip with their
        bootstrap bands (*_lo, *_hi), null_mean_dip, mean_recovery.
        """
        return self._run_rows("epoch_statistics", "rs.role = 'events'",
                              "t.event_class, t.signal", run)

    def epoch_profiles(self, run: RunKey | None = None) -> pd.DataFrame:
        """Stacked profiles around slips (table epoch_profiles): per event_class, signal and
        alignment (``time``: center in s from the slip's start; ``normalised``: in units of the
        slip's duration), bin, center, mean of (signal - its W- mean), lo, hi (bootstrap 95%
        band over events), events."""
        return self._run_rows("epoch_profiles", "rs.role = 'events'",
                              "t.event_class, t.signal, t.alignment, t.bin", run)

    def slip_event_scores(self, run: RunKey | None = None) -> pd.DataFrame:
        """Per event and signal (table slip_event_scores): s, s_scaled, step, dip, recovery."""
        return self._run_rows("slip_event_scores", "rs.role = 'events'",
                              "t.event_index, t.signal", run)

    def stick_trends(self, run: RunKey | None = None) -> pd.DataFrame:
        """The stick phase pooled (table stick_trends): per signal, sticks, samples, mean,
        slope per unit phase and its bootstrap 95% band over cycles (slope_lo, slope_hi)."""
        return self._run_rows("stick_trends", "rs.role = 'events'", "t.signal", run)

    def precursor_skill(self, run: RunKey | None = None) -> pd.DataFrame:
        """b-bar as a warning of a major slip (table precursor_skill): per score (b_detrended,
        b_slope, ln_path; baselines mu, thickness, time_since_slip) and horizon (s): positives,
        negatives, auc with auc_lo/hi, threshold, targets, warned, median_lead, lead_q1, lead_q3
        (s), auc_mu, auc_with_mu, delta_auc with delta_lo/hi (NaN for mu itself)."""
        return self._run_rows("precursor_skill", "rs.role = 'events'",
                              "t.score, t.horizon", run)

    def precursor_roc(self, run: RunKey | None = None) -> pd.DataFrame:
        """The ROC curves (table precursor_roc): per score and horizon, point,
        false_positive_rate, true_positive_rate, threshold."""
        return self._run_rows("precursor_roc", "rs.role = 'events'",
                              "t.score, t.horizon, t.point", run)

    def particle_snapshots(self, run: RunKey | None = None) -> pd.DataFrame:
        """The analyze stages' per-particle files (table particle_snapshots), one per snapshot.

        Each row: experiment, run_id, run_label, sample_label, protocol, confining_stress, role,
        then stage_key, snapshot, path (relative to the stage directory), sha256, particles
        (gouge grains in the file), and ``file``: the file's full path. The file is tab-separated:
        particle, x, y, z, radius, b, z_contacts, pe; ``snapshot(run, k)`` joins it to the
        snapshot's grains.
        """
        frame = self._run_rows("particle_snapshots", "rs.role LIKE 'analyze/%'", "t.snapshot",
                               run)
        frame["file"] = [str(self._stage_file(key, rel))
                         for key, rel in zip(frame["stage_key"], frame["path"])]
        frame["present"] = [os.path.exists(f) for f in frame["file"]]
        return frame

    def snapshots(self, run: RunKey | None = None) -> pd.DataFrame:
        """The snapshot files the shear stages wrote (table artifacts), one row per snapshot.

        Each row: run_id, run_label, role (``shear/<segment>``), snapshot (index within the
        run), stage_key, path (relative to the stage directory), sha256, bytes, file (full
        path), present (False once pruned: a workdir with ``execution.prune_snapshots`` deletes
        a segment's snapshots after its analysis; the measures stay in ``network``). Read one
        with ``snapshot(run, k)``.
        """
        with self._connect() as db:
            ids = self._run_ids(db, run)
            frame = _frame(
                db,
                "SELECT r.run_id, r.run_label, rs.role, a.stage_key, a.path, a.sha256, a.bytes "
                f"FROM runs r JOIN run_stages rs ON rs.run_id = r.run_id AND {_SHEAR_ROLES} "
                "JOIN artifacts a ON a.stage_key = rs.stage_key "
                "WHERE a.path GLOB 'snapshots/snapshot_*.tsv' "
                f"AND r.run_id IN ({_marks(ids)}) ORDER BY r.run_id, a.path", ids)
        frame.insert(3, "snapshot",
                     frame["path"].str.extract(r"snapshot_(\d+)\.tsv$")[0].astype(np.int64))
        frame["file"] = [str(self._stage_file(key, rel))
                         for key, rel in zip(frame["stage_key"], frame["path"])]
        frame["present"] = [os.path.exists(f) for f in frame["file"]]
        return frame

    def snapshot(self, run: RunKey, index: int, measures: bool = True,
                 verify: bool = True) -> Snapshot:
        """Reads snapshot ``index`` of a run from its shear stage's directory.

        The file is the one the artifacts table records (``snapshots/snapshot_<index>.tsv`` of
        the run's shear stage), checked against its recorded SHA-256 unless ``verify=False``.
        With ``measures`` and an analysed snapshot, the grains get the analyze stage's b,
        z_contacts and pe (see ``Snapshot``). Raises ValueError naming the run and the file when
        the run has no such snapshot, the file is missing or its bytes do not match.
        """
        index = int(index)
        name = f"snapshots/snapshot_{index:06d}.tsv"
        with self._connect() as db:
            run_id = self._run_ids(db, run, single=True)[0]
            found = db.execute(
                "SELECT a.stage_key, a.sha256 FROM run_stages rs JOIN artifacts a "
                f"ON a.stage_key = rs.stage_key WHERE rs.run_id = ? AND {_SHEAR_ROLES} "
                "AND a.path = ?", (run_id, name)).fetchone()
            particle_file = None
            if measures and self._has_table(db, "particle_snapshots"):
                particle_file = db.execute(
                    "SELECT ps.stage_key, ps.path, ps.sha256 FROM run_stages rs "
                    "JOIN particle_snapshots ps ON ps.stage_key = rs.stage_key "
                    "WHERE rs.run_id = ? AND rs.role LIKE 'analyze/%' AND ps.snapshot = ?",
                    (run_id, index)).fetchone()
        if found is None:
            listed = self.snapshots(run_id)["snapshot"].tolist()
            has = (f"it has snapshots {listed[0]} to {listed[-1]}" if listed
                   else "it has none (did its shear write snapshots, outputs.snapshot_interval?)")
            raise ValueError(f"run {run!r} of {self.path} has no snapshot {index}; {has}")
        stage_key, sha256 = found
        file = self._stage_file(stage_key, name)
        if not file.exists() and self._pruned(stage_key, name):
            raise ValueError(
                f"snapshot {index} of run {run!r} ({file}) was pruned once analysed "
                "(execution.prune_snapshots); its measures are in network(), and gsx run "
                "recomputes the file when an analysis that needs it is pending")
        snapshot = read_snapshot_file(file, sha256 if verify else None)
        start = self._shear_start_time(stage_key)
        if start is not None:
            snapshot.time = snapshot.engine_time - start
        if particle_file is not None:
            key, rel, sha = particle_file
            snapshot.grains = _join_measures(snapshot.grains, self._stage_file(key, rel),
                                             sha if verify else None)
        return snapshot

    # --- helpers -----------------------------------------------------------------------------

    @contextmanager
    def _connect(self) -> Iterator[sqlite3.Connection]:
        # A fresh connection per call, its mode chosen for the state of the workdir now:
        # immutable when no gsx run owns it, so that SQLite creates no -wal or -shm file.
        path = urllib.parse.quote(str(self.database.resolve()))
        uri = f"file:{path}?mode=ro"
        if not self.in_use() and not self._wal_left_behind():
            uri += "&immutable=1"
        try:
            db = sqlite3.connect(uri, uri=True, timeout=10.0)
        except sqlite3.Error as error:
            raise ValueError(f"cannot open {self.database}: {error}") from error
        if hasattr(db, "setlimit"):  # Python 3.11: no ATTACH or VACUUM INTO, which write files
            db.setlimit(sqlite3.SQLITE_LIMIT_ATTACHED, 0)
        try:
            yield db
        finally:
            db.close()

    def _wal_left_behind(self) -> bool:
        # A run that ended without folding its WAL into the database (it was killed, or a reader
        # kept the file open as it closed) leaves commits in gsx.sqlite-wal that an immutable
        # reader would not see. They are read through the -wal and -shm files when both exist;
        # without the -shm, SQLite would have to create it, so they are left out, with a warning.
        wal = self.database.with_name(DATABASE_NAME + "-wal")
        if not wal.is_file() or wal.stat().st_size == 0:
            return False
        if self.database.with_name(DATABASE_NAME + "-shm").is_file():
            return True
        warnings.warn(f"{wal} holds commits that cannot be read without creating "
                      f"{DATABASE_NAME}-shm; they are left out until a gsx run folds them in",
                      stacklevel=4)
        return False

    def _has_table(self, db: sqlite3.Connection, name: str) -> bool:
        return db.execute("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?",
                          (name,)).fetchone() is not None

    def _run_ids(self, db: sqlite3.Connection, run: RunKey | None,
                 single: bool = False) -> list[int]:
        """run_ids that ``run`` names: a run_id, a label (see the class), or None for all."""
        if run is None and not single:
            return [row[0] for row in db.execute(
                f"SELECT r.run_id FROM runs r JOIN experiments e USING (experiment_id) "
                f"WHERE {_CURRENT} ORDER BY r.run_id")]
        if isinstance(run, (int, np.integer)) and not isinstance(run, bool):
            if db.execute("SELECT 1 FROM runs WHERE run_id = ?", (int(run),)).fetchone():
                return [int(run)]
            known = [row[0] for row in db.execute("SELECT run_id FROM runs ORDER BY run_id")]
            raise ValueError(f"no run with run_id {run} in {self.path}; run_ids: "
                             f"{', '.join(map(str, known)) or 'none'}")
        if not isinstance(run, str):
            raise ValueError(f"a run is a run_label (str) or a run_id (int), not {run!r}")
        rows = db.execute(
            f"SELECT r.run_id, e.name, {_CURRENT} FROM runs r JOIN experiments e "
            f"USING (experiment_id) WHERE r.run_label = ? "
            f"ORDER BY e.last_run_at DESC, e.experiment_id DESC", (run,)).fetchall()
        current = [row for row in rows if row[2]]
        if len(current) > 1:
            named = ", ".join(f"run_id {row[0]} of {row[1]}" for row in current)
            raise ValueError(f"run label {run!r} in {self.path} is a run of several experiments "
                             f"({named}); give the run_id")
        if current or rows:
            return [(current or rows)[0][0]]
        labels = sorted({row[0] for row in db.execute("SELECT run_label FROM runs")})
        close = difflib.get_close_matches(run, labels, n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise ValueError(f"no run labelled {run!r} in {self.path}{hint} (runs: "
                         f"{', '.join(labels) or 'none'})")

    def _run_rows(self, table: str, roles: str, order: str,
                  run: RunKey | None) -> pd.DataFrame:
        """Rows of a results table joined to the runs whose stages (of ``roles``) made them."""
        with self._connect() as db:
            if not self._has_table(db, table):
                version = db.execute("PRAGMA user_version").fetchone()[0]
                raise ValueError(f"{self.database} (schema version {version}) has no table "
                                 f"{table}; a newer gsx run there adds it")
            ids = self._run_ids(db, run)
            frame = _frame(
                db,
                "SELECT e.name AS experiment, r.run_id, r.run_label, r.sample_label, "
                "r.protocol, r.confining_stress, rs.role, t.* "
                "FROM experiments e JOIN runs r ON r.experiment_id = e.experiment_id "
                f"JOIN run_stages rs ON rs.run_id = r.run_id AND {roles} "
                f"JOIN {table} t ON t.stage_key = rs.stage_key "
                f"WHERE r.run_id IN ({_marks(ids)}) "
                f"ORDER BY r.run_id, {_SEGMENT_ORDER}, {order}", ids)
            return _numeric_columns(db, table, frame)

    def _pruned(self, stage_key: str, relative: str) -> bool:
        # The stage's manifest marks the artifacts the orchestrator deleted (stages/manifest.hpp).
        try:
            manifest = json.loads(self._stage_file(stage_key, "manifest.json").read_text())
        except (OSError, ValueError):
            return False
        return any(a.get("path") == relative and a.get("pruned") for a in manifest.get("artifacts", []))

    def _stage_file(self, stage_key: str, relative: str) -> Path:
        return self.path / "stages" / stage_key / relative

    def _shear_start_time(self, stage_key: str) -> float | None:
        # The engine time at which shear began, from the shear stage's segment.json.
        try:
            segment = json.loads(self._stage_file(stage_key, "segment.json").read_text())
            return float(segment["shear_start_time"])
        except (OSError, ValueError, KeyError, TypeError):
            return None


def _marks(values: Sequence[Any]) -> str:
    return ", ".join("?" * len(values)) or "NULL"


def _frame(db: sqlite3.Connection, sql: str,
           params: Sequence[Any] | Mapping[str, Any] = ()) -> pd.DataFrame:
    # sqlite3 itself rather than pandas.read_sql_query, so that errors stay sqlite3's own.
    cursor = db.execute(sql, params)
    if cursor.description is None:
        return pd.DataFrame()
    columns = [d[0] for d in cursor.description]
    return pd.DataFrame.from_records(cursor.fetchall(), columns=columns, coerce_float=True)


def _numeric_columns(db: sqlite3.Connection, table: str, frame: pd.DataFrame) -> pd.DataFrame:
    # Columns the schema declares REAL or INTEGER as numbers even when every value is NULL
    # (pandas would leave those as objects holding None): NULL is NaN.
    for _, name, declared, *_ in db.execute(f"PRAGMA table_info({table})"):
        numeric = declared.upper() in ("REAL", "INTEGER")
        if numeric and name in frame and frame[name].dtype == object:
            frame[name] = pd.to_numeric(frame[name]).astype(np.float64)
    return frame


def _check_sha256(path: Path, data: bytes, expected: str | None) -> None:
    if expected is None:
        return
    actual = hashlib.sha256(data).hexdigest()
    if actual != expected.lower():
        raise ValueError(f"{path} is damaged: its SHA-256 is {actual}, the database records "
                         f"{expected} (read it anyway with verify=False)")


def _numbers(path: Path, lines: list[str], columns: int, what: str) -> np.ndarray:
    # The rows of one block of a snapshot as a float array of `columns` columns.
    if not lines:
        return np.empty((0, columns))
    try:
        values = np.loadtxt(lines, dtype=np.float64, ndmin=2)
    except ValueError as error:
        raise ValueError(f"{path}: malformed {what} line ({error})") from error
    if values.shape[1] != columns:
        raise ValueError(f"{path}: {what} lines have {values.shape[1]} columns, "
                         f"the format has {columns}")
    return values


def _join_measures(grains: pd.DataFrame, path: Path, sha256: str | None) -> pd.DataFrame:
    # The analyze stage's per-particle b, z_contacts, pe (gouge grains only) joined to grains.
    try:
        data = path.read_bytes()
    except OSError as error:
        raise ValueError(f"cannot read the particle file {path}: {error.strerror}") from error
    _check_sha256(path, data, sha256)
    # round_trip: pandas' default float parser may miss the shortest round-trip digits by an ulp.
    measures = pd.read_csv(io.BytesIO(data), sep="\t", float_precision="round_trip",
                           usecols=["particle", "b", "z_contacts", "pe"])
    joined = grains.merge(measures, on="particle", how="left", validate="one_to_one")
    joined["z_contacts"] = joined["z_contacts"].astype("Int64")  # integers, <NA> for plates
    return joined
