# SPDX-License-Identifier: Apache-2.0
"""The statistics every figure of the report rests on, in plain Python so that the report needs
nothing beyond Debian's python3-matplotlib: quantiles, the seeded bootstrap, least squares of a
power law with its t interval and R^2, and the Mann-Whitney U test.

The bootstrap is B. Efron and R. Tibshirani, "An Introduction to the Bootstrap" (1993), ch. 13
(percentile intervals); the U test is H. B. Mann and D. R. Whitney, "On a test of whether one of
two random variables is stochastically larger than the other", Ann. Math. Statist. 18 (1947),
with the tie-corrected normal approximation of its variance for larger samples.
"""
import math
import random

# Resamples behind every bootstrap interval, and the seed the report uses unless told another.
BOOTSTRAP_RESAMPLES = 2000
DEFAULT_SEED = 28
CONFIDENCE = 0.95


def quantile(values, q):
    """The q-quantile of values, linear between order statistics (numpy's default)."""
    xs = sorted(values)
    if not xs:
        raise ValueError("quantile of no values")
    at = q * (len(xs) - 1)
    lo = math.floor(at)
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (at - lo) * (xs[hi] - xs[lo])


def median(values):
    return quantile(values, 0.5)


def interval(replicates, confidence=CONFIDENCE):
    """The percentile interval of bootstrap replicates: (low, high)."""
    tail = (1.0 - confidence) / 2.0
    return quantile(replicates, tail), quantile(replicates, 1.0 - tail)


def resample(rng, values):
    """values drawn with replacement, as many as there are."""
    n = len(values)
    return [values[rng.randrange(n)] for _ in range(n)]


def make_rng(seed, *salt):
    """A generator for one figure: the report's seed and the figure's name, so that adding a
    figure does not move another's interval."""
    return random.Random(f"{seed}/" + "/".join(str(s) for s in salt))


# ---- Student's t -------------------------------------------------------------------------------

# t quantiles at 0.975 for 1..30 degrees of freedom (any table of Student's t).
_T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
         2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
         2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def t975(df):
    """Student's t 0.975 quantile; beyond the table, the Cornish-Fisher expansion about 1.96."""
    if df < 1:
        raise ValueError("t quantile with no degrees of freedom")
    if df <= len(_T975):
        return _T975[int(df) - 1]
    z = 1.959964
    return z + (z ** 3 + z) / (4 * df) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * df * df)


def student_t(rng, df):
    """A draw from Student's t with df degrees of freedom."""
    return rng.gauss(0.0, 1.0) / math.sqrt(rng.gammavariate(df / 2.0, 2.0) / df)


# ---- power laws --------------------------------------------------------------------------------

def fit_line(xs, ys):
    """Least squares y = a + b x: (b, a, standard error of b, R^2). Needs 2 distinct xs."""
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    syy = sum((y - my) ** 2 for y in ys)
    if sxx == 0:
        raise ValueError("a line through one x")
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    a = my - b * mx
    residual = sum((y - (a + b * x)) ** 2 for x, y in zip(xs, ys))
    se = math.sqrt(residual / (n - 2) / sxx) if n > 2 else float("inf")
    r2 = 1.0 - residual / syy if syy > 0 else 1.0
    return b, a, se, r2


def fit_power_law(xs, ys):
    """y = exp(a) x^b by least squares in log-log: (b, a, standard error of b, R^2)."""
    return fit_line([math.log(x) for x in xs], [math.log(y) for y in ys])


# ---- Mann-Whitney U ----------------------------------------------------------------------------

def ranks(values):
    """Ranks from 1, ties given their mean rank."""
    order = sorted(range(len(values)), key=lambda i: values[i])
    out = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            out[order[k]] = (i + j) / 2.0 + 1.0
        i = j + 1
    return out


def _exact_u_counts(n1, n2):
    """How many of the C(n1+n2, n1) orderings give each U (no ties): counts[u]."""
    # f(i, j)[u]: orderings of i xs and j ys with u (x, y) pairs where x > y, built up one
    # element at a time (the last element is an x beating all j ys, or a y).
    table = {(0, j): [1] for j in range(n2 + 1)}
    for i in range(1, n1 + 1):
        table[(i, 0)] = [1]
        for j in range(1, n2 + 1):
            with_x = [0] * j + table[(i - 1, j)]
            with_y = table[(i, j - 1)]
            size = max(len(with_x), len(with_y))
            table[(i, j)] = [(with_x[u] if u < len(with_x) else 0) +
                             (with_y[u] if u < len(with_y) else 0) for u in range(size)]
    return table[(n1, n2)]


EXACT_LIMIT = 400  # n1 * n2 up to which the exact distribution is counted (without ties)


def mann_whitney_u(xs, ys):
    """Two-sided Mann-Whitney U test of xs against ys: (U of xs, p). Exact when there are no
    ties and n1 * n2 <= EXACT_LIMIT, else the normal approximation with the tie correction and
    a continuity correction of 1/2."""
    n1, n2 = len(xs), len(ys)
    if n1 == 0 or n2 == 0:
        raise ValueError("U test of an empty sample")
    r = ranks(list(xs) + list(ys))
    u1 = sum(r[:n1]) - n1 * (n1 + 1) / 2.0
    tied = len(set(xs) | set(ys)) < n1 + n2
    if not tied and n1 * n2 <= EXACT_LIMIT:
        counts = _exact_u_counts(n1, n2)
        total = sum(counts)
        low = min(u1, n1 * n2 - u1)
        tail = sum(counts[:int(round(low)) + 1]) / total
        return u1, min(1.0, 2.0 * tail)
    n = n1 + n2
    tie_term = 0.0
    for v in set(r):
        t = r.count(v)
        tie_term += t ** 3 - t
    var = n1 * n2 / 12.0 * ((n + 1) - tie_term / (n * (n - 1)))
    if var <= 0:
        return u1, 1.0
    z = (abs(u1 - n1 * n2 / 2.0) - 0.5) / math.sqrt(var)
    return u1, min(1.0, math.erfc(max(z, 0.0) / math.sqrt(2.0)))


def ratio_of_medians(rng, xs, ys):
    """median(xs) / median(ys) with the percentile bootstrap of the two drawn independently:
    (value, low, high), low and high None where both have a single value."""
    value = median(xs) / median(ys)
    if len(xs) < 2 and len(ys) < 2:
        return value, None, None
    lo, hi = interval([median(resample(rng, xs)) / median(resample(rng, ys))
                       for _ in range(BOOTSTRAP_RESAMPLES)])
    return value, lo, hi
