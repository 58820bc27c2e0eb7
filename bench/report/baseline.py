"""Two runs side by side: did this build make it faster?

For each configuration in both runs, new over old: the ratio of the medians of every timed
frame, with its 95% interval from a two-level bootstrap (the repetitions drawn again, then each
drawn repetition's frames, since frames of one process share its luck), and the two-sided
Mann-Whitney U test of the two sets of frames. A change is significant where p < ALPHA and the
ratio's interval excludes 1. The geometric mean of the ratios has the interval of the same
resamples taken together. The builds may differ: that is the point.
"""
import math

from rounding import with_interval
from stats import (BOOTSTRAP_RESAMPLES, interval, make_rng, mann_whitney_u, median, resample)

ALPHA = 0.05


def _draw(rng, config):
    """Every frame of a resample of the configuration's repetitions and their frames."""
    out = []
    for rep in resample(rng, config.reps):
        out += resample(rng, rep.frames)
    return out


def compare(old, new, seed):
    """old, new: samples.Results. Returns report.json's "baseline" object."""
    names = sorted(set(old.by_name) & set(new.by_name))
    rows, logs = [], []
    for name in names:
        a, b = old.by_name[name], new.by_name[name]
        rng = make_rng(seed, "baseline", name)
        reps = [median(_draw(rng, b)) / median(_draw(rng, a)) for _ in range(BOOTSTRAP_RESAMPLES)]
        value = median(b.frames) / median(a.frames)
        lo, hi = interval(reps)
        u, p = mann_whitney_u(b.frames, a.frames)
        significant = p < ALPHA and not lo <= 1.0 <= hi
        rows.append({"name": name, "old_ms": median(a.frames), "new_ms": median(b.frames),
                     "ratio": value, "lo": lo, "hi": hi, "u": u, "p": p,
                     "old_samples": len(a.frames), "new_samples": len(b.frames),
                     "significant": significant,
                     "change": ("slower" if value > 1 else "faster") if significant else "none",
                     "noisy": a.noisy or b.noisy})
        logs.append([math.log(r) for r in reps])
    out = {"configurations": rows, "only_old": sorted(set(old.by_name) - set(new.by_name)),
           "only_new": sorted(set(new.by_name) - set(old.by_name))}
    if rows:
        gm = math.exp(sum(math.log(r["ratio"]) for r in rows) / len(rows))
        joint = [math.exp(sum(col) / len(col)) for col in zip(*logs)]
        lo, hi = interval(joint)
        out["geometric_mean"] = {"value": gm, "lo": lo, "hi": hi}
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
             f"{r['old_samples']} / {r['new_samples']}",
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
