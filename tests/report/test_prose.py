# SPDX-License-Identifier: Apache-2.0
"""The paragraphs claim only what the figures support (bench/report/prose.py), tested with
figures that contradict each claim."""
import unittest

import report_path  # noqa: F401 (puts bench/report on the path)
import prose


def fit(value, lo, hi, x0=1e3, x1=1e7):
    return {"enough": True, "value": value, "lo": lo, "hi": hi, "r2": 0.9, "range": [x0, x1],
            "holds": True, "points": 5, "of": 5, "reason": ""}


NO_COUNTERS = ({}, {})
RAY_COUNTERS = ({"rays": 100.0, "samples": 100.0, "ray_triangle_tests": 300.0},
                {"rays": 100.0, "samples": 100.0, "ray_triangle_tests": 450.0})


class ClaimsFollowTheInterval(unittest.TestCase):
    def test_a_negative_exponent_is_not_log_n_growth(self):
        for f in (fit(-0.08, -0.30, 0.20), fit(-0.08, -0.10, -0.06)):
            text = prose.ray_over_n("raycast:embree", f, NO_COUNTERS, None)
            self.assertNotIn("log N, so", text)
            self.assertNotIn("grows slowly", text)
            self.assertIn("-0.08" if f["hi"] < 0 else "-0.1", text)

    def test_slow_growth_is_claimed_with_its_counters(self):
        text = prose.ray_over_n("raycast:embree", fit(0.12, 0.08, 0.15), RAY_COUNTERS, None)
        self.assertIn("grows slowly", text)
        self.assertIn("log N", text)
        self.assertIn("3 ray-triangle tests per ray at the smallest measured x and 4.5", text)
        self.assertIn("0.12 [0.08, 0.15]", text)

    def test_an_uncounted_counter_is_said_to_be_uncounted(self):
        text = prose.ray_over_n("raycast:embree", fit(0.12, 0.08, 0.15), NO_COUNTERS, None)
        self.assertIn("not counted", text)

    def test_an_exponent_of_a_third_is_not_linear(self):
        text = prose.raster_over_n("raster:tiled", fit(0.34, 0.25, 0.43), NO_COUNTERS, None)
        self.assertNotIn("linearly,", text)
        self.assertIn("less than linearly", text)

    def test_linear_growth_needs_an_interval_inside_0_8_to_1_2(self):
        self.assertIn("grows linearly", prose.raster_over_n(
            "raster:tiled", fit(1.0, 0.95, 1.05), NO_COUNTERS, None))
        wide = prose.raster_over_n("raster:tiled", fit(0.9, 0.5, 1.3), NO_COUNTERS, None)
        self.assertNotIn("linearly", wide)

    def test_slope_near_1_only_where_the_interval_says_so(self):
        self.assertIn("slope near 1", prose.pixels_sentence("r", fit(0.98, 0.9, 1.05), None,
                                                            True))
        self.assertNotIn("slope near 1", prose.pixels_sentence("r", fit(0.64, 0.6, 0.7), None,
                                                               True))
        self.assertIn("0.64", prose.pixels_sentence("r", fit(0.64, 0.6, 0.7), None, True))

    def test_the_spp_list_comes_from_the_data(self):
        self.assertIn("(1 and 4)", prose.spp_intro([1, 4]))
        self.assertNotIn("16", prose.spp_intro([1, 4]))
        self.assertIn("(1, 4 and 16)", prose.spp_intro([1, 4, 16]))

    def test_two_points_give_their_ratio_not_an_exponent(self):
        no_fit = {"enough": False, "lo": None}
        ratio = {"from": 1, "to": 4, "value": 3.9, "lo": 3.7, "hi": 4.2}
        text = prose.spp_sentence("raycast:embree", no_fit, ratio, True)
        self.assertIn("too few points", text)
        self.assertIn("3.9 [3.7, 4.2] times", text)
        self.assertNotIn("linearly", text)

    def test_layers_hardly_noticed_only_when_flat(self):
        self.assertIn("hardly notices", prose.depth_sentence("ray", fit(0.01, -0.02, 0.03),
                                                             None, True, {}))
        self.assertNotIn("hardly notices", prose.depth_sentence("ray", fit(0.5, 0.4, 0.6),
                                                                None, True, {}))

    def test_deferred_overdraw_is_claimed_from_the_shaded_count(self):
        counters = {"samples": 100.0, "shaded_samples": 100.0, "depth_tests_passed": 3200.0,
                    "depth_tests_failed": 3200.0}
        text = prose.depth_sentence("deferred", fit(1.0, 0.95, 1.05), None, False, counters)
        self.assertIn("depth tests only", text)
        counters["shaded_samples"] = 3200.0
        text = prose.depth_sentence("forward", fit(1.0, 0.95, 1.05), None, False, counters)
        self.assertNotIn("depth tests only", text)
        self.assertIn("overdraw", text)

    def test_an_unresolved_crossover_gives_its_reason_not_a_number(self):
        rec = {"value": 3.2e4, "lo": 1e3, "hi": 1e6, "resolved": False,
               "reason": "its 95% interval spans a factor of 1000.0, over 4", "order": "x"}
        text = prose.crossover_sentence([rec], "frame alone")
        self.assertIn("not resolved at this noise", text)
        self.assertIn("factor of 1000", text)
        self.assertNotIn("cross (frame alone) at", text)

    def test_a_resolved_crossover_gives_its_interval(self):
        rec = {"value": 1.234e5, "lo": 0.9e5, "hi": 1.61e5, "resolved": True, "reason": None,
               "order": "raster:tiled below, raycast:embree above"}
        self.assertIn("N = 1.2e5 [0.9e5, 1.6e5]", prose.crossover_sentence([rec], "frame"))


class Growth(unittest.TestCase):
    def test_each_claim_and_its_interval(self):
        cases = [((-0.2, -0.1), "falls"), ((-0.1, 0.1), "flat"), ((-0.5, 0.8), "unclear"),
                 ((0.05, 0.2), "slow"), ((0.9, 1.1), "linear"), ((0.2, 0.5), "sublinear"),
                 ((1.3, 1.6), "superlinear"), ((0.7, 1.3), "unclear")]
        for (lo, hi), kind in cases:
            self.assertEqual(prose.growth(fit((lo + hi) / 2, lo, hi)), kind, (lo, hi))
        self.assertEqual(prose.growth({"enough": False}), "none")


if __name__ == "__main__":
    unittest.main()
