# SPDX-License-Identifier: Apache-2.0
"""Two runs side by side (bench/report/baseline.py): changes found, and no more false ones than
the test's level allows."""
import unittest

import report_path  # noqa: F401 (puts bench/report on the path)
import baseline
import samples
from report_fixtures import SPHERE, Sweep


def results(seed, scale, configurations=40, reps=5, old=False):
    sweep = Sweep(seed=seed, reps=reps, sigma_rep=0.05, shared_noise=False, old=old)
    for n in range(1, configurations + 1):
        sweep.add("g", "triangles", SPHERE, "raster:tiled", n * 1000, 640, 480, 1, scale * 10.0)
    doc = sweep.document()
    reps_by = {}
    for e in doc["benchmarks"]:
        if e.get("run_type", "iteration") == "iteration":
            reps_by.setdefault(e["run_name"], []).append(samples.Repetition(e))
    configs = [samples.Configuration(n, rs) for n, rs in reps_by.items()]
    return samples.Results(doc["context"], configs, [])


class Baseline(unittest.TestCase):
    def test_the_same_distribution_flags_few(self):
        cmp = baseline.compare(results(1, 1.0), results(2, 1.0), 28)
        flagged = len(cmp["regressions"]) + len(cmp["improvements"])
        self.assertLessEqual(flagged, 6)  # 40 at 5%: 2 expected
        gm = cmp["geometric_mean"]
        self.assertLess(gm["lo"], 1.0)
        self.assertGreater(gm["hi"], 1.0)

    def test_a_slowdown_of_a_fifth_is_found_everywhere(self):
        cmp = baseline.compare(results(1, 1.0), results(2, 1.2), 28)
        self.assertGreaterEqual(len(cmp["regressions"]), 36)  # 5 against 5 of 5% noise
        self.assertEqual(cmp["improvements"], [])
        row = cmp["configurations"][0]
        self.assertEqual(row["samples"], "repetitions")
        self.assertLess(row["lo"], 1.2 * 1.1)
        self.assertGreater(cmp["geometric_mean"]["lo"], 1.1)

    def test_one_repetition_each_compares_the_frames(self):
        cmp = baseline.compare(results(1, 1.0, 3, old=True), results(2, 0.7, 3, old=True), 28)
        self.assertEqual(cmp["configurations"][0]["samples"], "frames")
        self.assertEqual(cmp["configurations"][0]["old_samples"], 1)

    def test_only_shared_configurations_are_compared(self):
        cmp = baseline.compare(results(1, 1.0, 3), results(2, 1.0, 5), 28)
        self.assertEqual(len(cmp["configurations"]), 3)
        self.assertEqual(len(cmp["only_new"]), 2)


if __name__ == "__main__":
    unittest.main()
