# SPDX-License-Identifier: Apache-2.0
"""The report's statistics against known values (bench/report/stats.py)."""
import itertools
import math
import random
import unittest

import report_path  # noqa: F401 (puts bench/report on the path)
from stats import (fit_power_law, interval, make_rng, mann_whitney_u, quantile, ranks,
                   ratio_of_medians, t975)


def brute_force_p(xs, ys):
    """Two-sided exact p of U by listing every way to split the pooled values."""
    pooled = list(xs) + list(ys)
    n1 = len(xs)

    def u_of(group):
        return sum(1.0 if a > b else 0.5 if a == b else 0.0 for a in group
                   for b in [pooled[i] for i in range(len(pooled)) if i not in chosen])
    u = sum(1.0 if a > b else 0.5 if a == b else 0.0 for a in xs for b in ys)
    mid = n1 * len(ys) / 2.0
    count = extreme = 0
    for chosen in itertools.combinations(range(len(pooled)), n1):
        other = u_of([pooled[i] for i in chosen])
        count += 1
        extreme += abs(other - mid) >= abs(u - mid) - 1e-12
    return u, extreme / count


class MannWhitney(unittest.TestCase):
    def test_the_textbook_example(self):
        # SciPy's documented example (mannwhitneyu): U = 17, exact two-sided p = 0.1111.
        males = [19, 22, 16, 29, 24]
        females = [20, 11, 17, 12]
        u, p = mann_whitney_u(males, females)
        self.assertEqual(u, 17.0)
        self.assertAlmostEqual(p, 14 / 126, places=12)

    def test_exact_p_matches_counting_every_split(self):
        rng = random.Random(3)
        for n1, n2 in ((3, 4), (5, 5), (2, 7), (6, 3)):
            xs = [rng.random() for _ in range(n1)]
            ys = [rng.random() + 0.3 for _ in range(n2)]
            u, p = mann_whitney_u(xs, ys)
            bu, bp = brute_force_p(xs, ys)
            self.assertEqual(u, bu)
            self.assertAlmostEqual(p, bp, places=12, msg=(n1, n2))

    def test_the_normal_approximation_with_ties_is_close_to_counting(self):
        xs = [1, 2, 2, 3, 3, 3, 4, 5, 5, 6]
        ys = [3, 4, 4, 5, 6, 6, 7, 7, 8, 8]
        u, p = mann_whitney_u(xs, ys)
        bu, bp = brute_force_p(xs, ys)
        self.assertEqual(u, bu)
        self.assertLess(abs(p - bp), 0.01)

    def test_large_samples_from_one_distribution_are_not_significant(self):
        rng = random.Random(5)
        xs = [rng.gauss(10, 1) for _ in range(200)]
        ys = [rng.gauss(10, 1) for _ in range(200)]
        self.assertGreater(mann_whitney_u(xs, ys)[1], 0.05)
        zs = [y * 1.05 for y in ys]
        self.assertLess(mann_whitney_u(xs, zs)[1], 1e-3)

    def test_ranks_share_ties(self):
        self.assertEqual(ranks([10, 20, 20, 5]), [2.0, 3.5, 3.5, 1.0])


class PowerLaws(unittest.TestCase):
    def test_an_exact_power_law(self):
        xs = [1e3, 1e4, 1e5, 1e6]
        b, a, se, r2 = fit_power_law(xs, [3.0 * x ** 0.7 for x in xs])
        self.assertAlmostEqual(b, 0.7, places=12)
        self.assertAlmostEqual(math.exp(a), 3.0, places=9)
        self.assertAlmostEqual(se, 0.0, places=9)
        self.assertAlmostEqual(r2, 1.0, places=12)

    def test_t_quantiles(self):
        self.assertEqual(t975(1), 12.706)
        self.assertEqual(t975(30), 2.042)
        self.assertAlmostEqual(t975(120), 1.980, places=3)  # tables: 1.980


class Bootstrap(unittest.TestCase):
    def test_quantiles_interpolate_like_numpy(self):
        self.assertEqual(quantile([1, 2, 3, 4], 0.5), 2.5)
        self.assertEqual(quantile([1, 2, 3, 4], 0.25), 1.75)

    def test_the_same_seed_gives_the_same_interval_and_another_another(self):
        rng = random.Random(2)
        xs = [rng.gauss(1.0, 0.1) for _ in range(20)]
        ys = [rng.gauss(2.0, 0.1) for _ in range(20)]
        a = ratio_of_medians(make_rng(1, "x"), xs, ys)
        self.assertEqual(a, ratio_of_medians(make_rng(1, "x"), xs, ys))
        self.assertNotEqual(a, ratio_of_medians(make_rng(2, "x"), xs, ys))
        self.assertLess(a[1], a[0])
        self.assertLess(a[0], a[2])

    def test_the_interval_covers_the_truth_about_95_percent_of_the_time(self):
        rng = random.Random(11)
        covered = 0
        for trial in range(200):
            xs = [rng.gauss(0, 1) for _ in range(30)]
            reps = [sum(rng.choice(xs) for _ in xs) / len(xs) for _ in range(400)]
            lo, hi = interval(reps)
            covered += lo <= 0.0 <= hi
        self.assertGreater(covered, 170)
        self.assertLess(covered, 200)


if __name__ == "__main__":
    unittest.main()
