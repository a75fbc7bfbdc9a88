"""ibdem.traces: traces.csv read per grain (full digits kept, a cut-short last line dropped), the
log's wall times and stop condition, and the step-weighted window mean of the validation
post-processing (validation/ten_cate/post.py, validation/drag_sphere/post.py)."""
import os
import tempfile
import unittest

from ibdem.traces import read_run_log, read_traces, window_mean

HEADER = ("time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz,fluid_fx,fluid_fy,fluid_fz,"
          "fluid_tx,fluid_ty,fluid_tz\n")

LOG = """[      0.0 s] ibdem 0.1.0 run: case.toml -> out
[      0.6 s] t = 0.0010 s / 1.8080 s (  0.1%)  52.8 steps/s  elapsed 0.0s  ETA 1.9s
[     10.9 s] stop condition at t = 1.421 s: the grains' kinetic energy, 4.3e-13 J, is below 1e-08 J (stop.kinetic_energy_below)
[     11.3 s] done: t = 1.4210 s / 1.8080 s (78.6%)  130.0 steps/s  elapsed 10.9s  ETA 0.0s
[     11.4 s] coupled step, mean wall time over 1421 steps: fluid 7.18 ms, IB 0.03 ms, DEM (100 sub-steps) 0.30 ms
[     11.4 s] finished; outputs in out
"""


def row(t, gid, z, fx):
    vals = [t, gid, 0.05, 0.05, z] + [0.0] * 12 + [fx] + [0.0] * 5
    return ",".join(repr(v) for v in vals) + "\n"


class TracesTest(unittest.TestCase):
    def test_read_traces_per_grain(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "traces.csv")
            with open(p, "w") as f:
                f.write(HEADER)
                f.write(row(0.0, 0, 0.1275, 0.0))
                f.write(row(0.0, 3, 0.2, 1.0))
                f.write(row(0.001000000000000002, 0, 0.12749929928571432, 0.0013368077746399901))
                f.write("0.002,0,0.05")  # cut short: dropped
            tr = read_traces(p)
            self.assertEqual(sorted(tr), [0, 3])
            self.assertEqual(len(tr[0]["time"]), 2)
            self.assertEqual(tr[0]["z"][1], 0.12749929928571432)  # every digit kept
            self.assertEqual(tr[0]["fluid_fx"][1], 0.0013368077746399901)
            self.assertNotIn("id", tr[0])

    def test_read_run_log(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "log.txt")
            with open(p, "w") as f:
                f.write(LOG)
            log = read_run_log(p)
            self.assertEqual(log["wall_s"], 11.4)
            self.assertAlmostEqual(log["wall_s_loop"], 10.7)
            self.assertEqual(log["steps_timed"], 1421)
            self.assertEqual((log["fluid_ms"], log["ib_ms"], log["dem_ms"]), (7.18, 0.03, 0.30))
            self.assertEqual(log["dem_substeps"], 100)
            self.assertEqual(log["stop_time"], 1.421)
            self.assertIn("kinetic energy", log["stop_reason"])
            self.assertTrue(log["finished"])

    def test_read_run_log_threshold_stop(self):
        # the ten Cate cases' gap stop (stop.quantity = "grain0.z", stop.below)
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "log.txt")
            with open(p, "w") as f:
                f.write(LOG.replace(
                    "the grains' kinetic energy, 4.3e-13 J, is below 1e-08 J "
                    "(stop.kinetic_energy_below)",
                    "grain0.z = 0.008976536694642769 is below 0.009 (stop.below)"))
            log = read_run_log(p)
            self.assertEqual(log["stop_time"], 1.421)
            self.assertEqual(log["stop_reason"],
                             "grain0.z = 0.008976536694642769 is below 0.009 (stop.below)")
            self.assertTrue(log["finished"])

    def test_window_mean(self):
        t = [0.0, 1.0, 2.0, 4.0]
        y = [9.0, 1.0, 2.0, 5.0]
        m = window_mean(t, y, 2.0)  # samples with t >= 2: 2 (weight 1), 5 (weight 2)
        self.assertAlmostEqual(m["mean"], (2.0 * 1 + 5.0 * 2) / 3)
        self.assertEqual((m["min"], m["max"]), (2.0, 5.0))
        self.assertAlmostEqual(m["weight"], 3.0)
        self.assertAlmostEqual(m["std"], (((2 - 4) ** 2 * 1 + (5 - 4) ** 2 * 2) / 3) ** 0.5)


if __name__ == "__main__":
    unittest.main()
