"""gsx's VTK files read back by Debian's VTK (python3-vtk9), as ParaView reads them.

    GSX_BINARY=build/release/pipeline/gsx GSX_LAYER_WORKDIR=W /usr/bin/python3 \\
        tests/integration/vtk_files_test.py -v

A known scene (two grains touching across the periodic x boundary) through `gsx simulate`: every
output's particles, contact and box files against particles.csv and contacts.csv, and the .pvd's
times. A finished layer workdir (GSX_LAYER_WORKDIR; tests/integration/tiny_layer.json in CTest):
W/vtk/<run>.pvd against the database and the analyze stages' particle files. VTK holds 32-bit
floats, so values are compared to 32-bit precision; times (Float64, and the .pvd's text) exactly.
"""

import csv
import json
import os
import shutil
import sqlite3
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

FLOAT32 = dict(rtol=2e-7, atol=1e-30)

# Grain 0 near x = 0 and grain 1 near x = 640 um overlap by 2 um through the periodic boundary.
SCENE = {
    "materials": {"glass": {"youngs_modulus": "65 GPa", "poisson_ratio": 0.25, "density": 2900}},
    "pairs": [{"materials": ["glass", "glass"], "restitution": 0.5, "friction": 0.5}],
    "particles": [
        {"material": "glass", "radius": "50 um", "position": ["5 um", "200 um", "100 um"],
         "velocity": [0.01, 0, 0], "angular_velocity": [0, 0, 3]},
        {"material": "glass", "radius": "50 um", "position": ["547 um", "200 um", "100 um"]},
    ],
    "box": {"lo": [0, 0, 0], "hi": ["640 um", "400 um", "210 um"],
            "periodic": [True, False, False]},
    "timestep": "1 ns",
    "duration": "20 ns",
    "output": {"every": "5 ns"},
}


def read_polydata(path: Path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    if reader.GetErrorCode() != 0:
        raise AssertionError(f"VTK could not read {path}")
    return reader.GetOutput()


def arrays(attributes, flat: bool = False) -> dict:
    """Name -> values; flat: field data's tuples as one row of values."""
    values = {attributes.GetArrayName(i): vtk_to_numpy(attributes.GetArray(i))
              for i in range(attributes.GetNumberOfArrays())}
    return {k: v.ravel() for k, v in values.items()} if flat else values


def collection(pvd: Path) -> list:
    """(time as written, part, file) of every DataSet of a .pvd."""
    root = ET.parse(pvd).getroot()
    assert root.get("type") == "Collection", pvd
    return [(d.get("timestep"), int(d.get("part")), pvd.parent / d.get("file"))
            for d in root.find("Collection").iter("DataSet")]


def csv_rows(path: Path) -> list:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


class KnownScene(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        binary = os.environ.get("GSX_BINARY")
        if not binary:
            raise unittest.SkipTest("GSX_BINARY (the gsx executable) is not set")
        cls.tmp = tempfile.TemporaryDirectory(prefix="gsx_vtk_")
        root = Path(cls.tmp.name)
        (root / "scene.json").write_text(json.dumps(SCENE))
        cls.out = root / "out"
        subprocess.run([binary, "simulate", str(root / "scene.json"), "--out", str(cls.out)],
                       check=True, capture_output=True)
        cls.particles = csv_rows(cls.out / "particles.csv")
        cls.contacts = csv_rows(cls.out / "contacts.csv")
        cls.datasets = collection(cls.out / "particles.pvd")

    @classmethod
    def tearDownClass(cls) -> None:
        cls.tmp.cleanup()

    def outputs(self) -> list:
        """The CSV rows of each output, in order, as (time text, particle rows, contact rows)."""
        steps = sorted({int(r["step"]) for r in self.particles})
        return [(next(r["time"] for r in self.particles if int(r["step"]) == s),
                 [r for r in self.particles if int(r["step"]) == s],
                 [r for r in self.contacts if int(r["step"]) == s]) for s in steps]

    def test_the_collection_lists_three_parts_per_output_at_its_time(self) -> None:
        outputs = self.outputs()
        self.assertEqual(len(outputs), 5)  # step 0, every 5 ns, and the last
        self.assertEqual(len(self.datasets), 3 * len(outputs))
        for k, (time, _, _) in enumerate(outputs):
            for part in range(3):
                written, p, file = self.datasets[3 * k + part]
                self.assertEqual(p, part)
                self.assertEqual(float(written), float(time))
                self.assertTrue(file.exists(), file)
                field = arrays(read_polydata(file).GetFieldData())
                self.assertEqual(field["TIME"][0], float(time))

    def test_particles_hold_the_state_of_the_csv(self) -> None:
        for k, (_, rows, _) in enumerate(self.outputs()):
            data = read_polydata(self.datasets[3 * k][2])
            self.assertEqual(data.GetNumberOfPoints(), 2)
            self.assertEqual(data.GetNumberOfVerts(), 2)
            point = arrays(data.GetPointData())
            self.assertEqual(sorted(point), sorted(
                ["radius", "velocity", "angular_velocity", "body", "id"]))
            expected = np.array([[float(r[c]) for c in ("x", "y", "z")] for r in rows])
            np.testing.assert_allclose(vtk_to_numpy(data.GetPoints().GetData()), expected,
                                       **FLOAT32)
            velocity = np.array([[float(r[c]) for c in ("vx", "vy", "vz")] for r in rows])
            np.testing.assert_allclose(point["velocity"], velocity, rtol=2e-7, atol=1e-12)
            spin = np.array([[float(r[c]) for c in ("wx", "wy", "wz")] for r in rows])
            np.testing.assert_allclose(point["angular_velocity"], spin, rtol=2e-7, atol=1e-9)
            np.testing.assert_allclose(point["radius"], [50e-6, 50e-6], **FLOAT32)
            np.testing.assert_array_equal(point["id"], [int(r["id"]) for r in rows])
            np.testing.assert_array_equal(point["body"], [-1, -1])

    def test_a_contact_across_the_periodic_boundary_is_a_short_line(self) -> None:
        for k, (_, rows, contacts) in enumerate(self.outputs()):
            data = read_polydata(self.datasets[3 * k + 1][2])
            self.assertEqual(data.GetNumberOfLines(), len(contacts))
            self.assertEqual(len(contacts), 1)
            cell = arrays(data.GetCellData())
            self.assertEqual(sorted(cell), sorted(["overlap", "fn", "ft", "kn", "kt", "i", "j"]))
            c = contacts[0]
            for name in ("overlap", "fn", "ft"):
                np.testing.assert_allclose(cell[name], [float(c[name])], **FLOAT32)
            self.assertEqual((cell["i"][0], cell["j"][0]), (int(c["i"]), int(c["j"])))
            ends = vtk_to_numpy(data.GetPoints().GetData()).astype(float)
            length = np.linalg.norm(ends[1] - ends[0])
            # Centre distance = 2 R - overlap, not the ~540 um through the box.
            np.testing.assert_allclose(length, 100e-6 - float(c["overlap"]), rtol=1e-6)

    def test_the_box_is_the_scene_box(self) -> None:
        data = read_polydata(self.datasets[2][2])
        self.assertEqual((data.GetNumberOfPoints(), data.GetNumberOfLines()), (8, 12))
        field = arrays(data.GetFieldData(), flat=True)
        np.testing.assert_allclose(field["lo"], [0, 0, 0])
        np.testing.assert_allclose(field["hi"], [640e-6, 400e-6, 210e-6])
        np.testing.assert_array_equal(field["periodic"], [1, 0, 0])
        corners = vtk_to_numpy(data.GetPoints().GetData())
        np.testing.assert_allclose(corners.min(axis=0), [0, 0, 0], atol=1e-12)
        np.testing.assert_allclose(corners.max(axis=0), [640e-6, 400e-6, 210e-6], **FLOAT32)


class LayerWorkdir(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        workdir = os.environ.get("GSX_LAYER_WORKDIR")
        if not workdir:
            raise unittest.SkipTest("GSX_LAYER_WORKDIR (a finished layer workdir) is not set")
        cls.workdir = Path(workdir)
        uri = f"file:{(cls.workdir / 'gsx.sqlite').resolve()}?immutable=1"
        with sqlite3.connect(uri, uri=True) as db:
            cls.runs = [r[0] for r in db.execute("SELECT run_label FROM runs ORDER BY run_id")]
            cls.measures = db.execute(
                "SELECT snapshot, time, nodes FROM network_measures ORDER BY snapshot").fetchall()
            cls.particle_files = {snapshot: cls.workdir / "stages" / key / path
                                  for key, snapshot, path in db.execute(
                "SELECT stage_key, snapshot, path FROM particle_snapshots")}

    def test_every_snapshot_is_in_the_runs_collection_at_its_time(self) -> None:
        self.assertEqual(self.runs, ["base"])
        datasets = collection(self.workdir / "vtk" / "base.pvd")
        self.assertEqual(len(datasets), 3 * len(self.measures))
        self.assertGreater(len(self.measures), 3)
        for k, (_, time, _) in enumerate(self.measures):
            written = {p: (t, f) for t, p, f in datasets[3 * k:3 * k + 3]}
            self.assertEqual(sorted(written), [0, 1, 2])
            for t, file in written.values():
                self.assertEqual(float(t), time)
                self.assertTrue(file.exists(), file)
            self.assertEqual(arrays(read_polydata(written[0][1]).GetFieldData())["TIME"][0], time)

    def test_the_collection_comes_back_when_deleted_and_goes_when_the_run_has_no_vtk(self) -> None:
        gsx = os.environ.get("GSX_BINARY")
        if not gsx:
            self.skipTest("GSX_BINARY is not set")
        with tempfile.TemporaryDirectory(prefix="gsx_pvd_") as tmp:
            copy = Path(tmp) / "w"
            shutil.copytree(self.workdir, copy)
            experiment = json.loads(
                (Path(__file__).resolve().parent / "tiny_layer.json").read_text())
            experiment_file = Path(tmp) / "tiny.json"
            experiment_file.write_text(json.dumps(experiment))
            (copy / "vtk" / "base.pvd").unlink()
            run = subprocess.run([gsx, "run", str(experiment_file), "-w", str(copy)],
                                 capture_output=True, text=True)
            self.assertEqual(run.returncode, 0, run.stderr)
            self.assertEqual((copy / "vtk" / "base.pvd").read_text(),
                             (self.workdir / "vtk" / "base.pvd").read_text())
            # The same run without VTK files: the collection would play the earlier version.
            experiment["base"]["outputs"]["vtk"] = False
            experiment_file.write_text(json.dumps(experiment))
            run = subprocess.run([gsx, "run", str(experiment_file), "-w", str(copy)],
                                 capture_output=True, text=True)
            self.assertEqual(run.returncode, 0, run.stderr)
            self.assertFalse((copy / "vtk" / "base.pvd").exists())
            self.assertIn("has no VTK files in this version", run.stderr)

    def test_particles_carry_b_z_and_pe_of_the_analyze_stage(self) -> None:
        datasets = collection(self.workdir / "vtk" / "base.pvd")
        for k, (snapshot, _, nodes) in enumerate(self.measures):
            particles_vtp = datasets[3 * k][2]
            self.assertIn(f"particles_{snapshot:06d}.vtp", particles_vtp.name)
            data = read_polydata(particles_vtp)
            point = arrays(data.GetPointData())
            self.assertEqual(sorted(point), sorted(
                ["radius", "velocity", "angular_velocity", "body", "id", "b", "z", "pe"]))
            body = point["body"]
            self.assertEqual(int(np.sum(body == -1)), nodes)
            self.assertGreater(int(np.sum(body == 0)), 0)
            self.assertGreater(int(np.sum(body == 1)), 0)
            self.assertTrue(np.all(np.isnan(point["b"][body >= 0])))
            self.assertTrue(np.all(point["z"][body >= 0] == -1))
            analyzed = self.particle_files[snapshot]
            rows = list(csv.DictReader(analyzed.read_text().splitlines(), delimiter="\t"))
            ids = np.array([int(r["particle"]) for r in rows])
            np.testing.assert_allclose(point["b"][ids], [float(r["b"]) for r in rows], **FLOAT32)
            np.testing.assert_array_equal(point["z"][ids], [int(r["z_contacts"]) for r in rows])
            np.testing.assert_allclose(point["pe"][ids], [float(r["pe"]) for r in rows],
                                       **FLOAT32)
            positions = vtk_to_numpy(data.GetPoints().GetData())[ids]
            expected = np.array([[float(r[c]) for c in ("x", "y", "z")] for r in rows])
            np.testing.assert_allclose(positions, expected, **FLOAT32)

    def test_contacts_are_the_snapshots_contacts_none_spanning_the_box(self) -> None:
        datasets = collection(self.workdir / "vtk" / "base.pvd")
        box = read_polydata(datasets[2][2])
        lx = arrays(box.GetFieldData(), flat=True)["hi"][0]
        for k in range(len(self.measures)):
            data = read_polydata(datasets[3 * k + 1][2])
            cell = arrays(data.GetCellData())
            self.assertGreater(data.GetNumberOfLines(), 0)
            self.assertEqual(len(cell["fn"]), data.GetNumberOfLines())
            ends = vtk_to_numpy(data.GetPoints().GetData()).astype(float).reshape(-1, 2, 3)
            lengths = np.linalg.norm(ends[:, 1] - ends[:, 0], axis=1)
            self.assertLess(lengths.max(), 0.25 * lx)  # grains, not the box
            self.assertTrue(np.all(cell["overlap"] > 0))

    def test_file_sizes(self) -> None:
        """Bytes per grain and per contact, for docs/formats.md (printed, not asserted)."""
        datasets = collection(self.workdir / "vtk" / "base.pvd")
        grains = read_polydata(datasets[0][2]).GetNumberOfPoints()
        contacts = read_polydata(datasets[1][2]).GetNumberOfLines()
        print(f"\nVTK: {datasets[0][2].stat().st_size / grains:.1f} B per grain, "
              f"{datasets[1][2].stat().st_size / contacts:.1f} B per contact")


if __name__ == "__main__":
    unittest.main()
