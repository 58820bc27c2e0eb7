# SPDX-License-Identifier: Apache-2.0
"""Where one renderer's frame over another's passes 1, from paired ratios.

At each x (triangles N, or pixels) the bench ran the two renderers' repetitions next to each
other: repetition k of A and repetition k of B share rvr_config's "pair" and saw the same
minutes of the machine, so their ratio cancels what the machine did to both. The curve is the
geometric mean of the ratios at each measured x, joined linearly in log x and log ratio; a
crossover is where it passes 1. Its 95% interval is a parametric bootstrap (stats.py): the
mean log ratio at each x drawn again from Student's t about the measured one (its spread and
count of pairs), the crossing found again, BOOTSTRAP_RESAMPLES times, with a seed the report
records; whether the ratio at one x differs from 1 is judged by the same t interval. Drawing
the handful of repetitions again with replacement (the plain percentile bootstrap) gives
intervals too narrow at 3 to 10 pairs.

A crossover is "not resolved at this noise" where the ratio's interval contains 1 at every
measured x (the data cannot tell the two apart anywhere) or at every measured x on one side of
it (nothing shows the order is other there), where its own interval spans more than MAX_SPAN,
or where more than the interval's tail of the resamples do not cross in its direction.
"""
import math

from stats import BOOTSTRAP_RESAMPLES, interval, make_rng, student_t, t975

MAX_SPAN = 4.0
TAIL = 0.025


def paired_ratios(configurations, a, b, x_of, numerator=lambda rep: rep.value):
    """{x: [numerator(A's repetition k) / B's repetition k]} over every pair of a and b's
    configurations, pooled per x (a sweep group and a crossover group may both measure one x)."""
    by_pair = {}
    for c in configurations:
        if c.label in (a, b):
            by_pair.setdefault(c.pair_key(), {})[c.label] = c
    points = {}
    for both in by_pair.values():
        if a not in both or b not in both:
            continue
        ca, cb = both[a], both[b]
        reps_b = {r.index: r for r in cb.reps}
        ratios = [numerator(r) / reps_b[r.index].value for r in ca.reps
                  if r.index in reps_b and reps_b[r.index].value > 0]
        if ratios:
            points.setdefault(x_of(ca), []).extend(ratios)
    return points


def _mean_log(ratios):
    return sum(math.log(r) for r in ratios) / len(ratios)


def _spread_log(ratios):
    m = _mean_log(ratios)
    return math.sqrt(sum((math.log(r) - m) ** 2 for r in ratios) / (len(ratios) - 1))


def _log_curve(points):
    """[(log x, mean log ratio)] in x order."""
    return [(math.log(x), _mean_log(points[x])) for x in sorted(points)]


def _drawn_curve(rng, points):
    """The curve with each mean log ratio drawn from its t distribution (one pair: as
    measured)."""
    out = []
    for x in sorted(points):
        rs = points[x]
        m = _mean_log(rs)
        if len(rs) >= 2:
            m += student_t(rng, len(rs) - 1) * _spread_log(rs) / math.sqrt(len(rs))
        out.append((math.log(x), m))
    return out


def _crossings(curve):
    """[(x, direction)] where the log ratio changes sign between measured points; direction -1
    where the ratio is below 1 before the crossing."""
    found = []
    for (x0, g0), (x1, g1) in zip(curve, curve[1:]):
        if (g0 < 0) == (g1 < 0):
            continue
        t = g0 / (g0 - g1)
        found.append((math.exp(x0 + t * (x1 - x0)), -1 if g0 < 0 else 1))
    return found


def _ratio_summary(points):
    """Per x: the geometric mean of the ratios and its t interval."""
    rows = []
    for x in sorted(points):
        rs = points[x]
        m = _mean_log(rs)
        row = {"x": x, "ratio": math.exp(m), "pairs": len(rs), "lo": None, "hi": None}
        if len(rs) >= 2:
            half = t975(len(rs) - 1) * _spread_log(rs) / math.sqrt(len(rs))
            row["lo"], row["hi"] = math.exp(m - half), math.exp(m + half)
        rows.append(row)
    return rows


def find(points, seed, salt, a, b):
    """Every crossover of the ratio a / b over the measured points, as report.json records it:
    {"value", "lo", "hi", "resolved", "reason", "order", "bracket"}, plus a "ratios" list (the
    paired ratios' geometric mean and its interval at each x). With no crossing, one record whose value
    is None and whose order says who is faster throughout."""
    xs = sorted(points)
    if len(xs) < 2:
        return {"records": [], "ratios": []}
    rng = make_rng(seed, *salt)
    ratios = _ratio_summary(points)
    curve = _log_curve(points)
    found = _crossings(curve)
    single = all(len(points[x]) < 2 for x in xs)
    resamples = [] if single else [
        _crossings(_drawn_curve(rng, points))
        for _ in range(BOOTSTRAP_RESAMPLES)]
    all_contain_one = all(r["lo"] is not None and r["lo"] <= 1.0 <= r["hi"] for r in ratios)

    def verdict(reason_if_any):
        if single:
            return False, "one repetition per point: no interval"
        if all_contain_one:
            return False, "the paired ratio's 95% interval contains 1 at every measured x"
        return (reason_if_any is None), reason_if_any

    records = []
    for x, direction in found:
        below, above = (a, b) if direction < 0 else (b, a)
        rec = {"value": x, "lo": None, "hi": None, "order": f"{below} below, {above} above",
               "bracket": [max(v for v in xs if v <= x), min(v for v in xs if v >= x)]}
        reason = None
        below_x = [r for r in ratios if r["x"] < x and r["lo"] is not None]
        above_x = [r for r in ratios if r["x"] > x and r["lo"] is not None]
        if direction < 0:
            shown_below = any(r["hi"] < 1.0 for r in below_x)
            shown_above = any(r["lo"] > 1.0 for r in above_x)
        else:
            shown_below = any(r["lo"] > 1.0 for r in below_x)
            shown_above = any(r["hi"] < 1.0 for r in above_x)
        if not (shown_below and shown_above):
            side = "below" if not shown_below else "above"
            reason = f"the paired ratio's 95% interval contains 1 at every measured x {side} it"
        if resamples and reason is None:
            near = []
            for crossings in resamples:
                same = [c for c, d in crossings if d == direction]
                if same:
                    near.append(min(same, key=lambda c: abs(math.log(c / x))))
            missing = 1.0 - len(near) / len(resamples)
            if near:
                rec["lo"], rec["hi"] = interval(near)
            if missing > TAIL:
                reason = (f"{100 * missing:.0f}% of the resamples do not cross in this "
                          "direction: the interval is open")
            elif rec["hi"] / rec["lo"] > MAX_SPAN:
                reason = (f"its 95% interval spans a factor of {rec['hi'] / rec['lo']:.1f}, "
                          f"over {MAX_SPAN:g}")
        rec["resolved"], rec["reason"] = verdict(reason)
        records.append(rec)
    if not found:
        faster = a if curve[0][1] < 0 else b
        rec = {"value": None, "lo": None, "hi": None, "order": f"{faster} faster throughout",
               "bracket": [xs[0], xs[-1]]}
        reason = None
        if resamples:
            crossing = sum(1 for c in resamples if c) / len(resamples)
            if crossing > TAIL:
                reason = f"{100 * crossing:.0f}% of the resamples cross 1 within the range"
        rec["resolved"], rec["reason"] = verdict(reason)
        records.append(rec)
    return {"records": records, "ratios": ratios}
