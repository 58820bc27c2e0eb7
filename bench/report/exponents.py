# SPDX-License-Identifier: Apache-2.0
"""How a cost grows: the exponent b of a power law t = c x^b fitted to measured medians.

Each x's figure is the geometric mean of its repetitions. The fit is least squares in log-log
over the widest run of consecutive measured x (at least
MIN_POINTS; ties: the upper end, where fixed costs matter least) on which every median lies
within FIT_TOLERANCE of the fit; where no such run exists, over every point, marked as not
holding. Two points always fit a line exactly, so a fit needs three. Its 95% interval covers
two uncertainties: Student's t on the fit's residuals (how far the points stray from a power
law) and a parametric bootstrap of the repetitions (each x's mean log drawn again from
Student's t about the measured one: how far each point moves between child processes); the
interval printed is the wider envelope of the two.
"""
import math

from stats import (BOOTSTRAP_RESAMPLES, fit_line, fit_power_law, interval, make_rng, median,
                   resample, student_t, t975)

MIN_POINTS = 3
FIT_TOLERANCE = 1.25


def geometric_mean(values):
    return math.exp(sum(math.log(v) for v in values) / len(values))


def _log_spread(values):
    if len(values) < 2:
        return 0.0
    m = sum(math.log(v) for v in values) / len(values)
    return math.sqrt(sum((math.log(v) - m) ** 2 for v in values) / (len(values) - 1))


def _holds(pts):
    b, a, _, _ = fit_power_law([x for x, _ in pts], [y for _, y in pts])
    worst = max(abs(math.log(y) - (a + b * math.log(x))) for x, y in pts)
    return worst <= math.log(FIT_TOLERANCE)


def _widest_run(pts):
    best = None
    for i in range(len(pts)):
        for j in range(i + MIN_POINTS, len(pts) + 1):
            if _holds(pts[i:j]):
                key = (j - i, pts[j - 1][0])
                if best is None or key > best[0]:
                    best = (key, i, j)
    return best


def fit(points, seed, salt):
    """points: {x: [repetition values]} (positive). Returns report.json's record:
    {"enough", "value", "lo", "hi", "r2", "range", "points", "of", "holds", "reason"}."""
    pts = sorted((x, geometric_mean(vs)) for x, vs in points.items()
                 if x > 0 and vs and min(vs) > 0)
    rec = {"enough": False, "value": None, "lo": None, "hi": None, "r2": None, "range": None,
           "points": len(pts), "of": len(pts), "holds": False, "reason": ""}
    if len(pts) < MIN_POINTS:
        rec["reason"] = (f"not enough points ({len(pts)} measured x; a fit needs "
                         f"{MIN_POINTS})")
        return rec
    run = _widest_run(pts)
    i, j = (run[1], run[2]) if run else (0, len(pts))
    chosen = pts[i:j]
    xs = [x for x, _ in chosen]
    b, _, se, r2 = fit_power_law(xs, [y for _, y in chosen])
    t = t975(len(chosen) - 2)
    lo, hi = b - t * se, b + t * se
    rng = make_rng(seed, *salt)
    if any(len(points[x]) >= 2 for x in xs):
        lxs = [math.log(x) for x in xs]
        spread = {x: _log_spread(points[x]) for x in xs}
        replicates = []
        for _ in range(BOOTSTRAP_RESAMPLES):
            ys = [math.log(y) + (student_t(rng, len(points[x]) - 1) * spread[x] /
                                 math.sqrt(len(points[x])) if len(points[x]) >= 2 else 0.0)
                  for x, y in chosen]
            replicates.append(fit_line(lxs, ys)[0])
        blo, bhi = interval(replicates)
        lo, hi = min(lo, blo), max(hi, bhi)
    rec.update({"enough": True, "value": b, "lo": lo, "hi": hi, "r2": r2,
                "range": [xs[0], xs[-1]], "points": len(chosen), "holds": run is not None})
    if run is None:
        rec["reason"] = (f"no run of {MIN_POINTS} or more points lies within "
                         f"{FIT_TOLERANCE}x of one power law: fitted over all")
    return rec


def ratio_between(points, seed, salt):
    """Where too few points for a fit: the last x's median over the first's, with the
    bootstrap interval of the repetitions (None where one x has a single repetition)."""
    xs = sorted(x for x, vs in points.items() if vs)
    if len(xs) < 2:
        return None
    first, last = points[xs[0]], points[xs[-1]]
    rec = {"from": xs[0], "to": xs[-1], "value": median(last) / median(first), "lo": None,
           "hi": None}
    if len(first) >= 2 or len(last) >= 2:
        rng = make_rng(seed, *salt)
        rec["lo"], rec["hi"] = interval([median(resample(rng, last)) / median(resample(rng, first))
                                         for _ in range(BOOTSTRAP_RESAMPLES)])
    return rec
