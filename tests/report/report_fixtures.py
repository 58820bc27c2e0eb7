# SPDX-License-Identifier: Apache-2.0
"""Synthetic results of `rvr bench`, with known answers, for testing the report without running
the bench.

Results in the schema samples.py reads: per configuration K repetition entries of M timed
frames each ("frame_ms"), rvr_config with "pair" and "order_index", aggregates beside them; or
an older file's one entry per configuration (old=True). Each frame is the configuration's
model time times a log-normal factor per repetition (sigma_rep, shared by the two renderers of
a pair when shared_noise is set: the machine's minute that both saw) and one per frame
(sigma_frame), drawn from a seeded generator.

    /usr/bin/python3 tests/report/report_fixtures.py SCENARIO OUT.json

SCENARIO: known (the curves test_perf_report.cpp checks), noisy (the two renderers within the
noise of each other at every N), old (known, as an older file), faster (known, another build's,
with raster:tiled's frames 0.8x and every other frame the same).
"""
import json
import math
import random
import sys


def name_of(group, renderer, scene, width, height, spp, stream):
    return f"{group}/{renderer}/{scene}/{width}x{height}/spp:{spp}" + ("/stream" if stream else "")


class Sweep:
    def __init__(self, seed=1, reps=5, frames=4, sigma_rep=0.02, sigma_frame=0.01,
                 shared_noise=True, old=False):
        self.rng = random.Random(seed)
        self.reps, self.frames = reps, frames
        self.sigma_rep, self.sigma_frame = sigma_rep, sigma_frame
        self.shared_noise, self.old = shared_noise, old
        self.entries = []
        self.order = 0
        self.pair_noise = {}

    def add(self, group, axis, family, renderer, n, width, height, spp, frame_ms, build_ms=0.0,
            stream=False, counters=None, ledger=None, noisy=False, triangles=None):
        """Every repetition of one configuration; frame_ms and build_ms are the model's."""
        scene = family.replace("{n}", str(n))
        base = renderer.split("+")[0]
        name = name_of(group, renderer, scene, width, height, spp, stream)
        pair = {"group": group, "n": n, "size": f"{width}x{height}", "spp": spp,
                "stream": stream}
        ray = base.startswith("raycast:")
        pixels = width * height
        ledger = ledger or {"framebuffers": pixels * spp * 20.0,
                            "geometry": 0.0 if stream else n * 36.0,
                            "bvh" if ray else "bins": (0.0 if stream else n) * (64.0 if ray else 8.0)}
        total = sum(ledger.values())
        reps = 1 if self.old else self.reps
        for k in range(reps):
            key = (json.dumps(pair, sort_keys=True), k)
            if self.shared_noise and key in self.pair_noise:
                rep_factor = self.pair_noise[key]
            else:
                rep_factor = math.exp(self.rng.gauss(0.0, self.sigma_rep))
                self.pair_noise[key] = rep_factor
            frames = [frame_ms * rep_factor * math.exp(self.rng.gauss(0.0, self.sigma_frame))
                      for _ in range(1 if self.old else self.frames)]
            e = {"name": name, "run_name": name, "iterations": len(frames),
                 "real_time": sum(frames) / len(frames), "cpu_time": sum(frames) / len(frames),
                 "time_unit": "ms", "label": renderer,
                 "triangles": n if triangles is None else triangles, "pixels": pixels,
                 "spp": spp, "n": n, "build_per_scene": 1 if ray else 0,
                 "build_ms": build_ms * rep_factor, "render_ms": frame_ms, "load_ms": 1.0,
                 "write_ms": 1.0, "child_wall_ms": 100.0, "startup_ms": 5.0,
                 "unaccounted_ms": 1.0, "ledger_total_peak_bytes": total,
                 "rss_baseline_bytes": 20 << 20, "rss_peak_bytes": (20 << 20) + 1.05 * total,
                 "rss_above_baseline_bytes": 1.05 * total, "render_threads": 2,
                 "rvr_config": {"group": group, "axis": axis, "family": family,
                                "renderer": base, "deferred": "+deferred" in renderer, "n": n,
                                "scene": scene, "width": width, "height": height, "spp": spp,
                                "repeat": len(frames), "stream": stream}}
            for cat, b in ledger.items():
                e[f"ledger_{cat}_peak_bytes"] = b
            e.update(counters or {})
            if self.old:
                e["frame_ms"] = frames[0]
            else:
                e.update({"run_type": "iteration", "repetitions": reps, "repetition_index": k,
                          "frame_ms": frames})
                e["rvr_config"].update({"pair": pair, "order_index": self.order})
                if noisy:
                    e.update({"noisy": True, "noise_reason": "CV 9% over 5%"})
                e["noise"] = {"load_avg_before": [1.5, 1.0, 0.5], "load_avg_after": [2.5, 1, 1],
                              "other_cpu_ms": 20.0, "wall_ms": 100.0}
            self.order += 1
            self.entries.append(e)
        if not self.old:
            values = [e["real_time"] for e in self.entries[-reps:]]
            mean = sum(values) / len(values)
            self.entries.append({"name": name + "_mean", "run_name": name,
                                 "run_type": "aggregate", "aggregate_name": "mean",
                                 "real_time": mean, "time_unit": "ms",
                                 "rvr_config": self.entries[-1]["rvr_config"]})

    def document(self, build_id="made-up"):
        return {"context": {"rvr_build": {"id": build_id}, "host_name": "test", "num_cpus": 2,
                            "load_avg": [1.0, 1.0, 1.0], "seed": 7},
                "benchmarks": self.entries}


SPHERE = "gen:sphere?tris={n}"
RAY_COUNTERS = {"rays": 1920 * 1080, "samples": 1920 * 1080, "shaded_samples": 1920 * 1080}


def known(sweep, raster_scale=1.0):
    """raycast:embree's frame is 10 ms at any N and its build N / 1e4 ms; raster:tiled's frame
    is N / 1e4 ms: the frames cross at N = 1e5; with the build over 100 frames at about 1.01e5;
    over one frame never."""
    for n in (1000, 10000, 1000000, 10000000):
        sweep.add("triangles_sphere", "triangles", SPHERE, "raycast:embree", n, 1920, 1080, 1,
                  10.0, n / 1e4, counters=RAY_COUNTERS)
        sweep.add("triangles_sphere", "triangles", SPHERE, "raster:tiled", n, 1920, 1080, 1,
                  raster_scale * n / 1e4,
                  counters={"triangles_in": n, "triangles_culled": n // 2,
                            "samples": 1920 * 1080, "samples_covered": 1920 * 1080 // 3})
    sweep.add("streamed", "triangles", SPHERE, "raster:tiled", 100000000, 1920, 1080, 1, 1e4,
              stream=True)
    for w, h in ((256, 256), (1280, 720), (3840, 2160)):
        p = w * h
        sweep.add("resolution", "pixels", SPHERE, "raycast:embree", 100000, w, h, 1, p / 2e5, 10)
        sweep.add("resolution", "pixels", SPHERE, "raster:tiled", 100000, w, h, 1,
                  raster_scale * (2.0 + p / 2e6))
    for spp in (1, 4, 16):
        for r in ("raycast:embree", "raster:tiled"):
            sweep.add("samples", "spp", SPHERE, r, 100000, 640, 480, spp, 3.0 * spp)
    stack = "gen:stack?layers={n}&tris=4096"
    for layers in (1, 4, 16, 64):
        samples = 640 * 480
        sweep.add("depth", "layers", stack, "raycast:embree", layers, 640, 480, 1, 2.0)
        sweep.add("depth", "layers", stack, "raster:tiled+deferred", layers, 640, 480, 1,
                  1.0 * layers, counters={"samples": samples, "shaded_samples": samples,
                                          "depth_tests_passed": samples * layers // 2,
                                          "depth_tests_failed": samples * layers // 2})
    return sweep


def noisy(sweep):
    """The two renderers' frames equal at every N, each repetition's own noise 30%: no
    crossover can be told from the noise."""
    for n in (1000, 10000, 100000, 1000000):
        for r in ("raycast:embree", "raster:tiled"):
            sweep.add("triangles_sphere", "triangles", SPHERE, r, n, 1920, 1080, 1, 10.0)
    return sweep


def scenario(name):
    if name == "known":
        return known(Sweep()).document()
    if name == "old":
        return known(Sweep(old=True)).document()
    if name == "faster":
        return known(Sweep(), raster_scale=0.8).document("other-build")
    if name == "noisy":
        return noisy(Sweep(sigma_rep=0.3, shared_noise=False)).document()
    raise SystemExit(f"no scenario {name!r}: known, old, faster or noisy")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit("usage: report_fixtures.py SCENARIO OUT.json")
    with open(sys.argv[2], "w") as out:
        json.dump(scenario(sys.argv[1]), out)
