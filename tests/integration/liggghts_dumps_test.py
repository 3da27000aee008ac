"""`gsx network` and `gsx import liggghts` on LIGGGHTS' own dumps, against networkx and the
forces on the same dumps; `gsx export liggghts` of a gsx layer sheared by LIGGGHTS, against gsx's
own shear of it, and imported back.

    GSX_BINARY=build/release/pipeline/gsx /usr/bin/python3 tests/integration/liggghts_dumps_test.py -v

Debian's LIGGGHTS runs tests/integration/liggghts/settled_grains.in (about 300 grains settled on
a frozen floor of type-2 grains, then sheared by a lid of type-3 grains, a few seconds) and dumps
the atoms (dump custom) and the contacts (dump local of compute pair/gran/local "id force delta")
at three timesteps. gsx reads them as they are; this test reads them itself and checks, at every
timestep: the contacts between gouge grains, z and networkx's
betweenness_centrality(normalized=True) of every grain, and the potential energy from the force
vectors, the line between the centres and Hertz's k_n, k_t (eqs. 5-6); for the import, also the
normal stress from the lid's contact forces and the lid's displacement. Then the tiny layer workdir (GSX_LAYER_WORKDIR) is exported and LIGGGHTS
shears it as gsx did (1 ms, 66667 steps): the mean normal stress and mu of its 200 samples against
gsx's. Skipped without liggghts on PATH, failed instead with GSX_REQUIRE_LIGGGHTS=1.
"""

import csv
import hashlib
import json
import math
import os
import re
import shutil
import sqlite3
import statistics
import subprocess
import tempfile
import unittest
from pathlib import Path

import networkx as nx

import gsx_reader  # python/, on PYTHONPATH (tests/CMakeLists.txt)

HERE = Path(__file__).resolve().parent
INPUT = HERE / "liggghts" / "settled_grains.in"
YOUNGS, POISSON, DENSITY = 1e8, 0.25, 2900  # the input script's material
LID_SPEED = 0.05  # m/s, the input script's fix move


def read_dump(path: Path) -> dict:
    """timestep -> (column names, rows of floats, periodic flags, box bounds)."""
    frames, lines = {}, path.read_text().splitlines()
    k = 0
    while k < len(lines):
        assert lines[k] == "ITEM: TIMESTEP", (path, k, lines[k])
        step, count = int(lines[k + 1]), int(lines[k + 3])
        flags = lines[k + 4].split()[3:]
        bounds = [tuple(map(float, lines[k + 5 + a].split())) for a in range(3)]
        columns = lines[k + 8].split()[2:]
        rows = [list(map(float, line.split())) for line in lines[k + 9:k + 9 + count]]
        frames[step] = (columns, rows, [f == "pp" for f in flags], bounds)
        k += 9 + count
    return frames


def expected_network(atoms, contacts) -> tuple:
    """The gouge graph, each grain's PE and the gouge-gouge contact count, from the dumps."""
    columns, rows, periodic, bounds = atoms
    c = {name: columns.index(name) for name in ("id", "type", "x", "y", "z", "radius")}
    grain = {int(r[c["id"]]): r for r in rows}
    gouge = {i for i, r in grain.items() if int(r[c["type"]]) == 1}
    youngs = 1 / (2 * (1 - POISSON ** 2) / YOUNGS)
    shear = 1 / (2 * 2 * (2 - POISSON) * (1 + POISSON) / YOUNGS)
    graph = nx.Graph()
    graph.add_nodes_from(gouge)
    pe = {i: 0.0 for i in gouge}
    for row in contacts[1]:
        i, j, fx, fy, fz, delta = int(row[0]), int(row[1]), row[3], row[4], row[5], row[6]
        if delta <= 0 or (i not in gouge and j not in gouge):
            continue
        d = []
        for a, axis in enumerate("xyz"):
            s = grain[j][c[axis]] - grain[i][c[axis]]
            if periodic[a]:
                length = bounds[a][1] - bounds[a][0]
                s -= length * round(s / length)
            d.append(s)
        distance = math.sqrt(sum(x * x for x in d))
        along = (fx * d[0] + fy * d[1] + fz * d[2]) / distance
        fn = abs(along)
        ft = math.sqrt(max(0.0, fx * fx + fy * fy + fz * fz - along * along))
        ri, rj = grain[i][c["radius"]], grain[j][c["radius"]]
        root = math.sqrt(ri * rj / (ri + rj) * delta)
        kn, kt = 4 / 3 * youngs * root, 8 * shear * root
        energy = 0.5 * (fn * fn / kn + ft * ft / kt)
        for end in (i, j):
            if end in gouge:
                pe[end] += energy
        if i in gouge and j in gouge:
            graph.add_edge(i, j)
    return graph, pe


class LiggghtsDumps(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        cls.gsx = os.environ.get("GSX_BINARY")
        if not cls.gsx:
            raise unittest.SkipTest("GSX_BINARY (the gsx executable) is not set")
        liggghts_or_skip()
        cls.tmp = tempfile.TemporaryDirectory(prefix="gsx_liggghts_")
        cls.dir = Path(cls.tmp.name)
        subprocess.run(["liggghts", "-in", str(INPUT), "-log", "none", "-echo", "none"],
                       cwd=cls.dir, check=True, capture_output=True)
        cls.atoms = read_dump(cls.dir / "atoms.dump")
        cls.contacts = read_dump(cls.dir / "contacts.dump")

    @classmethod
    def tearDownClass(cls) -> None:
        cls.tmp.cleanup()

    def network(self, *extra: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [self.gsx, "network", "--contacts", str(self.dir / "contacts.dump"), "--particles",
             str(self.dir / "atoms.dump"), "--gouge-types", "1", *extra],
            capture_output=True, text=True)

    def test_every_timestep_gives_networkx_b_z_and_the_pe_of_the_forces(self) -> None:
        out = self.dir / "net"
        result = self.network("--liggghts-input", str(INPUT), "--material",
                              f"{YOUNGS},{POISSON}", "--out", str(out))
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertEqual(len(self.contacts), 3)
        for step in self.contacts:
            graph, pe = expected_network(self.atoms[step], self.contacts[step])
            self.assertGreater(graph.number_of_edges(), 400)
            summary = json.loads((out / f"step_{step}" / "summary.json").read_text())
            self.assertEqual(summary["nodes"], graph.number_of_nodes())
            self.assertEqual(summary["contacts"], graph.number_of_edges())
            b = nx.betweenness_centrality(graph, normalized=True)
            with open(out / f"step_{step}" / "particles.csv", newline="") as f:
                rows = list(csv.DictReader(f))
            self.assertEqual(sorted(int(r["id"]) for r in rows), sorted(graph.nodes))
            for r in rows:
                i = int(r["id"])  # LIGGGHTS' own atom id
                self.assertAlmostEqual(float(r["b"]), b[i], delta=1e-12, msg=f"b of atom {i}")
                self.assertEqual(int(r["z"]), graph.degree[i], f"z of atom {i}")
                self.assertAlmostEqual(float(r["pe"]), pe[i], delta=1e-9 * max(pe[i], 1e-30),
                                       msg=f"pe of atom {i}")

    def test_keywords_given_on_the_command_line_pick_one_timestep(self) -> None:
        out = self.dir / "one"
        step = sorted(self.contacts)[1]
        result = self.network("--compute-keywords", "id force delta", "--timestep", str(step),
                              "--out", str(out))
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        self.assertEqual([p.name for p in out.iterdir()], [f"step_{step}"])
        self.assertIn("no potential energy", result.stderr)  # no --material
        header = (out / f"step_{step}" / "particles.csv").read_text().splitlines()[0]
        self.assertEqual(header, "id,b,z")

    def test_keywords_that_do_not_fit_the_columns_are_refused_writing_nothing(self) -> None:
        out = self.dir / "refused"
        result = self.network("--compute-keywords", "id force", "--out", str(out))
        self.assertEqual(result.returncode, 3, result.stdout + result.stderr)
        self.assertIn("make 6 columns, the dump has 7", result.stderr)
        self.assertFalse(out.exists())
        result = self.network("--out", str(out))
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertIn("--compute-keywords", result.stderr)
        result = self.network("--liggghts-input", str(INPUT), "--material", "1e8,0.25x",
                              "--out", str(out))
        self.assertEqual(result.returncode, 2, result.stdout + result.stderr)
        self.assertIn('--material "1e8,0.25x"', result.stderr)
        self.assertFalse(out.exists())


    def import_run(self, workdir: Path, *extra: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [self.gsx, "import", "liggghts", "--atoms", str(self.dir / "atoms.dump"),
             "--contacts", str(self.dir / "contacts.dump"), "--gouge-types", "1",
             "--progress", "log", "-w", str(workdir), *extra],
            capture_output=True, text=True)

    def test_import_gives_a_workdir_with_networkx_b_and_the_lids_stress(self) -> None:
        workdir = self.dir / "imported"
        material = f"{YOUNGS},{POISSON},{DENSITY}"
        result = self.import_run(workdir, "--liggghts-input", str(INPUT), "--material", material,
                                 "--name", "settled", "--label", "lid")
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        steps = sorted(self.contacts)
        with sqlite3.connect(f"file:{workdir / 'gsx.sqlite'}?immutable=1", uri=True) as db:
            (n_particles, lx, lz), = db.execute("SELECT n_particles, lx, lz FROM runs")
            (description,), = db.execute("SELECT canonical_json FROM experiments")
            kinds = sorted(k for k, in db.execute("SELECT kind FROM stages"))
            network = db.execute("SELECT snapshot, step, nodes, contacts FROM run_network "
                                 "ORDER BY snapshot").fetchall()
            series = db.execute("SELECT step, time, normal_stress, shear_displacement, z_mean "
                                "FROM run_time_series ORDER BY step").fetchall()
            particle_files = dict(db.execute(
                "SELECT p.snapshot, rs.stage_key || '/' || p.path FROM particle_snapshots p "
                "JOIN run_stages rs ON rs.stage_key = p.stage_key"))
            finished = db.execute("SELECT stage_key, finished_at FROM stages").fetchall()
        self.assertEqual(kinds, ["analyze", "events", "import", "report"])
        for dump in ("atoms.dump", "contacts.dump"):
            sha = hashlib.sha256((self.dir / dump).read_bytes()).hexdigest()
            self.assertIn(sha, description)  # provenance: the files' SHA-256
            self.assertTrue((workdir / "imports" / f"{sha}.dump").exists())
        self.assertEqual([r[1] for r in network], steps)
        self.assertEqual([r[0] for r in series], steps)
        for k, step in enumerate(steps):
            graph, pe = expected_network(self.atoms[step], self.contacts[step])
            self.assertEqual(network[k][2], graph.number_of_nodes())
            self.assertEqual(network[k][3], graph.number_of_edges())
            self.assertEqual(n_particles, graph.number_of_nodes())
            self.assertAlmostEqual(series[k][4], 2 * graph.number_of_edges() / n_particles)
            # gsx numbers the gouge grains by their LIGGGHTS ids in order.
            ids = sorted(graph.nodes)
            b = nx.betweenness_centrality(graph, normalized=True)
            with open(workdir / "stages" / particle_files[k], newline="") as f:
                rows = list(csv.DictReader(f, delimiter="\t"))
            self.assertEqual(len(rows), len(ids))
            for r in rows:
                i = ids[int(r["particle"])]
                self.assertAlmostEqual(float(r["b"]), b[i], delta=1e-12, msg=f"b of atom {i}")
                self.assertEqual(int(r["z_contacts"]), graph.degree[i], f"z of atom {i}")
                self.assertAlmostEqual(float(r["pe"]), pe[i], delta=1e-9 * max(pe[i], 1e-30))
            self.assertAlmostEqual(series[k][2], lid_normal_stress(self.atoms[step],
                                                                   self.contacts[step]),
                                   delta=1e-9 * abs(series[k][2]))
            # The lid moves at its fix move speed from the first dump on (timestep 1e-7 s).
            self.assertAlmostEqual(series[k][1], (step - steps[0]) * 1e-7, delta=1e-15)
            self.assertAlmostEqual(series[k][3], LID_SPEED * series[k][1], delta=1e-12)
        # The Python reader takes an imported run as any other.
        reader = gsx_reader.Workdir(workdir)
        self.assertEqual(list(reader.time_series("lid")["step"]), steps)
        snapshot = reader.snapshot("lid", 2)
        self.assertEqual(snapshot.grain_count, n_particles)
        self.assertTrue((workdir / "figures" / "quicklook_lid.svg").exists())
        self.assertTrue((workdir / "vtk" / "lid.pvd").exists())
        # The same command again finds every stage done.
        again = self.import_run(workdir, "--liggghts-input", str(INPUT), "--material", material,
                                "--name", "settled", "--label", "lid")
        self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
        with sqlite3.connect(f"file:{workdir / 'gsx.sqlite'}?immutable=1", uri=True) as db:
            self.assertEqual(db.execute("SELECT stage_key, finished_at FROM stages").fetchall(),
                             finished)
        # A copy damaged since is replaced from its source by the same command.
        sha = hashlib.sha256((self.dir / "atoms.dump").read_bytes()).hexdigest()
        copy = workdir / "imports" / f"{sha}.dump"
        copy.write_bytes(copy.read_bytes()[:-10])
        repaired = self.import_run(workdir, "--liggghts-input", str(INPUT), "--material", material,
                                   "--name", "settled", "--label", "lid")
        self.assertEqual(repaired.returncode, 0, repaired.stdout + repaired.stderr)
        self.assertIn("copied again from", repaired.stderr)
        self.assertEqual(hashlib.sha256(copy.read_bytes()).hexdigest(), sha)
        # An imported run has no gsx layer to export, and the refusal says so.
        export = subprocess.run([self.gsx, "export", "liggghts", "-w", str(workdir), "--out",
                                 str(self.dir / "exported")], capture_output=True, text=True)
        self.assertEqual(export.returncode, 3, export.stderr)
        self.assertIn("was imported from LIGGGHTS dumps", export.stderr)

    def test_a_name_is_one_kinds_in_a_workdir(self) -> None:
        """An import named as a gsx experiment of the workdir, or the reverse, is refused."""
        material = f"{YOUNGS},{POISSON},{DENSITY}"
        imported = self.dir / "named"
        self.assertEqual(self.import_run(imported, "--liggghts-input", str(INPUT), "--material",
                                         material, "--name", "settled").returncode, 0)
        experiment = json.loads((HERE / "tiny_layer.json").read_text())
        experiment["name"] = "settled"
        experiment_file = self.dir / "settled.json"
        experiment_file.write_text(json.dumps(experiment))
        before = sorted(p.name for p in (imported / "stages").iterdir())
        run = subprocess.run([self.gsx, "run", str(experiment_file), "-w", str(imported)],
                             capture_output=True, text=True)
        self.assertEqual(run.returncode, 3, run.stderr)
        self.assertIn("holds a LIGGGHTS import of that name", run.stderr)
        self.assertEqual(sorted(p.name for p in (imported / "stages").iterdir()), before)
        # The reverse: a workdir whose store holds the gsx experiment "tiny".
        ran = self.dir / "ran"
        ran.mkdir()
        with sqlite3.connect(ran / "gsx.sqlite") as db:
            db.execute("CREATE TABLE experiments (name TEXT, source TEXT)")
            db.execute("INSERT INTO experiments VALUES ('tiny', 'tiny_layer.json')")
        result = self.import_run(ran, "--liggghts-input", str(INPUT), "--material", material,
                                 "--name", "tiny")
        self.assertEqual(result.returncode, 3, result.stderr)
        self.assertIn("--name tiny:", result.stderr)
        self.assertEqual(sorted(p.name for p in ran.iterdir()), ["gsx.sqlite"])

    def test_an_import_without_what_a_layer_needs_is_refused_writing_nothing(self) -> None:
        workdir = self.dir / "refused_import"
        material = f"{YOUNGS},{POISSON},{DENSITY}"
        cases = [
            (("--compute-keywords", "id force delta", "--material", f"{YOUNGS},{POISSON}",
              "--dt", "1e-7"), 2, "needs the density too"),
            (("--compute-keywords", "id force delta", "--material", material), 2, "--dt"),
            (("--compute-keywords", "id delta", "--dt", "1e-7 s", "--material", material), 3,
             "make 4 columns, the dump has 7"),
            (("--compute-keywords", "id force delta", "--dt", "-1 s", "--material", material), 2,
             "--dt"),
            (("--liggghts-input", str(INPUT), "--material", material, "--name", "../x"), 2,
             "not a usable name"),
        ]
        for args, code, message in cases:
            result = self.import_run(workdir, *args)
            self.assertEqual(result.returncode, code, (args, result.stderr))
            self.assertIn(message, result.stderr, args)
            self.assertFalse(workdir.exists(), args)


def lid_normal_stress(atoms, contacts) -> float:
    """The gouge's push on the lid (type 3) over the box's x-z area, from the force on id1."""
    columns, rows, _, bounds = atoms
    c = {name: columns.index(name) for name in ("id", "type")}
    kind = {int(r[c["id"]]): int(r[c["type"]]) for r in rows}
    fy = 0.0
    for row in contacts[1]:
        i, j, force_y, delta = int(row[0]), int(row[1]), row[4], row[6]
        if delta <= 0:
            continue
        if kind[i] == 3 and kind[j] == 1:
            fy += force_y
        elif kind[j] == 3 and kind[i] == 1:
            fy -= force_y
    return fy / ((bounds[0][1] - bounds[0][0]) * (bounds[2][1] - bounds[2][0]))

def liggghts_or_skip() -> None:
    if shutil.which("liggghts") is None:
        if os.environ.get("GSX_REQUIRE_LIGGGHTS") == "1":
            raise AssertionError("liggghts is not on PATH (scripts/install-deps.sh --tests)")
        raise unittest.SkipTest("liggghts is not on PATH")


class ExportAndReportOptions(unittest.TestCase):
    """Numbers on the command line are checked as the JSON's are: refused, exit 2, nothing written."""

    def setUp(self) -> None:
        self.gsx = os.environ.get("GSX_BINARY")
        workdir = os.environ.get("GSX_LAYER_WORKDIR")
        if not self.gsx or not workdir:
            self.skipTest("GSX_BINARY and GSX_LAYER_WORKDIR are not both set")
        self.workdir = workdir
        self.tmp = tempfile.TemporaryDirectory(prefix="gsx_options_")
        self.addCleanup(self.tmp.cleanup)

    def gsx_run(self, *args: str) -> subprocess.CompletedProcess:
        return subprocess.run([self.gsx, *args], capture_output=True, text=True)

    def test_bad_numbers_are_refused_naming_the_option(self) -> None:
        out = Path(self.tmp.name) / "out"
        for value, reason in (("1e300", "steps"), ("nan", "not a finite number"),
                              ("-1 mm", "must be finite and > 0"), ("3 kg", "")):
            result = self.gsx_run("export", "liggghts", "-w", self.workdir, "--out", str(out),
                                  "--displacement", value)
            self.assertEqual(result.returncode, 2, result.stderr)
            self.assertIn("--displacement", result.stderr)
            self.assertIn(reason, result.stderr)
            self.assertFalse(out.exists())
        for value in ("nan", "inf", "-0.1"):
            result = self.gsx_run("report", "-w", self.workdir, "-o", str(out),
                                  "--after-strain", value)
            self.assertEqual(result.returncode, 2, result.stderr)
            self.assertIn("--after-strain", result.stderr)
            self.assertFalse(out.exists())

    def test_an_unknown_experiment_writes_no_page(self) -> None:
        out = Path(self.tmp.name) / "figures"
        result = self.gsx_run("report", "-w", self.workdir, "-o", str(out), "--experiment", "nope")
        self.assertEqual(result.returncode, 3, result.stderr)
        self.assertIn("--experiment nope: no such experiment", result.stderr)
        self.assertFalse(out.exists())

    def test_a_missing_workdir_is_named_not_an_internal_error(self) -> None:
        missing = str(Path(self.tmp.name) / "nowhere")
        result = self.gsx_run("export", "liggghts", "-w", missing, "--out", self.tmp.name)
        self.assertEqual(result.returncode, 3, result.stderr)
        self.assertIn("no results database at", result.stderr)


class ExportedLayer(unittest.TestCase):
    """The same consolidated layer sheared by gsx (in the workdir) and by LIGGGHTS (exported)."""

    @classmethod
    def setUpClass(cls) -> None:
        cls.gsx = os.environ.get("GSX_BINARY")
        workdir = os.environ.get("GSX_LAYER_WORKDIR")
        if not cls.gsx or not workdir:
            raise unittest.SkipTest("GSX_BINARY and GSX_LAYER_WORKDIR are not both set")
        liggghts_or_skip()
        cls.workdir = Path(workdir)
        cls.tmp = tempfile.TemporaryDirectory(prefix="gsx_export_")
        cls.dir = Path(cls.tmp.name)
        subprocess.run([cls.gsx, "export", "liggghts", "-w", str(cls.workdir), "--out",
                        str(cls.dir)], check=True, capture_output=True)
        cls.thermo = subprocess.run(["liggghts", "-in", "layer.in", "-log", "none", "-echo",
                                     "none"], cwd=cls.dir, check=True, capture_output=True,
                                    text=True).stdout

    @classmethod
    def tearDownClass(cls) -> None:
        cls.tmp.cleanup()

    def test_liggghts_gives_gsx_mean_normal_stress_and_friction(self) -> None:
        uri = f"file:{(self.workdir / 'gsx.sqlite').resolve()}?immutable=1"
        with sqlite3.connect(uri, uri=True) as db:
            rows = db.execute(
                "SELECT t.normal_stress, t.mu FROM time_series t JOIN run_stages rs "
                "ON rs.stage_key = t.stage_key WHERE rs.role LIKE 'shear/%'").fetchall()
            lx, lz = db.execute("SELECT lx, lz FROM runs").fetchone()
        samples = [line.split() for line in self.thermo.splitlines()
                   if re.match(r"^ +[0-9]+ [0-9.e+-]+ [0-9.e+-]+ [0-9.e+-]+ *$", line)]
        # Step 0 precedes the first step; LIGGGHTS adds a line at its last step, off the cadence.
        samples = [s for s in samples if int(s[0]) > 0][:len(rows)]
        self.assertEqual(len(samples), len(rows))
        self.assertEqual(int(samples[-1][0]), 333 * len(rows))  # the same cadence as gsx's rows
        area = lx * lz
        sigma = statistics.mean(float(s[3]) / area for s in samples)
        mu = statistics.mean(-float(s[2]) / float(s[3]) for s in samples)
        gsx_sigma = statistics.mean(r[0] for r in rows)
        gsx_mu = statistics.mean(r[1] for r in rows)
        print(f"\nsigma: gsx {gsx_sigma:.6g} Pa, LIGGGHTS {sigma:.6g} Pa; "
              f"mu: gsx {gsx_mu:.4g}, LIGGGHTS {mu:.4g}")
        # Both plates carry the same load: the means agree to the plate's oscillation over
        # sqrt(200) samples (LIGGGHTS' sd ~3%, gsx's ~0.1%).
        self.assertLess(abs(sigma / gsx_sigma - 1), 0.01)
        # mu's sd is ~20% of its mean and its samples are correlated (~20 independent over 1 ms):
        # 15% is three standard errors. The two runs start from the same state, then diverge.
        self.assertLess(abs(mu / gsx_mu - 1), 0.15)

    def test_its_dumps_are_read_by_gsx_network(self) -> None:
        result = subprocess.run(
            [self.gsx, "network", "--contacts", str(self.dir / "contacts.dump"), "--particles",
             str(self.dir / "atoms.dump"), "--gouge-types", "1", "--liggghts-input",
             str(self.dir / "layer.in"), "--material", "65e9,0.25", "--out",
             str(self.dir / "net")], capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        steps = sorted(self.dir.joinpath("net").iterdir())
        self.assertEqual(len(steps), 10)  # step 0 and every 0.1 ms before the end (1 ms)
        for step in steps:
            summary = json.loads((step / "summary.json").read_text())
            self.assertEqual(summary["nodes"], 100)  # the plates' grains are not nodes
            self.assertGreater(summary["pe_total"], 0)


    def test_its_dumps_imported_give_the_plate_forces_of_its_thermo(self) -> None:
        workdir = self.dir / "imported"
        result = subprocess.run(
            [self.gsx, "import", "liggghts", "--atoms", str(self.dir / "atoms.dump"),
             "--contacts", str(self.dir / "contacts.dump"), "--liggghts-input",
             str(self.dir / "layer.in"), "--gouge-types", "1", "--material", "65e9,0.25,2650",
             "--normal-stress", "500 kPa", "--progress", "log", "-w", str(workdir)],
            capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        with sqlite3.connect(f"file:{workdir / 'gsx.sqlite'}?immutable=1", uri=True) as db:
            series = db.execute("SELECT step, normal_stress, shear_stress, mu FROM "
                                "run_time_series ORDER BY step").fetchall()
            network = db.execute("SELECT step, nodes, contacts FROM run_network "
                                 "ORDER BY snapshot").fetchall()
            lx, lz, sigma = db.execute("SELECT lx, lz, confining_stress FROM runs").fetchone()
            particle_files = dict(db.execute(
                "SELECT p.snapshot, rs.stage_key || '/' || p.path FROM particle_snapshots p "
                "JOIN run_stages rs ON rs.stage_key = p.stage_key"))
        self.assertEqual(len(series), 10)
        self.assertEqual(sigma, 500e3)
        # Every snapshot's network is networkx's on the same dumps: the contacts between gouge
        # grains (type 1) and the b of each.
        atoms = read_dump(self.dir / "atoms.dump")
        contacts = read_dump(self.dir / "contacts.dump")
        for k, (step, nodes, edges) in enumerate(network):
            graph, _ = expected_network(atoms[step], contacts[step])
            self.assertEqual((nodes, edges), (100, graph.number_of_edges()), f"step {step}")
            ids = sorted(graph.nodes)
            b = nx.betweenness_centrality(graph, normalized=True)
            with open(workdir / "stages" / particle_files[k], newline="") as f:
                for r in csv.DictReader(f, delimiter="\t"):
                    i = ids[int(r["particle"])]
                    self.assertAlmostEqual(float(r["b"]), b[i], delta=1e-12, msg=f"atom {i}")
        # Timestep 0 is both a dump and a thermo line: "step time fx fy" of the gouge's force
        # on the top plate (layer.in).
        thermo = next(line.split() for line in self.thermo.splitlines()
                      if re.match(r"^ +0 0 [0-9.e+-]+ [0-9.e+-]+ *$", line))
        step, sigma_n, tau, mu = series[0]
        self.assertEqual(step, 0)
        self.assertAlmostEqual(sigma_n, float(thermo[3]) / (lx * lz), delta=1e-9 * sigma_n)
        self.assertAlmostEqual(tau, -float(thermo[2]) / (lx * lz), delta=1e-9 * abs(tau))
        self.assertAlmostEqual(mu, tau / 500e3, delta=1e-12)

if __name__ == "__main__":
    unittest.main()
