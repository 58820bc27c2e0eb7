# SPDX-License-Identifier: Apache-2.0
"""Two runs side by side: did this build make it faster?

For each configuration in both runs, new over old, from the repetitions (the frames of one
child process share its luck, so the process is the sample, as Google Benchmark's compare.py
takes it): the ratio of the repetitions' geometric means with Welch's t interval on their
logarithms, and the two-sided Mann-Whitney U test of the two sets of repetitions. Where a side
has a single repetition, its frames stand in: the ratio of the frames' medians with a two-level
bootstrap interval (the repetitions drawn again, then each one's frames), and the U test of the
frames. A change is significant where p < ALPHA and the interval excludes 1. The geometric mean
of the ratios has the interval of their logarithms' standard errors together. The builds may
differ: that is the point.
"""
import math

from rounding import with_interval
from stats import (BOOTSTRAP_RESAMPLES, interval, make_rng, mann_whitney_u, median, resample,
                   t975)

ALPHA = 0.05


def _draw(rng, config):
    """Every frame of a resample of the configuration's repetitions and their frames."""
    out = []
    for rep in resample(rng, config.reps):
        out += resample(rng, rep.frames)
    return out


def _log_mean_var(values):
    logs = [math.log(v) for v in values]
    m = sum(logs) / len(logs)
    return m, sum((x - m) ** 2 for x in logs) / (len(logs) - 1), len(logs)


def welch(old_values, new_values):
    """(ratio, low, high, standard error of its log) of the geometric means, new over old."""
    m1, v1, n1 = _log_mean_var(old_values)
    m2, v2, n2 = _log_mean_var(new_values)
    se2 = v1 / n1 + v2 / n2
    d = m2 - m1
    if se2 == 0:
        return math.exp(d), math.exp(d), math.exp(d), 0.0
    df = se2 ** 2 / ((v1 / n1) ** 2 / (n1 - 1) + (v2 / n2) ** 2 / (n2 - 1))
    half = t975(max(1.0, df)) * math.sqrt(se2)
    return math.exp(d), math.exp(d - half), math.exp(d + half), math.sqrt(se2)


def _by_frames(rng, a, b):
    reps = [median(_draw(rng, b)) / median(_draw(rng, a)) for _ in range(BOOTSTRAP_RESAMPLES)]
    lo, hi = interval(reps)
    se = (math.log(hi) - math.log(lo)) / (2 * 1.96)
    return median(b.frames) / median(a.frames), lo, hi, se


def compare(old, new, seed):
    """old, new: samples.Results. Returns report.json's "baseline" object."""
    names = sorted(set(old.by_name) & set(new.by_name))
    rows, logs = [], []
    for name in names:
        a, b = old.by_name[name], new.by_name[name]
        by_reps = len(a.reps) >= 2 and len(b.reps) >= 2
        if by_reps:
            value, lo, hi, se = welch(a.values, b.values)
            u, p = mann_whitney_u(b.values, a.values)
        else:
            value, lo, hi, se = _by_frames(make_rng(seed, "baseline", name), a, b)
            u, p = mann_whitney_u(b.frames, a.frames)
        significant = p < ALPHA and not lo <= 1.0 <= hi
        rows.append({"name": name, "old_ms": median(a.frames), "new_ms": median(b.frames),
                     "ratio": value, "lo": lo, "hi": hi, "u": u, "p": p,
                     "samples": "repetitions" if by_reps else "frames",
                     "old_samples": len(a.reps if by_reps else a.frames),
                     "new_samples": len(b.reps if by_reps else b.frames),
                     "significant": significant,
                     "change": ("slower" if value > 1 else "faster") if significant else "none",
                     "noisy": a.noisy or b.noisy})
        logs.append((math.log(value), se))
    out = {"configurations": rows, "only_old": sorted(set(old.by_name) - set(new.by_name)),
           "only_new": sorted(set(new.by_name) - set(old.by_name))}
    if rows:
        mean = sum(d for d, _ in logs) / len(logs)
        half = 1.96 * math.sqrt(sum(se * se for _, se in logs)) / len(logs)
        out["geometric_mean"] = {"value": math.exp(mean), "lo": math.exp(mean - half),
                                 "hi": math.exp(mean + half)}
    out["regressions"] = [r["name"] for r in rows if r["change"] == "slower"]
    out["improvements"] = [r["name"] for r in rows if r["change"] == "faster"]
    return out


HEADER = ("configuration", "old ms", "new ms", "new / old [95% interval]", "U test p",
          "samples old / new", "change")


def table_rows(cmp):
    def p_text(p):
        return f"{p:.2g}" if p >= 1e-4 else "< 1e-4"
    return [(r["name"] + (" (noisy)" if r["noisy"] else ""), f"{r['old_ms']:.3g}",
             f"{r['new_ms']:.3g}", with_interval(r["ratio"], r["lo"], r["hi"]), p_text(r["p"]),
             f"{r['old_samples']} / {r['new_samples']} {r['samples']}",
             {"slower": "regression", "faster": "improvement"}.get(r["change"], "-"))
            for r in cmp["configurations"]]


def summary(cmp):
    if not cmp["configurations"]:
        return "No configuration is in both runs."
    gm = cmp["geometric_mean"]
    parts = [f"{len(cmp['configurations'])} configurations in both runs; the geometric mean of "
             f"new / old is {with_interval(gm['value'], gm['lo'], gm['hi'])}."]
    for what, names in (("Significant regressions", cmp["regressions"]),
                        ("Significant improvements", cmp["improvements"])):
        parts.append(f"{what} (p < {ALPHA:g}, interval excluding 1): " +
                     (", ".join(names) if names else "none") + ".")
    if cmp["only_old"] or cmp["only_new"]:
        parts.append(f"{len(cmp['only_old'])} only in the baseline, {len(cmp['only_new'])} "
                     "only in the new run.")
    return " ".join(parts)
