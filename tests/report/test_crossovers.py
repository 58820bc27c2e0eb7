# SPDX-License-Identifier: Apache-2.0
"""Crossovers from paired ratios and exponents from at least three points
(bench/report/crossovers.py, exponents.py), on synthetic results with known answers."""
import math
import random
import unittest

import report_path  # noqa: F401 (puts bench/report on the path)
import crossovers
import exponents
import samples
from report_fixtures import SPHERE, Sweep


def results_of(sweep):
    doc = sweep.document()
    reps = {}
    for e in doc["benchmarks"]:
        if e.get("run_type", "iteration") == "iteration":
            reps.setdefault(e["run_name"], []).append(samples.Repetition(e))
    return [samples.Configuration(n, rs) for n, rs in reps.items()]


def ratios(sweep):
    return crossovers.paired_ratios(results_of(sweep), "raycast:embree", "raster:tiled",
                                    lambda c: c.entry["triangles"])


def two_lines(sweep, ns, ray_ms, raster_ms):
    for n in ns:
        sweep.add("t", "triangles", SPHERE, "raycast:embree", n, 1920, 1080, 1, ray_ms(n))
        sweep.add("t", "triangles", SPHERE, "raster:tiled", n, 1920, 1080, 1, raster_ms(n))
    return sweep


NS = (1000, 10000, 100000, 1000000)


class Crossovers(unittest.TestCase):
    def test_a_known_crossing_lies_in_its_interval(self):
        sweep = two_lines(Sweep(seed=4, sigma_rep=0.2, sigma_frame=0.02),
                          (1e3, 1e4, 1e6, 1e7), lambda n: 10.0, lambda n: n / 1e4)
        found = crossovers.find(ratios(sweep), 1, ("t",), "raycast:embree", "raster:tiled")
        (rec,) = found["records"]
        self.assertTrue(rec["resolved"], rec["reason"])
        self.assertLessEqual(rec["lo"], 1e5)
        self.assertGreaterEqual(rec["hi"], 1e5)
        self.assertEqual(rec["order"], "raster:tiled below, raycast:embree above")
        self.assertEqual(rec["bracket"], [1e4, 1e6])

    def test_pairs_cancel_the_noise_both_saw(self):
        # 30% noise per repetition, shared by the two renderers of a pair: the ratio is exact.
        sweep = two_lines(Sweep(seed=5, sigma_rep=0.3, sigma_frame=0.0), NS, lambda n: 10.0,
                          lambda n: n / 1e4)
        (rec,) = crossovers.find(ratios(sweep), 1, ("t",), "a", "b")["records"]
        self.assertAlmostEqual(rec["lo"], 1e5, delta=1.0)
        self.assertAlmostEqual(rec["hi"], 1e5, delta=1.0)

    def test_a_ratio_within_the_noise_everywhere_is_not_resolved(self):
        # Equal frames, 30% noise per repetition: a resolved crossover is a false one, which
        # 95% intervals at four points allow about once in 40 sweeps.
        false = 0
        for seed in range(20):
            sweep = two_lines(Sweep(seed=seed, sigma_rep=0.3, shared_noise=False), NS,
                              lambda n: 10.0, lambda n: 10.0)
            records = crossovers.find(ratios(sweep), 1, ("t",), "a", "b")["records"]
            self.assertTrue(records)
            false += any(r["resolved"] and r["value"] is not None for r in records)
            for rec in records:
                if not rec["resolved"]:
                    self.assertIn("contains 1 at every measured x", rec["reason"])
        self.assertLessEqual(false, 2)

    def test_a_crossover_whose_interval_spans_over_a_factor_of_4_is_not_resolved(self):
        # The ratio barely moves with N (N^0.05 against a flat line): noise of 5% per
        # repetition moves the crossing by a factor of several.
        sweep = two_lines(Sweep(seed=7, sigma_rep=0.1, shared_noise=False, reps=8),
                          (1e2, 1e4, 1e6, 1e8), lambda n: 10.0 * (n / 1e5) ** 0.04,
                          lambda n: 10.0)
        records = crossovers.find(ratios(sweep), 1, ("t",), "a", "b")["records"]
        self.assertTrue(any(not r["resolved"] for r in records), records)
        reasons = " ".join(r["reason"] or "" for r in records)
        self.assertTrue("factor" in reasons or "open" in reasons or "contains 1" in reasons,
                        reasons)

    def test_no_crossing_says_who_is_faster_throughout(self):
        sweep = two_lines(Sweep(seed=8), NS, lambda n: 1.0, lambda n: 2.0)
        (rec,) = crossovers.find(ratios(sweep), 1, ("t",), "ray", "raster")["records"]
        self.assertIsNone(rec["value"])
        self.assertTrue(rec["resolved"])
        self.assertEqual(rec["order"], "ray faster throughout")

    def test_one_repetition_per_point_has_no_interval(self):
        sweep = two_lines(Sweep(old=True), NS, lambda n: 10.0, lambda n: n / 1e4)
        (rec,) = crossovers.find(ratios(sweep), 1, ("t",), "a", "b")["records"]
        self.assertAlmostEqual(rec["value"], 1e5, delta=5e3)
        self.assertFalse(rec["resolved"])
        self.assertIn("no interval", rec["reason"])

    def test_repetitions_pair_by_index_and_pair_key(self):
        sweep = two_lines(Sweep(seed=9, reps=3), (1000,), lambda n: 4.0, lambda n: 2.0)
        points = ratios(sweep)
        self.assertEqual(list(points), [1000])
        self.assertEqual(len(points[1000]), 3)
        for r in points[1000]:
            self.assertAlmostEqual(r, 2.0, delta=0.1)

    def test_the_seed_fixes_the_interval(self):
        sweep = two_lines(Sweep(seed=4, sigma_rep=0.2, shared_noise=False, reps=15), NS,
                          lambda n: 10.0, lambda n: n / 1e4)
        a = crossovers.find(ratios(sweep), 1, ("t",), "a", "b")["records"]
        self.assertEqual(a, crossovers.find(ratios(sweep), 1, ("t",), "a", "b")["records"])
        self.assertNotEqual(a, crossovers.find(ratios(sweep), 2, ("t",), "a", "b")["records"])


class Exponents(unittest.TestCase):
    def test_two_points_are_not_enough(self):
        fit = exponents.fit({1.0: [1.0, 1.1], 4.0: [4.0, 4.2]}, 1, ("t",))
        self.assertFalse(fit["enough"])
        self.assertIn("not enough points", fit["reason"])
        self.assertIsNone(fit["value"])

    def test_three_points_of_a_power_law(self):
        rng = random.Random(1)
        points = {x: [x ** 0.5 * math.exp(rng.gauss(0, 0.02)) for _ in range(5)]
                  for x in (1e2, 1e4, 1e6)}
        fit = exponents.fit(points, 1, ("t",))
        self.assertTrue(fit["enough"])
        self.assertLess(fit["lo"], 0.5)
        self.assertGreater(fit["hi"], 0.5)
        self.assertLess(fit["hi"] - fit["lo"], 0.1)
        self.assertGreater(fit["r2"], 0.99)
        self.assertEqual(fit["points"], 3)

    def test_the_interval_includes_the_residuals_of_a_bent_curve(self):
        # A fixed cost then linear growth: no power law holds, so the t interval is wide.
        points = {x: [5.0 + x / 1e4] for x in (1e2, 1e3, 1e4, 1e5, 1e6)}
        fit = exponents.fit(points, 1, ("t",))
        self.assertTrue(fit["enough"])
        self.assertGreater(fit["hi"] - fit["lo"], 0.1)

    def test_too_few_points_give_the_ratio_between_them(self):
        rec = exponents.ratio_between({1: [2.0, 2.0, 2.2], 4: [8.0, 8.1, 7.9]}, 1, ("t",))
        self.assertAlmostEqual(rec["value"], 4.0 / 1.0 * 1.0, delta=0.2)
        self.assertLessEqual(rec["lo"], rec["value"])
        self.assertGreaterEqual(rec["hi"], rec["value"])


if __name__ == "__main__":
    unittest.main()
