"""The package on the synthetic run folder of fixture.py (known answers; no simulation):
the reader, the engineering outputs, the wall-wear map, the report, the ParaView state text and
the runner (with a stand-in program). Oracles and tolerances are stated per test."""
import csv
import json
import math
import os
import re
import shutil
import stat
import tempfile
import unittest

import numpy as np

os.environ.setdefault("MPLBACKEND", "Agg")
os.environ["IBDEM_PROGRESS"] = "0"

import ibdem  # noqa: E402
from ibdem import engineering, paraview, report, runner, wear  # noqa: E402
from ibdem.tests import fixture as fx  # noqa: E402


class FixtureTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="ibdem_pkg_")
        cls.path = fx.make_run(os.path.join(cls.tmp, "run"))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def run_(self):
        return ibdem.Run(self.path)

    # --- reader: exact round trip of what fixture.py wrote ----------------------------------
    def test_reader(self):
        run = self.run_()
        frames = run.particle_frames()
        self.assertEqual([f.n for f in frames], [3, 4, 5, 6, 6])
        np.testing.assert_array_equal(frames[2].x, fx.grain_x(2, 5))
        np.testing.assert_array_equal(frames[2].v[:, 0], fx.V)
        c = run.contact_frames()[1]
        self.assertEqual(int(c.wall.sum()), 4)
        i, j = ibdem.reader.contact_indices(frames[1], c)
        self.assertEqual(list(i), [0, 1, 2, 3, 0])
        self.assertEqual(list(j), [-1, -1, -1, -1, 1])
        self.assertEqual(list(run.series()["grains"]), [3, 4, 5, 6, 6])
        img = run.fluid_image("fluid_mean.vti")
        self.assertEqual(img.arrays["mean_pressure"].shape, img.cells[::-1])

    # --- engineering: holdup and slip exact; gradient of a linear field (1 %) ---------------
    def test_engineering(self):
        rows, _, _ = engineering.analyse(self.run_(), progress=False)
        by = {r["section"]: r for r in rows}
        A = math.pi * fx.R ** 2
        vp = 4 / 3 * math.pi * fx.r ** 3
        H = np.mean([3, 4, 5, 6, 6]) * vp / (A * 0.0635)
        self.assertAlmostEqual(by["horizontal"]["holdup"], H, places=12)
        self.assertAlmostEqual(by["horizontal"]["u_grain"], fx.V, places=12)
        ul = (0.06 - H * fx.V) / (1 - H)
        self.assertAlmostEqual(by["horizontal"]["slip_ratio"], ul / fx.V, places=10)
        self.assertEqual(by["riser"]["holdup"], 0.0)
        for name in ("horizontal", "bend", "riser"):
            self.assertAlmostEqual(by[name]["dpdl_mixture"] / fx.G, 1.0, delta=0.01, msg=name)
        self.assertAlmostEqual(by["horizontal"]["dpdl_water"], 32e-3 * 0.06 / fx.D ** 2, places=12)
        self.assertTrue(math.isnan(by["bend"]["dpdl_water"]))
        # the study table: the stored water reference interpolated a U + b U^2 through 3 points
        tab = {0.06: 1.0, 0.08: 2.0, 0.10: 3.0}
        self.assertEqual(engineering.water_gradient(tab, 0.08), 2.0)
        us = np.array([0.06, 0.08, 0.10])
        a, b = np.linalg.lstsq(np.column_stack([us, us ** 2]), [1, 2, 3], rcond=None)[0]
        self.assertAlmostEqual(engineering.water_gradient(tab, 0.07), a * 0.07 + b * 0.0049)

    # --- wear: the areas tile the wall; one known sliding contact per grain ----------------
    def test_wear(self):
        run = self.run_()
        mesh = wear.WallMesh(run.pipe)
        self.assertAlmostEqual(mesh.area.sum(), 2 * math.pi * fx.R * run.pipe.length, places=12)
        mesh, sums, duration, used = wear.accumulate(run, progress=False)
        self.assertEqual(used, 5)
        self.assertAlmostEqual(duration, 5 * fx.DT, places=12)
        contacts = sum([3, 4, 5, 6, 6])
        self.assertAlmostEqual(sums["shear"].sum(), contacts * fx.FT * fx.V * fx.DT, places=15)
        self.assertAlmostEqual(sums["archard"].sum(), contacts * fx.FN * fx.V * fx.DT, places=15)
        self.assertEqual(sums["impact"].sum(), 0.0)  # v_n = 0: sliding, no approach
        # every contact is at the bottom (theta = 0: e_bend = -z in the horizontal leg)
        self.assertEqual(float(sums["shear"][:, 1:].sum()), 0.0)
        out = os.path.join(self.tmp, "wear")
        summary = dict((q, v) for q, v, _, _ in wear.write(run, out, progress=False))
        self.assertEqual(summary["wear_max_theta"], 5.0)
        _, arrays = ibdem.read_vtk_xml(os.path.join(out, "wear.vtp"))
        self.assertEqual(len(arrays["CellData"]["shear_work"]), mesh.area.size)
        with open(os.path.join(out, "wear.csv")) as f:
            self.assertEqual(len(list(csv.reader(f))), mesh.area.size + 1)

    def test_wear_from_the_in_run_table(self):
        """RUN/wall_wear.csv (the program's accumulator, src/dem/wall_wear.hpp) is used as is."""
        run_copy = os.path.join(self.tmp, "run_inrun")
        shutil.copytree(self.path, run_copy)
        run = ibdem.Run(run_copy)
        mesh = wear.WallMesh(run.pipe)
        ns, nt = mesh.shape
        with open(os.path.join(run_copy, "wall_wear.csv"), "w") as f:
            f.write(",".join(wear.IN_RUN_COLUMNS) + "\n")
            for i in range(ns):
                for j in range(nt):
                    shear = 1e-3 if (i, j) == (3, 5) else 0.0
                    f.write(f"{i},{j},{mesh.s_edges[i]!r},{mesh.s_edges[i + 1]!r},{10 * j},{10 * j + 10},"
                            f"{mesh.area[i, j]!r},0,{shear!r},0,0,2.5\n")
        out = os.path.join(self.tmp, "wear_inrun")
        summary = {q: v for q, v, _, _ in wear.write(run, out, progress=False)}
        self.assertIn("in-run", summary["wear_source"])
        self.assertEqual(summary["wear_shear_work_total"], 1e-3)
        self.assertEqual(summary["wear_max_theta"], 55.0)
        self.assertEqual(summary["wear_duration"], 2.5)

    # --- report: the page holds the frames, the series and the sections --------------------
    def test_report(self):
        run_copy = os.path.join(self.tmp, "run_report")
        shutil.copytree(self.path, run_copy)
        path = report.build(run_copy, progress=False)
        page = open(path).read()
        self.assertIn("Headline numbers", page)
        self.assertIn("Engineering outputs", page)
        self.assertNotIn("src=\"http", page)  # nothing fetched
        blob = re.search(r"<script type='application/json' id='ibdem-data'>(.*?)</script>", page, re.S)
        data = json.loads(blob.group(1))
        self.assertEqual([len(f["x"]) // 3 for f in data["frames"]], [3, 4, 5, 6, 6])
        self.assertEqual(data["frames"][1]["x"][:3], [round((0.008 + fx.V * fx.DT) / 1e-5), 0, round(-(fx.R - fx.r) / 1e-5)])
        self.assertEqual(len(data["series"]["time"]), 5)
        self.assertTrue(os.path.exists(os.path.join(run_copy, "analysis", "wear.csv")))

    # --- ParaView state: the script names the run's files ----------------------------------
    def test_paraview_state_text(self):
        run_copy = os.path.join(self.tmp, "run_pv")
        shutil.copytree(self.path, run_copy)
        p = paraview.write(run_copy)[0]
        text = open(p).read()
        compile(text, p, "exec")
        for name in ("particles.pvd", "contacts.pvd", "fluid_y0.pvd", "fluid.pvd"):
            self.assertIn(name, text)


class RunnerTest(unittest.TestCase):
    def test_toml_values(self):
        self.assertEqual(runner.toml_value(2), "2")
        self.assertEqual(runner.toml_value(0.5), "0.5")
        self.assertEqual(runner.toml_value("fluid"), '"fluid"')
        self.assertEqual(runner.toml_value('"fluid"'), '"fluid"')
        self.assertEqual(runner.toml_value("1e-3"), "1e-3")
        self.assertEqual(runner.toml_value(True), "true")
        self.assertEqual(runner.toml_value([1, 2]), "[1, 2]")
        self.assertEqual(runner.set_args({"time.end": 2}), ["--set", "time.end=2"])

    def test_run_and_sweep_with_a_stand_in_program(self):
        tmp = tempfile.mkdtemp(prefix="ibdem_runner_")
        try:
            exe = os.path.join(tmp, "fake_ibdem")
            with open(exe, "w") as f:  # prints progress lines as the program does, echoes its sets
                f.write("#!/bin/sh\nfor p in 10.0 50.0 100.0; do echo \"[ 0.1 s] t = 1 s / 2 s ( $p%)\"; done\n"
                        "echo \"$@\" > \"$4/args.txt\"\n")
            os.chmod(exe, os.stat(exe).st_mode | stat.S_IEXEC)
            seen = []
            r = runner.run_case("case.toml", os.path.join(tmp, "a"), {"time.end": 2}, exe=exe,
                                progress=False, on_line=lambda line, pct: seen.append(pct))
            self.assertEqual(r.returncode, 0)
            self.assertEqual(seen, [10.0, 50.0, 100.0])
            with open(os.path.join(tmp, "a", "args.txt")) as f:
                self.assertIn("--set time.end=2", f.read())
            rows = runner.sweep("case.toml", os.path.join(tmp, "sw"),
                                {"insertion.rate": [25, 50], "inlet.velocity": [0.06, 0.08]},
                                exe=exe, progress=False)
            self.assertEqual(len(rows), 4)
            with open(os.path.join(tmp, "sw", "sweep.csv")) as f:
                table = list(csv.DictReader(f))
            self.assertEqual([t["insertion.rate"] for t in table], ["25", "25", "50", "50"])
            with open(os.path.join(tmp, "sw", "rate=50_velocity=0.08", "args.txt")) as f:
                args = f.read()
            self.assertIn("insertion.rate=50", args)
            self.assertIn("inlet.velocity=0.08", args)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
