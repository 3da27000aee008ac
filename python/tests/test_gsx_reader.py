"""Tests of python/gsx_reader.py on workdirs that gsx itself writes.

    GSX_SYNTHETIC=build/release/tests/integration/gsx_synthetic PYTHONPATH=python \\
        python3 -m unittest discover -s python/tests -v

GSX_SYNTHETIC (required; the tests skip without it) is the gsx command line with test-double
stages: a two-run sweep takes seconds. Every value the reader gives is checked against the
database read independently (sqlite3, immutable) and the workdir's listing must be the same
after reading. With GSX_BINARY (the real gsx) and GSX_LAYER_WORKDIR (a finished workdir of a
real layer run: tests/integration/tiny_layer.json in CTest, or experiments/quickstart.json) snapshots are also read from a real run and checked against
`gsx query` and `gsx network --snapshot`.
"""

from __future__ import annotations

import hashlib
import json
import os
import sqlite3
import subprocess
import sys
import tempfile
import time
import unittest
import urllib.parse
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

# The reader first: without pandas, its ImportError says what to install.
from gsx_reader import Workdir, read_snapshot_file  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

QUERIES = Path(__file__).resolve().parents[2] / "results_schema" / "queries"

# A two-run confinement sweep; the synthetic shear writes 50 rows per segment, three segments.
EXPERIMENT = {
    "name": "py",
    "base": {
        "particles": {"count": 300},
        "box": {"lx": "2 mm", "ly": "0.5 mm", "lz": "0.8 mm"},
        "shear": {"velocity": "6 mm/s", "displacement": "0.03 mm",
                  "segment_displacement": "0.01 mm"},
        "outputs": {"sample_interval": "1 us", "snapshot_interval": "0.5 ms"},
    },
    "sweep": {"loading.confining_stress": ["1 MPa", "2 MPa"]},
}
LABELS = ["loading.confining_stress=1e+06", "loading.confining_stress=2e+06"]


def listing(root: Path) -> dict[str, tuple[int, int]]:
    """Every file and directory under root: relative path -> (size, mtime in ns)."""
    found = {}
    for path in sorted(root.rglob("*")):
        stat = path.stat()
        found[str(path.relative_to(root))] = (stat.st_size, stat.st_mtime_ns)
    return found


def independent(workdir: Path) -> sqlite3.Connection:
    """The database opened by sqlite3 alone, immutable (creates nothing), as gsx query does."""
    uri = "file:" + urllib.parse.quote(str((workdir / "gsx.sqlite").resolve())) + "?immutable=1"
    return sqlite3.connect(uri, uri=True)


def column(db: sqlite3.Connection, sql: str, params: tuple = ()) -> list:
    return [row[0] for row in db.execute(sql, params)]


def run_gsx(binary: str, experiment: Path, workdir: Path, **env: str) -> subprocess.Popen:
    return subprocess.Popen(
        [binary, "run", str(experiment), "--workdir", str(workdir), "--jobs", "1",
         "--progress", "log"],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
        env={**os.environ, **env})


def synthetic_binary() -> str:
    binary = os.environ.get("GSX_SYNTHETIC")
    if not binary:
        raise unittest.SkipTest("GSX_SYNTHETIC (the gsx_synthetic test binary) is not set")
    if not Path(binary).is_file():
        raise AssertionError(f"GSX_SYNTHETIC={binary} is not a file")
    return binary


class SyntheticWorkdir:
    """One workdir of EXPERIMENT run by gsx_synthetic, shared by the tests of a class."""

    @classmethod
    def make(cls, directory: Path) -> Path:
        experiment = directory / "py.json"
        experiment.write_text(json.dumps(EXPERIMENT))
        workdir = directory / "W"
        process = run_gsx(synthetic_binary(), experiment, workdir)
        output, _ = process.communicate(timeout=300)
        if process.returncode != 0:
            raise AssertionError(f"gsx_synthetic run failed ({process.returncode}):\n{output}")
        return workdir


class ReadsWorkdirTest(unittest.TestCase):
    """Runs, tables and query on the synthetic workdir, against sqlite3; nothing left behind."""

    @classmethod
    def setUpClass(cls) -> None:
        cls.temporary = tempfile.TemporaryDirectory(prefix="gsx_reader_")
        cls.workdir = SyntheticWorkdir.make(Path(cls.temporary.name))
        cls.before = listing(cls.workdir)
        cls.db = independent(cls.workdir)
        cls.wd = Workdir(cls.workdir)

    @classmethod
    def tearDownClass(cls) -> None:
        cls.db.close()
        cls.temporary.cleanup()

    def tearDown(self) -> None:
        # Reading leaves the workdir as it was: no -wal, -shm or -journal, nothing touched.
        self.assertEqual(listing(self.workdir), self.before)

    def test_runs_are_those_of_the_database(self) -> None:
        runs = self.wd.runs()
        self.assertEqual(runs["run_label"].tolist(), LABELS)
        self.assertEqual(runs["run_id"].tolist(),
                         column(self.db, "SELECT run_id FROM runs ORDER BY run_id"))
        self.assertEqual(runs["confining_stress"].tolist(), [1e6, 2e6])
        self.assertEqual(runs["n_particles"].tolist(), [300, 300])
        self.assertEqual(set(runs["experiment"]), {"py"})
        self.assertTrue(runs["current"].all())
        self.assertEqual(runs["normal_force"].dtype, np.float64)  # NULL throughout: NaN
        self.assertEqual(len(self.wd.runs(all_versions=True)), 2)
        friction = json.loads(runs["config_json"][0])["material"]["friction"]
        self.assertEqual(friction, json.loads(column(
            self.db, "SELECT json_extract(config_json, '$.material') FROM runs "
            "WHERE run_id = 1")[0])["friction"])

    def test_time_series_rows_and_values(self) -> None:
        every = self.wd.time_series()
        self.assertEqual(len(every), column(self.db, "SELECT count(*) FROM run_time_series")[0])
        self.assertEqual(len(every), 300)
        for label in LABELS:
            mine = self.wd.time_series(label)
            theirs = self.db.execute(
                "SELECT step, time, mu, thickness, stage_key FROM run_time_series "
                "WHERE run_label = ? ORDER BY step", (label,)).fetchall()
            self.assertEqual(len(mine), 150)
            self.assertEqual(set(mine["run_label"]), {label})
            self.assertEqual(mine["step"].tolist(), [row[0] for row in theirs])
            self.assertEqual(mine["time"].tolist(), [row[1] for row in theirs])
            self.assertEqual(mine["mu"].tolist(), [row[2] for row in theirs])
            self.assertEqual(mine["thickness"].tolist(), [row[3] for row in theirs])
            self.assertEqual(mine["stage_key"].tolist(), [row[4] for row in theirs])
            self.assertEqual(sorted(set(mine["role"])), ["shear/0", "shear/1", "shear/2"])
        by_id = self.wd.time_series(2)
        pd.testing.assert_frame_equal(by_id, self.wd.time_series(LABELS[1]))
        pd.testing.assert_frame_equal(by_id, self.wd.time_series(np.int64(2)))
        # The synthetic consolidation writes no rows; the option adds none then.
        self.assertEqual(len(self.wd.time_series(consolidation=True)), 300)

    def test_network_measures(self) -> None:
        every = self.wd.network_measures()
        self.assertEqual(len(every), column(self.db, "SELECT count(*) FROM network_measures")[0])
        first = self.wd.network_measures(LABELS[0])
        self.assertEqual(first["snapshot"].tolist(), list(range(15)))
        self.assertEqual(first["b_mean"].tolist(), column(
            self.db, "SELECT b_mean FROM run_network WHERE run_id = 1 ORDER BY snapshot"))
        self.assertTrue(first["pe_total"].isna().all())
        self.assertEqual(first["pe_total"].dtype, np.float64)

    def test_slip_events(self) -> None:
        events = self.wd.slip_events()
        counts = dict(self.db.execute(
            "SELECT run_label, count(*) FROM run_slip_events GROUP BY run_label").fetchall())
        self.assertEqual(events.groupby("run_label").size().to_dict(), counts)
        second = self.wd.slip_events(LABELS[1])
        self.assertEqual(second["mu_drop"].tolist(), column(
            self.db, "SELECT mu_drop FROM run_slip_events WHERE run_id = 2 "
            "ORDER BY event_index"))
        self.assertEqual(second["event_index"].tolist(), list(range(len(second))))
        self.assertTrue(second["b_peak_above_stick"].isna().all())

    def test_tables_without_rows_have_their_columns(self) -> None:
        statistics = self.wd.slip_statistics()
        self.assertEqual(len(statistics), 0)
        self.assertIn("peak_above_stick_fraction", statistics.columns)
        particles = self.wd.particle_snapshots()
        self.assertEqual(len(particles), 0)
        self.assertIn("sha256", particles.columns)
        self.assertEqual(len(self.wd.snapshots()), 0)  # the synthetic shear writes none
        self.assertIn("time_series", self.wd.tables())

    def test_query(self) -> None:
        counted = self.wd.query("SELECT count(*) AS n FROM runs WHERE confining_stress > ?",
                                (1.5e6,))
        self.assertEqual(counted["n"].tolist(), [1])
        named = self.wd.query("SELECT run_id FROM runs WHERE run_label = :run",
                              {"run": LABELS[0]})
        self.assertEqual(named["run_id"].tolist(), [1])
        # A query of results_schema/queries/, its parameters bound by name.
        sql = (QUERIES / "fig2a_friction_and_b.sql").read_text()
        params = {"experiment": None, "run": LABELS[1]}
        mine = self.wd.query(sql, params)
        theirs = self.db.execute(sql, params).fetchall()
        self.assertEqual(len(mine), len(theirs))
        self.assertEqual(mine["value"].tolist(), [row[4] for row in theirs])
        self.assertEqual(set(mine["signal"]), {"mu", "b_mean"})

    def test_query_cannot_write(self) -> None:
        for sql in ("DELETE FROM runs", "UPDATE runs SET seed = 7",
                    "CREATE TABLE x (a)", "ATTACH DATABASE ':memory:' AS other"):
            with self.subTest(sql=sql), self.assertRaises(sqlite3.OperationalError):
                self.wd.query(sql)
        with self.assertRaises(sqlite3.Error):
            self.wd.query("SELECT 1; DELETE FROM runs")
        self.assertEqual(column(self.db, "SELECT count(*) FROM runs"), [2])

    def test_unknown_runs_are_named(self) -> None:
        with self.assertRaisesRegex(ValueError, r"no run labelled 'loading.confining_stress="
                                                r"1e\+6'.*did you mean 'loading.confining_stress"
                                                r"=1e\+06'"):
            self.wd.time_series("loading.confining_stress=1e+6")
        with self.assertRaisesRegex(ValueError, str(self.workdir)):
            self.wd.slip_events("nope")
        with self.assertRaisesRegex(ValueError, r"no run with run_id 9 .*run_ids: 1, 2"):
            self.wd.network_measures(9)
        with self.assertRaisesRegex(ValueError, "run_label"):
            self.wd.time_series(1.0)  # type: ignore[arg-type]
        with self.assertRaisesRegex(ValueError, "has no snapshot 0; it has none"):
            self.wd.snapshot(LABELS[0], 0)

    def test_bad_workdirs_are_named(self) -> None:
        with tempfile.TemporaryDirectory() as scratch:
            root = Path(scratch)
            with self.assertRaisesRegex(ValueError, f"no workdir at {root / 'missing'}"):
                Workdir(root / "missing")
            (root / "file").write_text("")
            with self.assertRaisesRegex(ValueError, "is not a directory"):
                Workdir(root / "file")
            (root / "empty").mkdir()
            with self.assertRaisesRegex(ValueError, f"{root / 'empty'} holds no results "
                                                    f"database"):
                Workdir(root / "empty")
            (root / "junk").mkdir()
            (root / "junk" / "gsx.sqlite").write_text("not a database at all " * 100)
            with self.assertRaisesRegex(ValueError, "is not a readable SQLite database"):
                Workdir(root / "junk")
            self.assertEqual(sorted(p.name for p in (root / "junk").iterdir()), ["gsx.sqlite"])
            (root / "emptied").mkdir()
            (root / "emptied" / "gsx.sqlite").write_bytes(b"")
            with self.assertRaisesRegex(ValueError, "is not a gsx results database .*"
                                                    "experiments, runs, stages"):
                Workdir(root / "emptied")


class SnapshotFileTest(unittest.TestCase):
    """read_snapshot_file on hand-written files of the format of pipeline/layer/snapshot_file."""

    V2 = ("gsx-snapshot\t2\t1200\t0.0035\t1.5e-06\t2\t3\t2\n"
          "1e-4\t2e-4\t3e-4\t5e-5\t-1\t0.1\t0.2\t0.3\t1\t2\t3\n"
          "2e-4\t2e-4\t3e-4\t6e-5\t-1\t0\t0\t0\t0\t0\t0\n"
          "3e-4\t1e-4\t3e-4\t5e-5\t0\t0\t0\t0\t0\t0\t0\n"
          "0\t1\t1e-7\t0.5\t0.1\t4e4\t5e4\n"
          "1\t2\t2e-7\t0.25\t0\t3e4\t4e4\n")
    V1 = ("gsx-snapshot 1 10 0.001 0 1 2 1\n"
          "1e-4 2e-4 3e-4 5e-5 -1\n"
          "2e-4 2e-4 3e-4 6e-5 1\n"
          "0 1 0.5 0.1 4e4 5e4\n")

    def setUp(self) -> None:
        self.temporary = tempfile.TemporaryDirectory()
        self.directory = Path(self.temporary.name)

    def tearDown(self) -> None:
        self.temporary.cleanup()

    def write(self, text: str) -> Path:
        path = self.directory / "snapshot_000000.tsv"
        path.write_text(text)
        return path

    def test_version_2(self) -> None:
        path = self.write(self.V2)
        s = read_snapshot_file(path, hashlib.sha256(self.V2.encode()).hexdigest())
        self.assertEqual((s.version, s.step, s.grain_count), (2, 1200, 2))
        self.assertEqual((s.engine_time, s.shear_displacement, s.time), (0.0035, 1.5e-06, None))
        self.assertEqual(s.grains.columns.tolist(),
                         ["particle", "x", "y", "z", "radius", "body", "vx", "vy", "vz",
                          "wx", "wy", "wz"])
        self.assertEqual(s.grains["particle"].tolist(), [0, 1, 2])
        self.assertEqual(s.grains["body"].tolist(), [-1, -1, 0])
        self.assertEqual(s.grains["radius"].tolist(), [5e-5, 6e-5, 5e-5])
        self.assertEqual(s.grains["vy"].tolist(), [0.2, 0.0, 0.0])
        self.assertEqual(s.contacts.columns.tolist(),
                         ["i", "j", "overlap", "fn", "ft", "kn", "kt"])
        self.assertEqual(s.contacts["j"].tolist(), [1, 2])
        self.assertEqual(s.contacts["overlap"].tolist(), [1e-7, 2e-7])
        self.assertEqual(s.contacts["fn"].tolist(), [0.5, 0.25])
        self.assertEqual(s.gouge["particle"].tolist(), [0, 1])

    def test_version_1(self) -> None:
        s = read_snapshot_file(self.write(self.V1))
        self.assertEqual(s.grains.columns.tolist(),
                         ["particle", "x", "y", "z", "radius", "body"])
        self.assertEqual(s.contacts.columns.tolist(), ["i", "j", "fn", "ft", "kn", "kt"])
        self.assertEqual(s.contacts["kt"].tolist(), [5e4])

    def test_bad_files_are_named(self) -> None:
        cases = {
            "damaged": (self.V2, "0" * 64, "is damaged: its SHA-256 is"),
            "not a snapshot": ("hello\n", None, "is not a gsx snapshot"),
            "version 3": (self.V2.replace("\t2\t1200", "\t3\t1200", 1), None,
                          "is not a gsx snapshot"),
            "truncated": (self.V2.rsplit("\n", 2)[0] + "\n", None, "is truncated"),
            "short line": (self.V2.replace("\t0.1\t0.2\t0.3\t1\t2\t3", "", 1), None,
                           "malformed particle line"),
            "bad contact": (self.V2.replace("1\t2\t2e-7", "1\t7\t2e-7"), None,
                            "names a particle beyond"),
        }
        for name, (text, sha, message) in cases.items():
            with self.subTest(name), self.assertRaisesRegex(ValueError, message):
                read_snapshot_file(self.write(text), sha)
        with self.assertRaisesRegex(ValueError, "cannot read snapshot .*missing.tsv"):
            read_snapshot_file(self.directory / "missing.tsv")


class WorkdirSnapshotTest(unittest.TestCase):
    """Workdir.snapshot through the artifacts table, on a synthetic workdir of its own given a
    snapshot and a particle file by hand (the synthetic stages write none)."""

    @classmethod
    def setUpClass(cls) -> None:
        cls.temporary = tempfile.TemporaryDirectory(prefix="gsx_reader_")
        cls.workdir = SyntheticWorkdir.make(Path(cls.temporary.name))
        db = sqlite3.connect(cls.workdir / "gsx.sqlite")  # the test's own workdir: it may write
        shear, analyze = (column(db, "SELECT stage_key FROM run_stages WHERE run_id = 1 AND "
                                 "role = ?", (role,))[0] for role in ("shear/1", "analyze/1"))
        cls.snapshot_file = cls.workdir / "stages" / shear / "snapshots" / "snapshot_000003.tsv"
        cls.snapshot_file.parent.mkdir()
        cls.snapshot_file.write_text(SnapshotFileTest.V2)
        (cls.workdir / "stages" / shear / "segment.json").write_text(
            json.dumps({"shear_start_time": 0.003}))
        particles = ("particle\tx\ty\tz\tradius\tb\tz_contacts\tpe\n"
                     "0\t1e-4\t2e-4\t3e-4\t5e-5\t0.25\t1\t1e-9\n"
                     "1\t2e-4\t2e-4\t3e-4\t6e-5\t0.5\t1\t\n")
        cls.particle_file = cls.workdir / "stages" / analyze / "particles" / "snapshot_000003.tsv"
        cls.particle_file.parent.mkdir()
        cls.particle_file.write_text(particles)
        with db:
            for key, path, text in ((shear, "snapshots/snapshot_000003.tsv", SnapshotFileTest.V2),
                                    (analyze, "particles/snapshot_000003.tsv", particles)):
                db.execute("INSERT INTO artifacts VALUES (?, ?, ?, ?)",
                           (key, path, hashlib.sha256(text.encode()).hexdigest(), len(text)))
            db.execute("INSERT INTO particle_snapshots VALUES (?, 3, ?, ?, 2)",
                       (analyze, "particles/snapshot_000003.tsv",
                        hashlib.sha256(particles.encode()).hexdigest()))
        db.close()
        cls.wd = Workdir(cls.workdir)

    @classmethod
    def tearDownClass(cls) -> None:
        cls.temporary.cleanup()

    def test_snapshot_with_its_measures(self) -> None:
        before = listing(self.workdir)
        listed = self.wd.snapshots(LABELS[0])
        self.assertEqual(listed["snapshot"].tolist(), [3])
        self.assertEqual(listed["role"].tolist(), ["shear/1"])
        self.assertEqual(listed["file"].tolist(), [str(self.snapshot_file)])
        self.assertEqual(len(self.wd.snapshots(LABELS[1])), 0)
        self.assertEqual(self.wd.particle_snapshots()["file"].tolist(), [str(self.particle_file)])

        s = self.wd.snapshot(LABELS[0], 3)
        self.assertEqual(s.path, self.snapshot_file)
        self.assertEqual(s.time, 0.0035 - 0.003)
        self.assertEqual(s.grains["b"].tolist()[:2], [0.25, 0.5])
        self.assertTrue(np.isnan(s.grains["b"][2]))  # a plate grain
        self.assertEqual(s.grains["z_contacts"].tolist(), [1, 1, pd.NA])
        self.assertEqual(s.grains["pe"][0], 1e-9)
        self.assertTrue(np.isnan(s.grains["pe"][1]))
        plain = self.wd.snapshot(1, 3, measures=False)
        self.assertNotIn("b", plain.grains.columns)
        pd.testing.assert_frame_equal(plain.contacts, s.contacts)
        self.assertEqual(listing(self.workdir), before)

        with self.assertRaisesRegex(ValueError, "run 'loading.confining_stress=1e\\+06' of .* "
                                                "has no snapshot 4; it has snapshots 3 to 3"):
            self.wd.snapshot(LABELS[0], 4)
        with self.assertRaisesRegex(ValueError, "has no snapshot 3; it has none"):
            self.wd.snapshot(LABELS[1], 3)

    def test_damaged_files_are_refused(self) -> None:
        for path in (self.snapshot_file, self.particle_file):
            with self.subTest(path.parent.name):
                original = path.read_bytes()
                try:
                    path.write_bytes(original.replace(b"2e-4", b"3e-4", 1))
                    with self.assertRaisesRegex(ValueError, f"{path} is damaged"):
                        self.wd.snapshot(LABELS[0], 3)
                    self.assertEqual(
                        self.wd.snapshot(LABELS[0], 3, verify=False).grains["x"].size, 3)
                finally:
                    path.write_bytes(original)
        self.snapshot_file.rename(self.snapshot_file.with_suffix(".moved"))
        try:
            with self.assertRaisesRegex(ValueError, f"cannot read snapshot {self.snapshot_file}"):
                self.wd.snapshot(LABELS[0], 3)
        finally:
            self.snapshot_file.with_suffix(".moved").rename(self.snapshot_file)


class LiveRunTest(unittest.TestCase):
    """Reading while gsx runs in the workdir (it holds gsx.lock): the reader sees what is
    committed, and leaves nothing once the run ends."""

    def test_read_during_a_run(self) -> None:
        binary = synthetic_binary()
        with tempfile.TemporaryDirectory(prefix="gsx_reader_") as scratch:
            experiment = Path(scratch) / "py.json"
            experiment.write_text(json.dumps(EXPERIMENT))
            workdir = Path(scratch) / "W"
            # Slow chunks keep the run going for about ten seconds.
            process = run_gsx(binary, experiment, workdir, GSX_SYNTHETIC_CHUNK_MS="300")
            try:
                seen = None
                deadline = time.monotonic() + 60
                while seen is None and process.poll() is None and time.monotonic() < deadline:
                    time.sleep(0.2)
                    if not (workdir / "gsx.sqlite").exists():
                        continue  # the lock is taken first; look only after the database is there
                    try:
                        wd = Workdir(workdir)
                        if wd.in_use() and len(wd.runs()) == 2:
                            seen = len(wd.time_series())
                    except (ValueError, sqlite3.Error):
                        continue  # the database is being created
                output, _ = process.communicate(timeout=300)
            finally:
                if process.poll() is None:
                    process.kill()
                    process.wait()
            self.assertEqual(process.returncode, 0, output)
            self.assertIsNotNone(seen, "the run ended before it could be read")
            self.assertLessEqual(seen, 300)
            wd = Workdir(workdir)
            self.assertFalse(wd.in_use())
            self.assertEqual(len(wd.time_series()), 300)
            left = sorted(p.name for p in workdir.iterdir() if p.name.startswith("gsx.sqlite"))
            self.assertEqual(left, ["gsx.sqlite"])


class QuickstartWorkdirTest(unittest.TestCase):
    """Snapshots of a real quickstart run against `gsx query` and `gsx network --snapshot`."""

    @classmethod
    def setUpClass(cls) -> None:
        binary = os.environ.get("GSX_BINARY")
        workdir = os.environ.get("GSX_LAYER_WORKDIR")
        if not binary or not workdir:
            raise unittest.SkipTest("GSX_BINARY and GSX_LAYER_WORKDIR (a finished "
                                    "layer workdir) are not both set")
        cls.gsx = binary
        cls.workdir = Path(workdir)
        cls.before = listing(cls.workdir)
        cls.wd = Workdir(cls.workdir)
        cls.run_id = int(cls.wd.runs()["run_id"][0])

    def tearDown(self) -> None:
        self.assertEqual(listing(self.workdir), self.before)

    def gsx_query(self, sql: str) -> list[dict]:
        result = subprocess.run([self.gsx, "query", "-w", str(self.workdir), "--format", "json",
                                 sql], capture_output=True, text=True, check=True)
        return json.loads(result.stdout)

    def test_tables_agree_with_gsx_query(self) -> None:
        runs = self.gsx_query("SELECT run_id, run_label FROM runs ORDER BY run_id")
        self.assertEqual(self.wd.runs(all_versions=True)["run_label"].tolist(),
                         [row["run_label"] for row in runs])
        count = self.gsx_query(f"SELECT count(*) AS n FROM run_time_series "
                               f"WHERE run_id = {self.run_id}")[0]["n"]
        self.assertEqual(len(self.wd.time_series(self.run_id)), count)
        consolidation = self.wd.time_series(self.run_id, consolidation=True)
        self.assertGreater(len(consolidation), count)
        self.assertEqual(consolidation["role"].iloc[0], "consolidate")
        network = self.gsx_query(f"SELECT snapshot, time, b_mean FROM run_network "
                                 f"WHERE run_id = {self.run_id} ORDER BY snapshot")
        mine = self.wd.network_measures(self.run_id)
        self.assertEqual(mine["snapshot"].tolist(), [row["snapshot"] for row in network])
        np.testing.assert_allclose(mine["b_mean"], [row["b_mean"] for row in network],
                                   rtol=1e-15)
        events = self.gsx_query(f"SELECT mu_drop FROM run_slip_events "
                                f"WHERE run_id = {self.run_id} ORDER BY event_index")
        np.testing.assert_allclose(self.wd.slip_events(self.run_id)["mu_drop"],
                                   [row["mu_drop"] for row in events], rtol=1e-15)

    def test_claims_tables_agree_with_gsx_query(self) -> None:
        classes = self.gsx_query(f"SELECT event_class FROM run_slip_events "
                                 f"WHERE run_id = {self.run_id} ORDER BY event_index")
        self.assertEqual(self.wd.slip_events(self.run_id)["event_class"].tolist(),
                         [row["event_class"] for row in classes])
        parts = self.wd.network_measures(self.run_id)
        # b-bar in parts: b_mean = f_conn (l - 1)/(N - 2) when the giant component holds every
        # connected pair; pairs in smaller components only add to b_mean (the tiny layer is
        # barely connected: its giant component holds three grains).
        split = (parts["connected_fraction"] * (parts["mean_path_length"] - 1)
                 / (parts["nodes"] - 2))
        self.assertTrue((parts["b_mean"] >= split * (1 - 1e-12)).all())
        for table, reader in (("epoch_statistics", self.wd.epoch_statistics),
                              ("epoch_profiles", self.wd.epoch_profiles),
                              ("slip_event_scores", self.wd.slip_event_scores),
                              ("stick_trends", self.wd.stick_trends),
                              ("precursor_skill", self.wd.precursor_skill),
                              ("precursor_roc", self.wd.precursor_roc)):
            with self.subTest(table=table):
                count = self.gsx_query(f"SELECT count(*) AS n FROM run_{table} "
                                       f"WHERE run_id = {self.run_id}")[0]["n"]
                self.assertEqual(len(reader(self.run_id)), count)

    def test_snapshots_agree_with_their_analysis(self) -> None:
        listed = self.wd.snapshots(self.run_id)
        self.assertGreater(len(listed), 0)
        measures = self.wd.network_measures(self.run_id).set_index("snapshot")
        indices = listed["snapshot"].tolist()
        for index in sorted({indices[0], indices[len(indices) // 2], indices[-1]}):
            with self.subTest(snapshot=index):
                s = self.wd.snapshot(self.run_id, index)
                row = measures.loc[index]
                gouge = s.gouge
                self.assertEqual(s.step, row["step"])
                self.assertAlmostEqual(s.time, row["time"], delta=1e-15)
                self.assertEqual(len(gouge), row["nodes"])
                self.assertEqual(s.grain_count, row["nodes"])
                ids = set(gouge["particle"])
                between = s.contacts[s.contacts["i"].isin(ids) & s.contacts["j"].isin(ids)]
                self.assertEqual(len(between), row["contacts"])
                self.assertAlmostEqual(gouge["b"].mean(), row["b_mean"],
                                       delta=1e-12 * row["b_mean"])
                degree = pd.concat([between["i"], between["j"]]).value_counts()
                self.assertEqual(degree.reindex(gouge["particle"], fill_value=0).tolist(),
                                 gouge["z_contacts"].tolist())
                # The particle file holds the snapshot's own positions, digit for digit.
                particle_file = self.wd.particle_snapshots(self.run_id).set_index(
                    "snapshot").loc[index, "file"]
                own = pd.read_csv(particle_file, sep="\t", float_precision="round_trip")
                self.assertEqual(own["x"].tolist(), gouge["x"].tolist())
                self.assertEqual(own["b"].tolist(), gouge["b"].tolist())

    def test_snapshot_reads_as_gsx_network_reads_it(self) -> None:
        index = int(self.wd.snapshots(self.run_id)["snapshot"].iloc[-1])
        s = self.wd.snapshot(self.run_id, index)
        with tempfile.TemporaryDirectory() as out:
            subprocess.run([self.gsx, "network", "--snapshot", str(s.path), "--out", out],
                           capture_output=True, check=True)
            summary = json.loads((Path(out) / "summary.json").read_text())
            theirs = pd.read_csv(Path(out) / "particles.csv", float_precision="round_trip")
        self.assertEqual(summary["nodes"], len(s.gouge))
        self.assertEqual(theirs["z"].tolist(), s.gouge["z_contacts"].tolist())
        np.testing.assert_allclose(theirs["b"], s.gouge["b"], rtol=1e-12, atol=1e-15)


if __name__ == "__main__":
    unittest.main()
