# SPDX-License-Identifier: Apache-2.0
"""Figures print no more digits than their interval supports (bench/report/rounding.py)."""
import unittest

import report_path  # noqa: F401 (puts bench/report on the path)
from rounding import figure, place_of, value_text, with_interval


class RoundsToTheInterval(unittest.TestCase):
    def test_the_last_digit_is_the_intervals_first(self):
        self.assertEqual(with_interval(0.487, 0.452, 0.512), "0.49 [0.45, 0.51]")
        self.assertEqual(with_interval(3456.0, 3200.0, 3700.0), "3500 [3200, 3700]")
        self.assertEqual(with_interval(-0.08, -0.35, 0.21), "-0.1 [-0.3, 0.2]")

    def test_a_spread_starting_with_1_keeps_two_digits(self):
        self.assertEqual(with_interval(0.14, 0.12, 0.17), "0.14 [0.12, 0.17]")
        self.assertEqual(place_of(0.14, 0.12, 0.17), -2)

    def test_the_narrower_side_decides(self):
        self.assertEqual(with_interval(1.0, 0.97, 1.5), "1.00 [0.97, 1.50]")

    def test_counts_in_scientific_notation_share_the_figures_exponent(self):
        self.assertEqual(with_interval(1.234e5, 0.9e5, 1.61e5), "1.2e5 [0.9e5, 1.6e5]")
        self.assertEqual(value_text(1.234e5, 0.9e5, 1.61e5), "1.2e5")

    def test_an_end_orders_of_magnitude_away_keeps_its_own_exponent(self):
        self.assertEqual(with_interval(3e5, 2e4, 2e7), "3e5 [2e4, 2.00e7]")

    def test_zero_prints_without_a_sign(self):
        self.assertEqual(with_interval(-0.0001, -0.008, 0.008), "0.000 [-0.008, 0.008]")

    def test_never_more_than_four_figures(self):
        self.assertEqual(with_interval(1.00001, 0.99999, 1.00003), "1.000 [1.000, 1.000]")

    def test_no_interval_says_so(self):
        self.assertEqual(with_interval(0.4873, None, None), "0.487 (no interval)")
        self.assertEqual(with_interval(2.0, 2.0, 2.0), "2 (no interval)")

    def test_a_figure_alone(self):
        self.assertEqual(figure(123456.0), "1.23e5")
        self.assertEqual(figure(16), "16")
        self.assertEqual(figure(0.3333), "0.333")


if __name__ == "__main__":
    unittest.main()
