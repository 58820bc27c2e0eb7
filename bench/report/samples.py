# SPDX-License-Identifier: Apache-2.0
"""The results of `rvr bench` read as configurations with their samples.

A results file is Google Benchmark JSON (app/bench/bench_results.h). Each configuration ran as
K child processes ("repetitions") of M timed frames: one entry per repetition with
"run_type": "iteration", its "run_name", "repetition_index" and "frame_ms" (every timed frame),
beside aggregates named RUN_NAME_mean, _median, _stddev and _cv ("run_type": "aggregate"),
which the report recomputes and so skips. An older file holds one entry per configuration
(no run_type or repetitions, "frame_ms" one number): it reads as one repetition.
"""
import json
import os

from stats import median, quantile


class Repetition:
    """One child process: its timed frames (ms) and what the bench noted about it."""

    def __init__(self, entry):
        self.entry = entry
        self.index = int(entry.get("repetition_index", 0))
        frames = entry.get("frame_ms")
        self.frames = [float(f) for f in frames] if isinstance(frames, list) and frames else \
            [float(entry["real_time"])]
        # The repetition's figure: the median of its frames (a slow frame moves it least).
        self.value = median(self.frames)
        self.build_ms = float(entry.get("build_ms", 0.0))
        self.order_index = entry.get("rvr_config", {}).get("order_index", entry.get("order_index"))
        self.noisy = bool(entry.get("noisy"))
        self.noise_reason = entry.get("noise_reason", "")
        self.noise = entry.get("noise") if isinstance(entry.get("noise"), dict) else {}


class Configuration:
    """Every repetition of one benchmark name."""

    def __init__(self, name, reps):
        self.name = name
        self.reps = sorted(reps, key=lambda r: r.index)
        self.entry = self.reps[0].entry
        self.config = self.entry["rvr_config"]

    @property
    def label(self):
        c = self.config
        return self.entry.get("label", c["renderer"]) + (" (streamed)" if c.get("stream") else "")

    @property
    def frames(self):
        return [f for r in self.reps for f in r.frames]

    @property
    def values(self):
        return [r.value for r in self.reps]

    @property
    def median(self):
        return median(self.values)

    def quartiles(self):
        """The interquartile range of every timed frame."""
        return quantile(self.frames, 0.25), quantile(self.frames, 0.75)

    @property
    def noisy(self):
        return any(r.noisy for r in self.reps)

    @property
    def noise_reasons(self):
        return sorted({r.noise_reason for r in self.reps if r.noisy and r.noise_reason})

    def counter(self, name, default=None):
        """A counter's median over the repetitions, or default where no entry has it."""
        vs = [r.entry[name] for r in self.reps if isinstance(r.entry.get(name), (int, float))]
        return median(vs) if vs else default

    def pair_key(self):
        """What the configurations a crossover compares share: rvr_config's "pair" where the
        bench wrote it, else the group, n, size, spp and streaming."""
        c = self.config
        if "pair" in c:
            return json.dumps(c["pair"], sort_keys=True)
        return json.dumps([c.get("group"), c.get("n"), c.get("width"), c.get("height"),
                           c.get("spp"), bool(c.get("stream"))])

    def mark(self):
        """' (noisy)' for a configuration the bench flagged, else ''."""
        return " (noisy)" if self.noisy else ""


class Results:
    def __init__(self, context, configurations, failed):
        self.context = context
        self.configurations = configurations
        self.failed = failed
        self.by_name = {c.name: c for c in configurations}


def read(path):
    """Results from one file (as `rvr report` merges them)."""
    with open(path) as f:
        doc = json.load(f)
    reps, failed = {}, []
    for e in doc["benchmarks"]:
        if e.get("run_type", "iteration") != "iteration":
            continue
        if e.get("error_occurred"):
            failed.append(e)
            continue
        name = e.get("run_name", e["name"])
        reps.setdefault(name, []).append(Repetition(e))
    configurations = [Configuration(name, rs) for name, rs in reps.items()]
    return Results(doc.get("context", {}), configurations, failed)


def family_name(family):
    """'gen:sphere?tris={n}' -> 'sphere'; a file -> its name."""
    if family.startswith("gen:"):
        return family[4:].split("?")[0]
    return os.path.basename(family)


def write_csv(results, path):
    """Every timed frame: configuration, repetition, frame, ms, and the bench's noise flag."""
    with open(path, "w") as out:
        out.write("name,repetition_index,frame_index,frame_ms,noisy\n")
        for c in sorted(results.configurations, key=lambda c: c.name):
            quoted = '"' + c.name.replace('"', '""') + '"'
            for r in c.reps:
                for i, f in enumerate(r.frames):
                    out.write(f"{quoted},{r.index},{i},{f!r},{int(r.noisy)}\n")
