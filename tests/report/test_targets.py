# SPDX-License-Identifier: Apache-2.0
"""The targets against the peers (bench/report/targets.py): met only with the interval's upper
end inside the limit, robust=off against viewer_stream, Phong / store-only as a figure."""
import unittest

import report_path  # noqa: F401 (puts bench/report on the path)
import samples
import targets
from report_fixtures import Sweep

BUNNY = "/usr/share/glmark2/models/bunny.obj"


def configurations(entries):
    sweep = Sweep(seed=3, reps=6, sigma_rep=0.0, sigma_frame=0.0, shared_noise=False)
    for renderer, ms, sigma in entries:
        sweep.sigma_rep = sigma
        sweep.add("peers_bunny", "peers", BUNNY, renderer, 1, 1920, 1080, 1, ms)
    reps = {}
    for e in sweep.document()["benchmarks"]:
        if e.get("run_type") == "iteration":
            reps.setdefault(e["run_name"], []).append(samples.Repetition(e))
    return [samples.Configuration(n, rs) for n, rs in reps.items()]


def row(records, target):
    return [r for r in records if r["target"].startswith(target) and r["scene"] == "bunny"][0]


class Targets(unittest.TestCase):
    def test_tiled_against_llvmpipe_app_counts_the_intervals_upper_end(self):
        met = targets.records(configurations([("raster:tiled", 40.0, 0.01),
                                              ("llvmpipe_app", 100.0, 0.01)]), 1)
        r = row(met, "raster:tiled <= 0.45x llvmpipe_app")
        self.assertTrue(r["resolved"])
        self.assertTrue(r["verdict"].startswith("met"))
        self.assertLess(r["hi"], 0.45)
        near = targets.records(configurations([("raster:tiled", 44.0, 0.2),
                                               ("llvmpipe_app", 100.0, 0.2)]), 1)
        r = row(near, "raster:tiled <= 0.45x llvmpipe_app")
        self.assertFalse(r["resolved"])
        self.assertIn("not resolved at this noise", r["verdict"])
        over = targets.records(configurations([("raster:tiled", 60.0, 0.01),
                                               ("llvmpipe_app", 100.0, 0.01)]), 1)
        self.assertEqual(row(over, "raster:tiled <= 0.45x")["verdict"], "not met")

    def test_robust_off_against_viewer_stream_with_robust_modes_cost(self):
        records = targets.records(configurations([
            ("raycast:embree", 30.0, 0.01), ("raycast:embree robust=off", 24.0, 0.01),
            ("viewer_stream", 25.0, 0.01)]), 1)
        r = row(records, "raycast:embree robust=off <= 1.0x viewer_stream")
        self.assertAlmostEqual(r["value"], 24.0 / 25.0, delta=0.02)
        self.assertAlmostEqual(r["robust_cost"]["value"], 30.0 / 24.0, delta=0.03)
        self.assertTrue(r["verdict"].startswith("met"))

    def test_without_robust_off_the_target_has_no_data(self):
        records = targets.records(configurations([("raycast:embree", 30.0, 0.01),
                                                  ("viewer_stream", 25.0, 0.01)]), 1)
        r = row(records, "raycast:embree robust=off")
        self.assertIsNone(r["value"])
        self.assertIn("robust=off not in these results", r["verdict"])

    def test_phong_over_store_only_is_a_figure_without_a_target(self):
        records = targets.records(configurations([("raycast:embree", 30.0, 0.01),
                                                  ("embree_store", 25.0, 0.01)]), 1)
        r = row(records, "Phong / store-only")
        self.assertIsNone(r["limit"])
        self.assertEqual(r["verdict"], "a figure, no target")
        self.assertAlmostEqual(r["value"], 1.2, delta=0.03)


if __name__ == "__main__":
    unittest.main()
