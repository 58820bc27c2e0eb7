# SPDX-License-Identifier: Apache-2.0
"""The report's paragraphs, written from the measured figures.

A sentence about a loop ("the BVH makes the per-ray cost grow slowly", "grows linearly", "slope
near 1") is written only where the exponent's 95% interval supports it (growth() says which
claim it supports), beside the counters that explain it; otherwise the sentence says what the
data shows. Every figure in a sentence is printed with its interval (rounding.py), and every
list (the spp values, the layers) comes from the data.
"""
import math

from rounding import figure, with_interval

# An exponent whose interval lies in (0, SLOW_MAX] is slow growth; in [LINEAR_LO, LINEAR_HI]
# it is linear; one whose interval holds 0 and is no wider than FLAT_WIDTH is flat.
SLOW_MAX = 0.3
LINEAR_LO, LINEAR_HI = 0.8, 1.2
FLAT_WIDTH = 0.5


def growth(fit):
    """The claim an exponent's interval supports: 'none' (no fit), 'falls', 'flat', 'unclear',
    'slow', 'linear', 'sublinear' or 'superlinear'."""
    if not fit or not fit.get("enough") or fit.get("lo") is None:
        return "none"
    lo, hi = fit["lo"], fit["hi"]
    if hi < 0:
        return "falls"
    if lo <= 0:
        return "flat" if hi - lo <= FLAT_WIDTH else "unclear"
    if hi <= SLOW_MAX:
        return "slow"
    if LINEAR_LO <= lo and hi <= LINEAR_HI:
        return "linear"
    if lo > 1:
        return "superlinear"
    if hi < 1:
        return "sublinear"
    return "unclear"


def power(fit, var):
    """'N^0.12 [0.08, 0.15] (R^2 0.97, on 1e3 to 1e7)'."""
    x0, x1 = fit["range"]
    text = f"{var}^{with_interval(fit['value'], fit['lo'], fit['hi'])} (R^2 {fit['r2']:.2f}, " \
        f"on {figure(x0)} to {figure(x1)})"
    return text if fit.get("holds") else text + ", though no power law holds within 1.25x"


def listing(values):
    """'1 and 4', '1, 4 and 16' from the data."""
    vs = [figure(v) if isinstance(v, float) else str(v) for v in values]
    return vs[0] if len(vs) == 1 else ", ".join(vs[:-1]) + " and " + vs[-1]


def few_points(name, ratio, var):
    """What two measured x say where a fit needs three."""
    if not ratio:
        return f"{name}: fewer than two measured {var}, nothing to compare."
    r = with_interval(ratio["value"], ratio["lo"], ratio["hi"])
    return (f"{name}: only {figure(ratio['from'])} and {figure(ratio['to'])} measured, too few "
            f"points for an exponent; the frame at {figure(ratio['to'])} is {r} times the frame "
            f"at {figure(ratio['from'])}.")


def per(counters, num, den):
    """counters[num] / counters[den] where both are measured and den is positive."""
    a, b = counters.get(num), counters.get(den)
    return a / b if a is not None and b else None


def measured(where, facts):
    """' WHERE: fact, fact.' of the (value, text of value) pairs whose value was counted."""
    said = [text(v) for v, text in facts if v is not None]
    return f" {where}: {', '.join(said)}." if said else ""


def _ends(ends, num, den, unit):
    """'3.1 at the smallest and 4.0 at the largest N' for a counter ratio at the fit's ends."""
    first, last = per(ends[0], num, den), per(ends[1], num, den)
    if first is None or last is None:
        return None
    return f"{figure(first)} {unit} at the smallest measured x and {figure(last)} at the largest"


def ray_over_n(name, fit, ends, ratio):
    """Ray casting's frame against N. ends: the counters at the fit's first and last x."""
    kind = growth(fit)
    if kind == "none":
        return few_points(name, ratio, "N")
    tests = _ends(ends, "ray_triangle_tests", "rays", "ray-triangle tests per ray")
    rays = per(ends[1], "rays", "samples")
    counted = (f" The counters: {tests}." if tests else
               " Its ray-triangle tests are not counted (Embree does not report them).")
    if rays:
        counted += f" Camera rays per sample: {figure(rays)}."
    if kind == "slow":
        return (f"{name}'s frame grows slowly, as {power(fit, 'N')}: each ray descends a tree "
                "whose depth grows as log N, so its cost per pixel barely moves while the scene "
                "grows by orders of magnitude." + counted)
    if kind == "flat":
        x0, x1 = fit["range"]
        log_growth = math.log(x1) / math.log(x0) if x0 > 1 else None
        more = (f" A descent as deep as log N would lengthen by {figure(log_growth, 2)}x over "
                "this range, too little to see at this noise." if log_growth else "")
        return (f"{name}'s frame shows no growth the noise lets us see: {power(fit, 'N')}, an "
                "interval that holds 0." + more + counted)
    if kind == "falls":
        return (f"{name}'s frame falls as N grows, {power(fit, 'N')}; no loop of a ray caster "
                "shortens with more triangles, so this is something else its frame holds "
                "(fewer covered pixels, the caches, the machine's load)." + counted)
    return f"{name}'s frame grows as {power(fit, 'N')}." + counted


def raster_over_n(name, fit, ends, ratio):
    kind = growth(fit)
    if kind == "none":
        return few_points(name, ratio, "N")
    culled = per(ends[1], "triangles_culled", "triangles_in")
    covered = per(ends[1], "samples_covered", "samples")
    counted = measured("At the largest N", [
        (culled, lambda v: f"{figure(100 * v, 2)}% of the triangles culled as back faces"),
        (covered, lambda v: f"{figure(v)} covered samples per sample")])
    if kind == "linear":
        return (f"{name}'s frame grows linearly, as {power(fit, 'N')}: its outer loop is over "
                "triangles, and every triangle is transformed, clipped, set up and binned every "
                "frame, whether it covers a pixel or not." + counted)
    if kind == "sublinear" or kind == "slow":
        return (f"{name}'s frame grows less than linearly on this range, as {power(fit, 'N')}: "
                "a share of its frame does not grow with N (the per-pixel work of covering "
                "and shading the image)." + counted)
    if kind in ("flat", "falls"):
        return (f"{name}'s frame does not grow measurably with N here ({power(fit, 'N')}): "
                "the per-pixel work outweighs the per-triangle work on this range." + counted)
    return f"{name}'s frame grows as {power(fit, 'N')}." + counted


def crossover_sentence(records, what):
    """The frame-alone crossover of one family, from crossovers.find's records."""
    if not records:
        return f"No crossover: the two renderers were not measured at two common N ({what})."
    parts = []
    for rec in records:
        if not rec["resolved"]:
            shown = "" if rec["value"] is None else f" (the medians cross at {figure(rec['value'])})"
            parts.append(f"The crossover ({what}) is not resolved at this noise{shown}: "
                         f"{rec['reason']}.")
        elif rec["value"] is None:
            parts.append(f"The lines do not cross ({what}): {rec['order']} of the measured range.")
        else:
            parts.append(f"The frames cross ({what}) at N = "
                         f"{with_interval(rec['value'], rec['lo'], rec['hi'])} ({rec['order']}).")
    return " ".join(parts)


def pixels_sentence(name, fit, ratio, ray):
    kind = growth(fit)
    if kind == "none":
        return few_points(name, ratio, "sizes")
    if kind == "linear":
        why = (" a full BVH descent per pixel, so the frame is in proportion to the image" if ray
               else " per-pixel work dominates its frame at these sizes")
        return f"{name} grows with the pixels as {power(fit, 'P')}: slope near 1,{why}."
    if kind in ("sublinear", "slow"):
        why = (" part of its frame does not scale with the image (set-up, threads starting)" if ray
               else " its per-triangle set-up is paid regardless of size, then each covered "
               "pixel")
        return f"{name} grows with the pixels as {power(fit, 'P')}, below 1:{why}."
    return f"{name} grows with the pixels as {power(fit, 'P')}."


def spp_intro(spps):
    return (f"Frame time against samples per pixel ({listing(spps)}). Supersampling multiplies "
            "the samples, not the triangles.")


def spp_sentence(name, fit, ratio, ray):
    kind = growth(fit)
    if kind == "none":
        return few_points(name, ratio, "spp")
    if kind == "linear":
        why = (" a ray caster's work is per sample" if ray else
               " its sample loop dominates the triangle set-up")
        return f"{name} scales almost linearly with the samples, as {power(fit, 'spp')}:{why}."
    if kind in ("sublinear", "slow", "flat"):
        why = ("" if ray else ": it sets each triangle up once however many samples it tests")
        return f"{name} grows less than in proportion to the samples, as {power(fit, 'spp')}{why}."
    return f"{name} grows with the samples as {power(fit, 'spp')}."


def depth_sentence(name, fit, ratio, ray, counters):
    """counters: the deepest configuration's counters."""
    kind = growth(fit)
    if kind == "none":
        return few_points(name, ratio, "depths")
    shaded = per(counters, "shaded_samples", "samples")
    tests = None
    if counters.get("depth_tests_passed") is not None and counters.get("samples"):
        tests = (counters["depth_tests_passed"] + counters.get("depth_tests_failed", 0)) / \
            counters["samples"]
    counted = measured("At the deepest stack", [
        (tests, lambda v: f"{figure(v)} depth tests per sample"),
        (shaded, lambda v: f"{figure(v)} shaded samples per sample")])
    if ray and kind in ("flat", "slow"):
        return (f"{name} hardly notices the layers ({power(fit, 'layers')}): a ray stops at the "
                "nearest hit." + counted)
    if not ray and kind in ("linear", "sublinear", "superlinear") and shaded is not None:
        if shaded <= 1.05:
            return (f"{name} grows with the layers as {power(fit, 'layers')}: it visits every "
                    "layer at every sample, and shades each sample once, after visibility: the "
                    "overdraw is paid in depth tests only." + counted)
        return (f"{name} grows with the layers as {power(fit, 'layers')}: it visits every layer "
                "at every sample and shades each layer that passes the depth test (overdraw)."
                + counted)
    return f"{name} grows with the layers as {power(fit, 'layers')}." + counted
