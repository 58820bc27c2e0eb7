# SPDX-License-Identifier: Apache-2.0
"""make_report.py end to end on synthetic results (report_fixtures.py): report.json's derived
figures, report.md's plots beside it, the comparison against a baseline, an older results
file, and the memory gap's explanation."""
import json
import os
import re
import tempfile
import unittest

import report_path  # noqa: F401 (puts bench/report on the path)
import make_report
import memory
from report_fixtures import scenario


def run(tmp, name, baseline=None):
    results = os.path.join(tmp, name + ".json")
    with open(results, "w") as out:
        json.dump(scenario(name), out)
    out_dir = os.path.join(tmp, name)
    args = [results, out_dir]
    if baseline:
        path = os.path.join(tmp, baseline + ".json")
        with open(path, "w") as out:
            json.dump(scenario(baseline), out)
        args += ["--baseline", path]
    make_report.main(args)
    with open(os.path.join(out_dir, "report.json")) as f:
        derived = json.load(f)
    with open(os.path.join(out_dir, "report.md")) as f:
        md = f.read()
    return out_dir, derived, md


class Report(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        # The known curves, compared against a baseline whose raster:tiled frames were 0.8x.
        cls.dir, cls.json, cls.md = run(cls.tmp.name, "known", baseline="faster")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def crossover(self, derived, criterion):
        return [r for r in derived["crossovers"] if r["criterion"] == criterion]

    def test_the_frame_crossover_holds_the_known_one_in_its_interval(self):
        (rec,) = self.crossover(self.json, "frame")
        self.assertTrue(rec["resolved"])
        self.assertLessEqual(rec["lo"], 1e5)
        self.assertGreaterEqual(rec["hi"], 1e5)
        self.assertEqual(rec["scene"], "sphere")
        self.assertEqual(self.json["seed"], 28)

    def test_with_the_build_over_one_frame_the_lines_never_cross(self):
        (rec,) = self.crossover(self.json, "frame + build/1")
        self.assertIsNone(rec["value"])
        self.assertEqual(rec["order"], "raster:tiled faster throughout")

    def test_every_exponent_has_an_interval_or_says_why_not(self):
        by_line = {(e["plot"], e["line"]): e for e in self.json["exponents"]}
        tiled = by_line[("frame vs N (sphere)", "raster:tiled sphere")]
        self.assertLess(tiled["lo"], 1.0)
        self.assertGreater(tiled["hi"], 1.0)
        self.assertGreater(tiled["r2"], 0.99)
        streamed = by_line[("frame vs N (sphere)", "raster:tiled (streamed)")]
        self.assertFalse(streamed["enough"])
        self.assertIn("not enough points", streamed["reason"])

    def test_the_flip_is_in_report_json(self):
        (flip,) = self.json["flips"]
        # embree's pixels / 2e5 against tiled's 2 + pixels / 2e6: equal at 4.4e5 pixels; the
        # log-log interpolation between 256x256 and 1280x720 puts it a little higher.
        self.assertTrue(4e5 < flip["value"] < 5e5, flip)
        self.assertEqual(flip["order"], "raycast:embree below, raster:tiled above")

    def test_report_md_shows_the_plots_beside_it(self):
        images = re.findall(r"!\[[^\]]*\]\(([^)]+\.svg)\)", self.md)
        self.assertEqual(len(images), 7)
        for image in images:
            self.assertTrue(os.path.getsize(os.path.join(self.dir, image)) > 1000, image)

    def test_every_frame_is_in_samples_csv(self):
        with open(os.path.join(self.dir, "samples.csv")) as f:
            lines = f.read().splitlines()
        # 29 configurations x 5 repetitions x 4 frames, and a header.
        self.assertEqual(len(lines), 29 * 5 * 4 + 1)

    def test_the_baseline_lists_the_improvements(self):
        cmp = self.json["baseline"]
        names = {r["name"]: r for r in cmp["configurations"]}
        self.assertEqual(len(names), 29)
        tiled = [n for n in names if "/raster:tiled/gen:sphere?tris=1000000/" in n]
        for n in tiled:
            self.assertIn(n, cmp["regressions"])  # the baseline's 0.8x: new / old = 1.25
            self.assertGreater(names[n]["lo"], 1.0)
        for n in names:
            if "raycast:embree" in n:
                self.assertNotIn(n, cmp["improvements"] + cmp["regressions"])
        self.assertIn("Against the baseline", self.md)
        self.assertIn("geometric mean of new / old", self.md)

    def test_the_header_says_how_quiet_the_machine_was(self):
        self.assertIn("How quiet the machine was: load average 1.5 to 2.5", self.md)


class OtherResults(unittest.TestCase):
    def test_an_older_file_reads_as_one_repetition_each(self):
        with tempfile.TemporaryDirectory() as tmp:
            _, derived, md = run(tmp, "old")
        (rec,) = [r for r in derived["crossovers"] if r["criterion"] == "frame"]
        self.assertFalse(rec["resolved"])
        self.assertIn("one repetition per point", rec["reason"])
        self.assertIn("1 child process(es)", md)

    def test_noise_over_the_difference_is_not_resolved(self):
        with tempfile.TemporaryDirectory() as tmp:
            _, derived, md = run(tmp, "noisy")
        frame = [r for r in derived["crossovers"] if r["criterion"] == "frame"]
        self.assertTrue(frame)
        self.assertTrue(all(not r["resolved"] for r in frame), frame)
        self.assertIn("not resolved at this noise", md)


class MemoryGap(unittest.TestCase):
    def test_below_the_ledger_is_never_libraries(self):
        small = 4 * memory.MIB
        self.assertIn("below the ledger", memory.explain_gap(small, 0.5))
        self.assertIn("libraries", memory.explain_gap(small, 1.5))
        self.assertIn("unbooked", memory.explain_gap(64 * memory.MIB, 1.5))
        self.assertEqual(memory.explain_gap(small, 1.05), "within 10%")


if __name__ == "__main__":
    unittest.main()
