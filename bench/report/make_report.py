#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""The performance report of `rvr bench`: report.md and a self-contained report.html.

    /usr/bin/python3 bench/report/make_report.py RESULTS.json OUT_DIR

RESULTS.json is Google Benchmark JSON as `rvr bench` writes it (and `rvr report` merges); each
entry carries its configuration in "rvr_config" (app/bench/bench_config.h). `rvr report` runs
this script.
Plots come from matplotlib (Debian's python3-matplotlib), embedded in the page as inline SVG.
What each figure means: bench/README.md.
"""
import io
import json
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# The renderers the crossovers compare, and the size and spp they are judged at.
RAY, RASTER = "raycast:embree", "raster:tiled"
CROSSOVER_SIZE, CROSSOVER_SPP = (1920, 1080), 1
AMORTISE = [1, 10, 100]
# A power law "holds" on a range where every point lies within this factor of the fit.
FIT_TOLERANCE = 1.25
MIB = 1024.0 * 1024.0


# ---- reading ---------------------------------------------------------------------------------

def load(path):
    with open(path) as f:
        doc = json.load(f)
    ok, failed = [], []
    for e in doc["benchmarks"]:
        (failed if e.get("error_occurred") else ok).append(e)
    return doc.get("context", {}), ok, failed


def cfg(e):
    return e["rvr_config"]


def label(e):
    c = cfg(e)
    return e.get("label", c["renderer"]) + (" (streamed)" if c.get("stream") else "")


def family_name(family):
    """'gen:sphere?tris={n}' -> 'sphere'; a file -> its name."""
    if family.startswith("gen:"):
        return family[4:].split("?")[0]
    return os.path.basename(family)


# ---- fits and crossovers ---------------------------------------------------------------------

def fit_power_law(xs, ys):
    """Least squares of log y = a + b log x: returns (b, a)."""
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    n = len(lx)
    mx, my = sum(lx) / n, sum(ly) / n
    sxx = sum((x - mx) ** 2 for x in lx)
    if sxx == 0:
        return 0.0, my
    b = sum((x - mx) * (y - my) for x, y in zip(lx, ly)) / sxx
    return b, my - b * mx


def best_fit(points):
    """The widest contiguous range of points (at least 2; ties: the upper end, where fixed costs
    matter least) on which one power law holds within FIT_TOLERANCE. Returns dict or None."""
    pts = sorted((x, y) for x, y in points if x > 0 and y > 0)
    if len(pts) < 2:
        return None
    best = None
    for i in range(len(pts)):
        for j in range(i + 2, len(pts) + 1):
            xs, ys = zip(*pts[i:j])
            b, a = fit_power_law(xs, ys)
            worst = max(abs(math.log(y) - (a + b * math.log(x))) for x, y in zip(xs, ys))
            if worst > math.log(FIT_TOLERANCE):
                continue
            key = (j - i, xs[-1])
            if best is None or key > best["key"]:
                best = {"key": key, "exponent": b, "a": a, "lo": xs[0], "hi": xs[-1], "points": j - i,
                        "of": len(pts)}
    return best


def interpolate(points, x):
    """Piecewise linear in log-log through sorted (x, y) points; None outside their range."""
    if not points or x < points[0][0] or x > points[-1][0]:
        return None
    for (x0, y0), (x1, y1) in zip(points, points[1:]):
        if x0 <= x <= x1:
            if x1 == x0:
                return y0
            t = (math.log(x) - math.log(x0)) / (math.log(x1) - math.log(x0))
            return math.exp(math.log(y0) + t * (math.log(y1) - math.log(y0)))
    return points[-1][1] if x == points[-1][0] else None


def crossings(f, xs):
    """Every x where f changes sign between consecutive xs, found by bisection in log x.
    Returns a list of (x, sign below) with sign -1 when f < 0 below the crossing."""
    found = []
    vals = [(x, f(x)) for x in xs]
    vals = [(x, v) for x, v in vals if v is not None]
    for (x0, v0), (x1, v1) in zip(vals, vals[1:]):
        if v0 == 0 or (v0 < 0) == (v1 < 0):
            continue
        lo, hi = math.log(x0), math.log(x1)
        for _ in range(60):
            mid = 0.5 * (lo + hi)
            vm = f(math.exp(mid))
            if vm is None:
                break
            if (vm < 0) == (v0 < 0):
                lo = mid
            else:
                hi = mid
        found.append((math.exp(0.5 * (lo + hi)), -1 if v0 < 0 else 1, x0, x1))
    return found


def curve(entries, value):
    """Sorted (x, value(e)) over entries keyed by x, the last measured kept per x."""
    by_x = {}
    for x, e in entries:
        v = value(e)
        if v is not None and v > 0:
            by_x[x] = v
    return sorted(by_x.items())


def frame_ms(e):
    return e["real_time"]


def build_ms(e):
    return e.get("build_ms", 0.0) if e.get("build_per_scene") else 0.0


# ---- plots ----------------------------------------------------------------------------------

class Figures:
    """Each figure as inline SVG, with its caption and teaching paragraph."""

    def __init__(self):
        self.items = []

    def add(self, fig, title, paragraph, fits_rows):
        buf = io.StringIO()
        fig.savefig(buf, format="svg", bbox_inches="tight")
        plt.close(fig)
        svg = buf.getvalue()
        svg = svg[svg.index("<svg"):]
        self.items.append({"title": title, "svg": svg, "paragraph": paragraph, "fits": fits_rows})


COLORS = {}


def color_of(name):
    """One colour per renderer in every plot: its build, streamed runs and families alike."""
    base = name.split(" ")[0]
    if base not in COLORS:
        palette = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        COLORS[base] = palette[len(COLORS) % len(palette)]
    return COLORS[base]


def line_plot(ax, series, xlabel, ylabel, fits_out, plot_name):
    """series: {label: [(x, y)]}; draws each with markers, fits a power law and notes it."""
    for name in sorted(series):
        pts = series[name]
        if not pts:
            continue
        xs, ys = zip(*pts)
        fit = best_fit(pts)
        text = name
        if fit:
            text += f"  ~x^{fit['exponent']:.2f} on [{fit['lo']:.3g}, {fit['hi']:.3g}]"
            fits_out.append((plot_name, name, fit))
        style = "--" if name.endswith("build") else "-"
        ax.plot(xs, ys, style, marker="o", markersize=4, label=text, color=color_of(name))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)


def new_figure(width=7.5, height=4.5, columns=1):
    fig, axes = plt.subplots(1, columns, figsize=(width, height), squeeze=False)
    return fig, axes[0]


def fmt_ms(v):
    return "-" if v is None else (f"{v:.3g}" if v < 1000 else f"{v:.0f}")


def fmt_n(v):
    if v is None:
        return "-"
    if v >= 1e4:
        return f"{v:.3g}"
    return f"{v:.0f}"


def fmt_mib(b):
    return "-" if b is None or b < 0 else f"{b / MIB:.1f}"


# ---- the report's sections -----------------------------------------------------------------

def by_axis(entries, axis):
    return [e for e in entries if cfg(e)["axis"] == axis]


def time_series(entries, x_of, with_build=True):
    series = defaultdict(list)
    for e in entries:
        series[label(e)].append((x_of(e), e))
        if with_build and e.get("build_per_scene") and e.get("build_ms", 0) > 0 and \
                cfg(e)["renderer"] == RAY:
            series[label(e) + " build"].append((x_of(e), dict(e, real_time=e["build_ms"])))
    return {k: curve(v, frame_ms) for k, v in series.items()}


def teaching_triangles(fits):
    ray = [f for p, n, f in fits if n == RAY]
    ras = [f for p, n, f in fits if n == RASTER]
    parts = ["Frame time against the number of triangles, one line per renderer (log-log: a "
             "straight line of slope k is growth as N^k). The dashed line is raycast:embree's BVH "
             "build, paid once per scene and kept out of its frame."]
    if ray:
        parts.append(f"Ray casting's frame grows as N^{ray[0]['exponent']:.2f} here: each ray "
                     "descends a tree whose depth grows as log N, so its cost per pixel barely "
                     "moves while the scene grows by orders of magnitude.")
    if ras:
        parts.append(f"Rasterization's grows as N^{ras[0]['exponent']:.2f}: its outer loop is "
                     "over triangles, and every triangle is transformed, clipped, set up and "
                     "binned every frame, whether it covers a pixel or not.")
    parts.append("Where the lines cross is where the loop order stops paying off: below it the "
                 "pixels dominate and the rasterizer's cheap per-triangle work wins; above it the "
                 "triangles dominate and the BVH's logarithm wins (if the build is amortised).")
    return " ".join(parts)


TEACH_PIXELS = (
    "Frame time against the number of pixels at a fixed scene. Both loops have the pixels as one "
    "of their two factors, so both grow with the image; the slopes tell how much of each frame "
    "is per-pixel work. A ray caster pays a full BVH descent per pixel (slope near 1); a "
    "rasterizer pays per-triangle set-up regardless of size and then per covered pixel, so its "
    "slope is below 1 until the pixels dominate. Where the two lines cross, the image size at "
    "which the loop order flips for this scene.")
TEACH_SPP = (
    "Frame time against samples per pixel (1, 4, 16). Supersampling multiplies the samples, not "
    "the triangles: a ray caster's work is per sample, so it scales almost linearly; a forward "
    "rasterizer tests more samples per triangle but sets each triangle up once, and a deferred "
    "one shades each sample once after visibility is known.")
TEACH_DEPTH = (
    "Frame time against depth complexity (gen:stack: that many screen-filling layers, the "
    "triangle count held fixed). A ray stops at the nearest hit, so ray casting hardly notices "
    "the layers behind it; a rasterizer visits every layer at every sample, and a forward one "
    "shades each layer that passes the depth test (drawn back to front, all of them): this is "
    "overdraw, and deferred shading pays it in depth tests only.")
TEACH_MEMORY_N = (
    "Peak memory against the number of triangles: the ledger (what the renderers booked, by "
    "category) beside the resident set the kernel measured above the process's baseline before "
    "loading. A ray caster holds the whole scene and its BVH, both growing with N; a rasterizer "
    "holds framebuffers and bins, and streamed it holds neither the mesh nor more than one "
    "batch: flat in N. The gap between ledger and RSS is what nobody books: allocator slack, "
    "thread stacks, libraries' own buffers.")
TEACH_MEMORY_PIXELS = (
    "Peak memory against pixels x samples: the framebuffers (colour, depth, ids per sample) "
    "grow linearly with both, for every renderer alike; the scene's share is fixed here.")


def section_memory_rows(entries):
    rows = []
    for e in sorted(entries, key=lambda e: (cfg(e)["group"], label(e), e.get("triangles", 0),
                                            e.get("pixels", 0), e.get("spp", 1))):
        ledger = e.get("ledger_total_peak_bytes")
        rss = e.get("rss_above_baseline_bytes")
        ratio = (rss / ledger) if ledger and rss and ledger > 0 and rss > 0 else None
        rows.append((e["name"], fmt_mib(ledger), fmt_mib(rss),
                     "-" if ratio is None else f"{ratio:.2f}", explain_gap(e, ratio)))
    return rows


def explain_gap(e, ratio):
    if ratio is None:
        return ""
    if 0.9 <= ratio <= 1.1:
        return "within 10%"
    if e.get("ledger_total_peak_bytes", 0) < 32 * MIB:
        return "small frame: libraries, thread stacks and allocator arenas dominate"
    if ratio > 1.1:
        return "above the ledger: unbooked allocations (allocator slack, library buffers)"
    return "below the ledger: booked memory never touched (reserved, not resident)"


def crossover_section(entries):
    """Bisection over N at 1920x1080 spp 1: raycast:embree's frame (with its build over k frames)
    against raster:tiled's, per scene family."""
    w, h = CROSSOVER_SIZE
    rows = []
    families = sorted({cfg(e)["family"] for e in entries if cfg(e)["axis"] == "triangles"})
    for fam in families:
        pick = [e for e in entries if cfg(e)["family"] == fam and not cfg(e)["stream"] and
                cfg(e)["width"] == w and cfg(e)["height"] == h and cfg(e)["spp"] == CROSSOVER_SPP
                and cfg(e)["axis"] == "triangles"]
        a = [(e["triangles"], e) for e in pick if label(e) == RAY]
        b = [(e["triangles"], e) for e in pick if label(e) == RASTER]
        if len(a) < 2 or len(b) < 2:
            continue
        fa, ba, fb = curve(a, frame_ms), curve(a, lambda e: max(build_ms(e), 1e-6)), curve(b, frame_ms)
        xs = sorted({x for x, _ in fa} | {x for x, _ in fb})
        for k in [None] + AMORTISE:
            def f(n, k=k):
                ya, yb = interpolate(fa, n), interpolate(fb, n)
                if ya is None or yb is None:
                    return None
                if k:
                    bb = interpolate(ba, n)
                    if bb is None:
                        return None
                    ya += bb / k
                return math.log(ya) - math.log(yb)
            what = "frame" if k is None else f"frame + build/{k}"
            found = crossings(f, xs)
            lo, hi = max(fa[0][0], fb[0][0]), min(fa[-1][0], fb[-1][0])
            if not found:
                v = f(lo)
                winner = "-" if v is None else (RAY if v < 0 else RASTER)
                rows.append((family_name(fam), what, "none", f"[{fmt_n(lo)}, {fmt_n(hi)}]",
                             f"{winner} throughout"))
            for x, sign, x0, x1 in found:
                below = RAY if sign < 0 else RASTER
                above = RASTER if sign < 0 else RAY
                rows.append((family_name(fam), what, fmt_n(x), f"[{fmt_n(x0)}, {fmt_n(x1)}]",
                             f"{below} below, {above} above"))
    return rows


def resolution_flip_section(entries):
    rows = []
    pick = [e for e in entries if cfg(e)["axis"] == "pixels" and not cfg(e)["stream"]]
    for scene in sorted({cfg(e)["scene"] for e in pick}):
        a = [(e["pixels"], e) for e in pick if cfg(e)["scene"] == scene and label(e) == RAY]
        b = [(e["pixels"], e) for e in pick if cfg(e)["scene"] == scene and label(e) == RASTER]
        if len(a) < 2 or len(b) < 2:
            continue
        fa, fb = curve(a, frame_ms), curve(b, frame_ms)
        xs = sorted({x for x, _ in fa} | {x for x, _ in fb})

        def f(p):
            ya, yb = interpolate(fa, p), interpolate(fb, p)
            return None if ya is None or yb is None else math.log(ya) - math.log(yb)
        found = crossings(f, xs)
        if not found:
            v = f(xs[0])
            winner = "-" if v is None else (RAY if v < 0 else RASTER)
            rows.append((scene, "none", f"[{fmt_n(xs[0])}, {fmt_n(xs[-1])}] pixels",
                         f"{winner} throughout"))
        for x, sign, x0, x1 in found:
            side = math.sqrt(x * 16 / 9)
            rows.append((scene, f"{fmt_n(x)} pixels (about {side:.0f}x{side * 9 / 16:.0f})",
                         f"[{fmt_n(x0)}, {fmt_n(x1)}]",
                         f"{RAY if sign < 0 else RASTER} below, {RASTER if sign < 0 else RAY} above"))
    return rows


def targets_section(entries):
    """Item 4's targets, each with its figure where the results hold the data."""
    rows = []
    w, h = 1920, 1080

    def find(renderer, scene_pred):
        for e in entries:
            c = cfg(e)
            if label(e) == renderer and c["width"] == w and c["height"] == h and c["spp"] == 1 \
                    and scene_pred(c):
                return e
        return None
    scenes = [("bunny", lambda c: c["scene"].endswith("bunny.obj")),
              ("sphere 1M", lambda c: c["scene"] == "gen:sphere?tris=1000000" and not c["stream"]),
              ("sphere 4M", lambda c: c["scene"] == "gen:sphere?tris=4000000" and not c["stream"])]
    # Against Embree's own tools, bench_raycast's full frame (peers.sh, same rounds) where the
    # results have it, else rvr render's.
    def ours_for(renderer, pred):
        return (find("embree_full", pred) or find(RAY, pred)) if renderer == RAY else \
            find(renderer, pred)
    # llvmpipe at its best is llvmpipe_app (peers.sh: bench_llvmpipe's application draw); the
    # witness gl:llvmpipe, which also keeps ids and float depth, is shown beside it.
    for peer, ours, limit in (("llvmpipe_app", RASTER, 0.5), ("gl:llvmpipe", RASTER, None),
                              ("viewer_stream", RAY, 1.0)):
        target = f"{ours} <= {limit}x {peer}" if limit else f"{ours} / {peer} (the witness)"
        for name, pred in scenes:
            a, b = ours_for(ours, pred), find(peer, pred)
            if a and b:
                r = a["real_time"] / b["real_time"]
                verdict = ("met" if r <= limit else "not met") if limit else "for reference"
                rows.append((target, name, f"{r:.2f}", verdict))
            else:
                missing = peer if not b else ours
                rows.append((target, name, "no data", f"{missing} not in these results"))
    for name, pred in scenes:
        a, b, bare = ours_for(RAY, pred), find("embree_store", pred), find("embree_bare", pred)
        if a and b:
            r = a["real_time"] / b["real_time"]
            against_bare = f" (against the bare loop: {a['real_time'] / bare['real_time']:.2f})" \
                if bare else ""
            rows.append(("raycast:embree <= 1.15x embree_store", name, f"{r:.2f}{against_bare}",
                         "met" if r <= 1.15 else "not met"))
        else:
            rows.append(("raycast:embree <= 1.15x embree_store", name, "no data",
                         "embree_store (bench_raycast) not in these results"))
    streamed = [e for e in entries if cfg(e)["stream"] and e.get("triangles", 0) >= 1e8 - 1e6 and
                cfg(e)["width"] == w and cfg(e)["height"] == h]
    if streamed:
        e = streamed[0]
        over = (e.get("rss_above_baseline_bytes", 0) - e.get("ledger_framebuffers_peak_bytes", 0))
        rows.append(("raster streaming 1e8 within framebuffers + 32 MiB", "sphere 1e8",
                     f"{fmt_mib(over)} MiB over the framebuffers",
                     "met" if over <= 32 * MIB else "not met"))
    else:
        rows.append(("raster streaming 1e8 within framebuffers + 32 MiB", "sphere 1e8", "no data",
                     "no streamed 1e8 entry at 1920x1080"))
    return rows


def accounting_rows(entries):
    """Where each child's wall time went: its phases, and what they leave out."""
    rows = []
    for e in entries:
        if not cfg(e)["stream"] and e.get("triangles", 0) < 1e7:
            continue
        phases = {p: e.get(p + "_ms", 0.0) for p in ("load", "build", "render", "shade", "write")}
        rows.append((e["name"], fmt_ms(e.get("child_wall_ms")), fmt_ms(e.get("startup_ms")),
                     fmt_ms(phases["load"]),
                     fmt_ms(phases["build"]), fmt_ms(phases["render"]), fmt_ms(phases["write"]),
                     fmt_ms(e.get("unaccounted_ms"))))
    return rows


# ---- writing -------------------------------------------------------------------------------

def md_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def html_escape(s):
    return str(s).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def html_table(header, rows):
    head = "".join(f"<th>{html_escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html_escape(c)}</td>" for c in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


# Marks each figure drawn once the browser has laid its SVG out with a non-empty box and
# something in it; the page test (tests/app/test_perf_report.cpp) reads these marks.
CHECK_SCRIPT = """
<script>
window.rvrErrors = [];
window.addEventListener('error', function (e) { window.rvrErrors.push(String(e.message)); });
window.addEventListener('load', function () {
  var figures = document.querySelectorAll('figure.plot');
  var drawn = 0;
  figures.forEach(function (f) {
    var svg = f.querySelector('svg');
    var ok = false;
    if (svg) {
      var box = svg.getBoundingClientRect();
      var marks = svg.querySelectorAll('path, use').length;
      ok = box.width > 50 && box.height > 50 && marks > 5;
    }
    f.setAttribute('data-drawn', ok ? 'yes' : 'no');
    if (ok) drawn++;
  });
  document.body.setAttribute('data-figures', String(figures.length));
  document.body.setAttribute('data-drawn', String(drawn));
  document.body.setAttribute('data-errors', String(window.rvrErrors.length));
});
</script>
"""


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: make_report.py RESULTS.json OUT_DIR")
    context, entries, failed = load(sys.argv[1])
    out_dir = sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    figures = Figures()
    fits = []

    # Frame time against N, one figure per scene family (streamed entries with their family).
    tri = by_axis(entries, "triangles")
    for fam in sorted({family_name(cfg(e)["family"]) for e in tri}):
        sel = [e for e in tri if family_name(cfg(e)["family"]) == fam and
               cfg(e)["width"] == CROSSOVER_SIZE[0] and cfg(e)["height"] == CROSSOVER_SIZE[1] and
               cfg(e)["spp"] == 1]
        series = time_series(sel, lambda e: e["triangles"])
        if not any(len(v) >= 1 for v in series.values()):
            continue
        fig, (ax,) = new_figure()
        rows = []
        line_plot(ax, series, "triangles N", "ms per frame (1920x1080, 1 spp)", rows,
                  f"frame vs N ({fam})")
        ax.set_title(f"Frame time against triangles: gen:{fam}")
        fits += rows
        figures.add(fig, f"Frame time against triangles ({fam})", teaching_triangles(rows), rows)

    for axis, x_of, xlabel, title, teach in (
            ("pixels", lambda e: e["pixels"], "pixels", "Frame time against pixels", TEACH_PIXELS),
            ("spp", lambda e: e["spp"], "samples per pixel", "Frame time against samples per pixel",
             TEACH_SPP),
            ("layers", lambda e: cfg(e)["n"], "depth complexity (layers)",
             "Frame time against depth complexity", TEACH_DEPTH)):
        sel = by_axis(entries, axis)
        if not sel:
            continue
        series = time_series(sel, x_of, with_build=False)
        fig, (ax,) = new_figure()
        rows = []
        line_plot(ax, series, xlabel, "ms per frame", rows, title.lower())
        ax.set_title(title + " (" + ", ".join(sorted({cfg(e)["scene"] for e in sel})) + ")",
                     fontsize=9)
        fits += rows
        figures.add(fig, title, teach, rows)

    # Memory: ledger and RSS above baseline, side by side.
    for sel, x_of, xlabel, title, teach in (
            (tri, lambda e: e["triangles"], "triangles N", "Peak memory against triangles",
             TEACH_MEMORY_N),
            (by_axis(entries, "pixels") + by_axis(entries, "spp"),
             lambda e: e["pixels"] * e["spp"], "pixels x spp",
             "Peak memory against pixels x samples", TEACH_MEMORY_PIXELS)):
        if not sel:
            continue
        fig, axes = new_figure(11, 4.5, 2)
        rows = []
        for ax, key, what in ((axes[0], "ledger_total_peak_bytes", "ledger peak"),
                              (axes[1], "rss_above_baseline_bytes", "RSS above baseline")):
            series = defaultdict(list)
            for e in sel:
                name = label(e) + ("" if cfg(e)["axis"] != "triangles" else
                                   " " + family_name(cfg(e)["family"]))
                series[name].append((x_of(e), dict(e, real_time=e.get(key, -1) / MIB)))
            series = {k: curve(v, frame_ms) for k, v in series.items()}
            line_plot(ax, series, xlabel, f"MiB ({what})", rows, f"{title.lower()}: {what}")
            ax.set_title(what, fontsize=9)
        fig.suptitle(title)
        figures.add(fig, title, teach, rows)

    fit_rows = [(p, n, f"{f['exponent']:.2f}", f"[{f['lo']:.3g}, {f['hi']:.3g}]",
                 f"{f['points']} of {f['of']}") for p, n, f in fits]
    fit_header = ("plot", "line", "exponent", "range it holds on", "points")
    cross = crossover_section(entries)
    cross_header = ("scene", "criterion", "crossover N", "between measured N", "order")
    flips = resolution_flip_section(entries)
    flip_header = ("scene", "order flips at", "between measured", "order")
    targets = targets_section(entries)
    target_header = ("target", "scene", "figure", "verdict")
    memory = section_memory_rows(entries)
    memory_header = ("configuration", "ledger peak MiB", "RSS above baseline MiB", "RSS/ledger",
                     "gap")
    accounting = accounting_rows(entries)
    accounting_header = ("configuration", "child wall ms", "process start", "load", "build",
                         "render", "write", "outside these")
    failed_rows = [(e["name"], e.get("error_message", "")) for e in failed]
    all_rows = [(e["name"], fmt_ms(e["real_time"]), fmt_ms(e.get("build_ms")),
                 fmt_ms(e.get("cpu_time")), fmt_mib(e.get("ledger_total_peak_bytes")),
                 fmt_mib(e.get("rss_above_baseline_bytes"))) for e in entries]
    all_header = ("configuration", "frame ms", "build ms", "cpu ms", "ledger MiB", "RSS MiB")

    host = (f"{context.get('host_name', '?')}, {context.get('num_cpus', '?')} CPUs, "
            f"build {context.get('rvr_build', {}).get('id', '?')}, {context.get('date', '')}")
    intro = ("When does ray casting win, when does rasterization, and why? Each entry is one "
             "configuration measured in a child process (`rvr render --stats`); frame times are "
             "wall-clock medians of the repeats. A ray caster's frame leaves out its build (the "
             "acceleration structure, once per scene), which the crossovers add back over 1, 10 "
             "and 100 frames; a rasterizer's frame includes its build (transform, set-up, "
             "binning: every frame). Compare times as ratios within one report.")
    sections = [
        ("Crossovers over N (1920x1080, 1 spp)", cross_header, cross,
         "Bisection over N on the measured curves (log-log interpolation): where raycast:embree "
         "and raster:tiled take equally long, for the frame alone and with the BVH build spread "
         "over 1, 10 and 100 frames."),
        ("Resolution where the order flips", flip_header, flips,
         "The same bisection over the pixel count at a fixed scene."),
        ("Fitted growth exponents", fit_header, fit_rows,
         f"Each line's power law on the widest range where every point lies within "
         f"{FIT_TOLERANCE}x of it."),
        ("Targets", target_header, targets, "The performance targets, each with its figure."),
        ("Memory: ledger against RSS", memory_header, memory,
         "The ledger's peak beside the child's resident set above its baseline."),
        ("Where the time goes (streamed and large runs)", accounting_header, accounting,
         "Each child's wall time beside its phases (ms; build and render are medians per frame, "
         "load and write once)."),
        ("Failed configurations", ("configuration", "error"), failed_rows, ""),
        ("Every entry", all_header, all_rows, ""),
    ]

    md = [f"# rvr performance report\n\n{host}\n\n{intro}\n"]
    for title, header, rows, text in sections:
        md.append(f"## {title}\n\n{text}\n\n" + (md_table(header, rows) if rows else "(none)") + "\n")
    md.append("## Plots\n\nIn report.html; what each shows:\n")
    for f in figures.items:
        md.append(f"- **{f['title']}.** {f['paragraph']}")
    with open(os.path.join(out_dir, "report.md"), "w") as out:
        out.write("\n".join(md) + "\n")

    html = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>rvr performance report</title>",
            "<style>body{font-family:sans-serif;max-width:1150px;margin:2em auto;padding:0 1em}"
            "table{border-collapse:collapse;font-size:13px;margin:1em 0}"
            "td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}"
            "figure{margin:2em 0}figure svg{max-width:100%;height:auto}"
            "figcaption{font-size:14px;max-width:900px}</style></head><body>",
            f"<h1>rvr performance report</h1><p>{html_escape(host)}</p><p>{html_escape(intro)}</p>"]
    for f in figures.items:
        html.append(f"<figure class='plot'><h2>{html_escape(f['title'])}</h2>{f['svg']}"
                    f"<figcaption>{html_escape(f['paragraph'])}</figcaption></figure>")
    for title, header, rows, text in sections:
        html.append(f"<h2>{html_escape(title)}</h2><p>{html_escape(text)}</p>" +
                    (html_table(header, rows) if rows else "<p>(none)</p>"))
    html.append(CHECK_SCRIPT + "</body></html>")
    with open(os.path.join(out_dir, "report.html"), "w") as out:
        out.write("\n".join(html) + "\n")
    print(f"{len(figures.items)} plots, {len(entries)} entries, {len(failed)} failed")


if __name__ == "__main__":
    main()
