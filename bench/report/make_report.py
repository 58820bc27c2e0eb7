#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""The performance report of `rvr bench`: report.md (with its plots as SVG files beside it), a
self-contained report.html, report.json (every derived figure, for scripts and CI) and
samples.csv (every timed frame).

    /usr/bin/python3 bench/report/make_report.py RESULTS.json OUT_DIR [--baseline OLD.json]
                                                 [--seed SEED]

RESULTS.json is Google Benchmark JSON as `rvr bench` writes it (and `rvr report` merges), read
by samples.py; with --baseline, a second such file (an older run, any build) that the report
compares configuration by configuration (baseline.py). SEED seeds every bootstrap interval
(stats.py) and is recorded in report.json. `rvr report` runs this script with Debian's
python3-matplotlib. What each figure means: bench/README.md.
"""
import argparse
import json
import os
import sys

sys.dont_write_bytecode = True  # nothing written into the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import baseline  # noqa: E402
import crossovers  # noqa: E402
import exponents  # noqa: E402
import memory  # noqa: E402
import noise  # noqa: E402
import plots  # noqa: E402
import prose  # noqa: E402
import samples  # noqa: E402
import targets  # noqa: E402
from rounding import figure, with_interval  # noqa: E402
from samples import family_name  # noqa: E402
from stats import DEFAULT_SEED, median  # noqa: E402
from writing import write_html, write_markdown  # noqa: E402

# The renderers the crossovers compare, and the size and spp they are judged at.
RAY, RASTER = "raycast:embree", "raster:tiled"
CROSSOVER_SIZE, CROSSOVER_SPP = (1920, 1080), 1
AMORTISE = [1, 10, 100]
COUNTERS = ("rays", "samples", "ray_triangle_tests", "triangles_in", "triangles_culled",
            "samples_covered", "depth_tests_passed", "depth_tests_failed", "shaded_samples")


def cfg(c):
    return c.config


def counters_of(c):
    out = {}
    for name in COUNTERS:
        v = c.counter(name)
        if v is not None:
            out[name] = v
    return out


class Curve:
    """One line of a plot: a renderer's configurations by x, pooled where groups repeat an x."""

    def __init__(self):
        self.at = {}

    def add(self, x, c):
        self.at.setdefault(x, []).append(c)

    def values(self, value=None):
        """{x: every repetition's figure}; value(repetition) in place of its frame median."""
        return {x: [value(r) if value else r.value for c in cs for r in c.reps]
                for x, cs in self.at.items()}

    def points(self, value=None):
        out = []
        for x, cs in sorted(self.at.items()):
            vs = [value(r) if value else r.value for c in cs for r in c.reps]
            frames = vs if value else [f for c in cs for f in c.frames]
            frames = sorted(frames)
            q1, q3 = frames[len(frames) // 4], frames[(3 * len(frames)) // 4]
            m = median(vs)
            out.append((x, m, min(q1, m), max(q3, m), any(c.noisy for c in cs)))
        return out

    def counters_at(self, x):
        return counters_of(self.at[x][0]) if x in self.at else {}


def curves(configurations, x_of):
    out = {}
    for c in configurations:
        out.setdefault(c.label, Curve()).add(x_of(c), c)
    return out


def fit_text(fit):
    if not fit["enough"]:
        return "not enough points"
    return f"~x^{with_interval(fit['value'], fit['lo'], fit['hi'])}"


class Report:
    def __init__(self, results, out_dir, seed):
        self.results = results
        self.configs = results.configurations
        self.out_dir = out_dir
        self.seed = seed
        self.figures = plots.Figures(out_dir)
        self.exponents, self.crossovers, self.flips, self.ratio_tables = [], [], [], []

    def axis(self, axis):
        return [c for c in self.configs if cfg(c)["axis"] == axis]

    def fit_lines(self, plot, scene, lines, var):
        """Fits every line of a plot; records them; returns {line: fit}."""
        fits = {}
        for name, curve in lines.items():
            fit = exponents.fit(curve.values(), self.seed, (plot, name))
            fits[name] = fit
            self.exponents.append(dict(fit, plot=plot, scene=scene, line=name, variable=var,
                                       resolved=fit["enough"]))
        return fits

    # ---- frame time against N, with the crossovers ----------------------------------------

    def triangles(self):
        tri = [c for c in self.axis("triangles") if (cfg(c)["width"], cfg(c)["height"]) ==
               CROSSOVER_SIZE and cfg(c)["spp"] == CROSSOVER_SPP]
        for fam in sorted({family_name(cfg(c)["family"]) for c in tri}):
            sel = [c for c in tri if family_name(cfg(c)["family"]) == fam]
            lines = curves(sel, lambda c: c.entry["triangles"])
            lines = {(k + " " + fam if "streamed" not in k else k): v for k, v in lines.items()}
            plot = f"frame vs N ({fam})"
            fits = self.fit_lines(plot, fam, lines, "N")
            records = self.crossover(fam, [c for c in sel if not cfg(c)["stream"]])
            fig, (ax,) = plots.new_figure()
            series = {f"{k}  {fit_text(fits[k])}": v.points() for k, v in lines.items()}
            ray = lines.get(f"{RAY} {fam}")
            if ray and any(r.build_ms > 0 for cs in ray.at.values() for c in cs for r in c.reps):
                build = ray.points(lambda r: max(r.build_ms, 1e-6))
                series[f"{RAY} {fam} build"] = build
            plots.series_plot(ax, series, "triangles N", "ms per frame (1920x1080, 1 spp)")
            plots.mark_crossovers(ax, records.get("frame", []), "crossover")
            plots.finish(ax, f"Frame time against triangles: gen:{fam}")
            self.figures.add(fig, f"frame_n_{fam}", f"Frame time against triangles ({fam})",
                             self.teach_triangles(fam, lines, fits, records.get("frame", [])))

    def crossover(self, fam, sel):
        out = {}
        for k in [None] + AMORTISE:
            what = "frame" if k is None else f"frame + build/{k}"
            numerator = (lambda r: r.value) if k is None else \
                (lambda r, k=k: r.value + r.build_ms / k)
            points = crossovers.paired_ratios(sel, RAY, RASTER, lambda c: c.entry["triangles"],
                                              numerator)
            found = crossovers.find(points, self.seed, ("crossover", fam, what), RAY, RASTER)
            if not found["records"]:
                continue
            out[what] = found["records"]
            for rec in found["records"]:
                self.crossovers.append(dict(rec, scene=fam, criterion=what, x="triangles"))
            if k is None:
                self.ratio_tables.append((fam, "triangles N", found["ratios"]))
        return out

    def teach_triangles(self, fam, lines, fits, frame_records):
        parts = ["Frame time against the number of triangles, one line per renderer (log-log: a "
                 "straight line of slope k is growth as N^k; bars: the interquartile range of "
                 "every timed frame; hollow markers: flagged noisy). The dash-dotted line is "
                 "raycast:embree's BVH build, paid once per scene and kept out of its frame."]
        for name, writer in ((RAY, prose.ray_over_n), (RASTER, prose.raster_over_n)):
            key = f"{name} {fam}"
            if key not in lines:
                continue
            fit, curve = fits[key], lines[key]
            xs = sorted(curve.at)
            lo, hi = fit["range"] if fit["enough"] else (xs[0], xs[-1])
            ratio = exponents.ratio_between(curve.values(), self.seed, ("ratio", key))
            parts.append(writer(name, fit, (curve.counters_at(lo), curve.counters_at(hi)), ratio))
        parts.append(prose.crossover_sentence(frame_records, "frame alone"))
        return " ".join(parts)

    # ---- pixels, spp, layers ----------------------------------------------------------------

    def other_axes(self):
        for axis, x_of, xlabel, title, base2 in (
                ("pixels", lambda c: c.entry["pixels"], "pixels", "Frame time against pixels",
                 False),
                ("spp", lambda c: cfg(c)["spp"], "samples per pixel",
                 "Frame time against samples per pixel", True),
                ("layers", lambda c: cfg(c)["n"], "depth complexity (layers)",
                 "Frame time against depth complexity", True)):
            sel = self.axis(axis)
            if not sel:
                continue
            scenes = sorted({cfg(c)["scene"] for c in sel}) if axis != "layers" else \
                sorted({cfg(c)["family"] for c in sel})
            lines = curves(sel, x_of)
            fits = self.fit_lines(title.lower(), ", ".join(scenes), lines, axis)
            fig, (ax,) = plots.new_figure()
            plots.series_plot(ax, {f"{k}  {fit_text(fits[k])}": v.points()
                                   for k, v in lines.items()}, xlabel, "ms per frame", base2)
            if axis == "pixels":
                for scene in scenes:
                    plots.mark_crossovers(ax, self.flip(scene, sel), "order flips")
            plots.finish(ax, title + " (" + ", ".join(scenes) + ")")
            self.figures.add(fig, axis, title, self.teach_axis(axis, sel, lines, fits, x_of))

    def flip(self, scene, sel):
        pick = [c for c in sel if cfg(c)["scene"] == scene and not cfg(c)["stream"]]
        points = crossovers.paired_ratios(pick, RAY, RASTER, lambda c: c.entry["pixels"])
        found = crossovers.find(points, self.seed, ("flip", scene), RAY, RASTER)
        for rec in found["records"]:
            self.flips.append(dict(rec, scene=scene, criterion="frame", x="pixels"))
        if found["ratios"]:
            self.ratio_tables.append((scene, "pixels", found["ratios"]))
        return found["records"]

    def teach_axis(self, axis, sel, lines, fits, x_of):
        parts = []
        if axis == "pixels":
            parts.append("Frame time against the number of pixels at a fixed scene. Both loops "
                         "have the pixels as one of their two factors; the slopes tell how much "
                         "of each frame is per-pixel work.")
        elif axis == "spp":
            parts.append(prose.spp_intro(sorted({x_of(c) for c in sel})))
        else:
            layers = sorted({x_of(c) for c in sel})
            parts.append(f"Frame time against depth complexity (gen:stack: {prose.listing(layers)} "
                         "screen-filling layers, the triangle count held fixed).")
        for name in sorted(lines):
            fit, curve = fits[name], lines[name]
            ratio = exponents.ratio_between(curve.values(), self.seed, ("ratio", axis, name))
            ray = name.startswith("raycast:")
            if axis == "pixels":
                parts.append(prose.pixels_sentence(name, fit, ratio, ray))
            elif axis == "spp":
                parts.append(prose.spp_sentence(name, fit, ratio, ray))
            else:
                parts.append(prose.depth_sentence(name, fit, ratio, ray,
                                                  curve.counters_at(max(curve.at))))
        if axis == "pixels":
            for rec in self.flips:
                if rec["value"] is None or not rec["resolved"]:
                    why = rec["reason"] if not rec["resolved"] else rec["order"]
                    parts.append(f"On {rec['scene']} the order does not flip measurably: {why}.")
                else:
                    parts.append(f"On {rec['scene']} the order flips at "
                                 f"{with_interval(rec['value'], rec['lo'], rec['hi'])} pixels "
                                 f"({rec['order']}).")
        return " ".join(parts)

    # ---- memory -----------------------------------------------------------------------------

    def memory(self):
        tri = self.axis("triangles")
        for sel, x_of, xlabel, title, teach in (
                (tri, lambda c: c.entry["triangles"], "triangles N",
                 "Peak memory against triangles",
                 "Peak memory against the number of triangles: the ledger (what the renderers "
                 "booked) beside the resident set the kernel measured above the process's "
                 "baseline before loading. The gap between the two is what nobody books: "
                 "allocator slack, thread stacks, libraries' own buffers."),
                (self.axis("pixels") + self.axis("spp"),
                 lambda c: c.entry["pixels"] * c.entry["spp"], "pixels x spp",
                 "Peak memory against pixels x samples",
                 "Peak memory against pixels x samples: the framebuffers (colour, depth, ids per "
                 "sample) grow with both.")):
            if not sel:
                continue
            fig, axes = plots.new_figure(11, 4.5, 2)
            for ax, key, what in ((axes[0], "ledger_total_peak_bytes", "ledger peak"),
                                  (axes[1], "rss_above_baseline_bytes", "RSS above baseline")):
                series = {}
                for c in sel:
                    name = c.label + ("" if cfg(c)["axis"] != "triangles" or cfg(c)["stream"]
                                      else " " + family_name(cfg(c)["family"]))
                    v = c.counter(key, -1)
                    if v > 0:
                        series.setdefault(name, []).append((x_of(c), v / memory.MIB,
                                                            v / memory.MIB, v / memory.MIB,
                                                            c.noisy))
                plots.series_plot(ax, series, xlabel, f"MiB ({what})")
                plots.finish(ax, what)
            fig.suptitle(title)
            self.figures.add(fig, "memory_" + xlabel.split()[0], title, teach)
        self.ledger_stack(tri)

    def ledger_stack(self, tri):
        by = {}
        for c in tri:
            if (cfg(c)["width"], cfg(c)["height"]) != CROSSOVER_SIZE or \
                    family_name(cfg(c)["family"]) != "sphere" or \
                    c.label.split(" ")[0] not in (RAY, RASTER):
                continue
            cats = memory.ledger_categories(c)
            if cats:
                by.setdefault(c.label, []).append((c.entry["triangles"], cats,
                                                   c.entry["triangles"]))
        if not by:
            return
        fig, axes = plots.new_figure(4.2 * len(by), 4.2, len(by))
        plots.ledger_bars(fig, axes, by)
        fig.suptitle("The memory ledger by category (gen:sphere, 1920x1080)")
        per_tri = []
        for name, rows in sorted(by.items()):
            n, cats, tris = max(rows, key=lambda r: r[0])
            top = max(cats, key=cats.get)
            per_tri.append(f"{name} books {figure(sum(cats.values()) / tris, 2)} bytes per "
                           f"triangle at N = {figure(float(n))}, most of it {top}")
        self.figures.add(fig, "ledger", "The memory ledger by category",
                         "Each bar is one configuration's ledger peak, stacked by category, "
                         "labelled with its bytes per triangle. " + "; ".join(per_tri) + ".")

    # ---- tables -----------------------------------------------------------------------------

    def sections(self):
        cross_rows = [(r["scene"], r["criterion"], self.verdict_cell(r), r["order"],
                       f"[{figure(r['bracket'][0])}, {figure(r['bracket'][1])}]")
                      for r in self.crossovers]
        flip_rows = [(r["scene"], self.verdict_cell(r, " pixels"), r["order"],
                      f"[{figure(r['bracket'][0])}, {figure(r['bracket'][1])}]")
                     for r in self.flips]
        ratio_rows = [(scene, x_name, figure(float(r["x"])),
                       with_interval(r["ratio"], r["lo"], r["hi"]), r["pairs"])
                      for scene, x_name, rows in self.ratio_tables for r in rows]
        fit_rows = [(e["plot"], e["line"],
                     with_interval(e["value"], e["lo"], e["hi"]) if e["enough"] else e["reason"],
                     f"{e['r2']:.2f}" if e["enough"] else "-",
                     f"[{figure(e['range'][0])}, {figure(e['range'][1])}]" if e["enough"] else "-",
                     f"{e['points']} of {e['of']}" + ("" if e["holds"] or not e["enough"] else
                                                      " (no power law holds)"))
                    for e in self.exponents]
        target_rows = [(t["target"], t["scene"], t["figure"] + (" (noisy)" if t["noisy"] else ""),
                        t["verdict"]) for t in self.targets]
        entries = [(c.name + c.mark(), with_interval(c.median, *self.median_interval(c)),
                    len(c.reps), len(c.frames), figure(c.counter("build_ms", 0) or 0),
                    memory.fmt_mib(c.counter("ledger_total_peak_bytes")),
                    memory.fmt_mib(c.counter("rss_above_baseline_bytes")),
                    "; ".join(c.noise_reasons)) for c in self.configs]
        out = [
            ("Crossovers over N (1920x1080, 1 spp)",
             ("scene", "criterion", "crossover N [95% interval]", "order",
              "measured N either side"), cross_rows,
             "Where raycast:embree's frame over raster:tiled's, paired repetition by repetition, "
             "passes 1: for the frame alone and with the BVH build spread over 1, 10 and 100 "
             "frames. The interval is the bootstrap's (seed in report.json); a crossover whose "
             "ratio cannot be told from 1 anywhere, or whose interval spans more than a factor "
             f"of {crossovers.MAX_SPAN:g}, is not resolved."),
            ("Resolution where the order flips",
             ("scene", "flips at [95% interval]", "order", "measured pixels either side"),
             flip_rows, "The same over the pixel count at a fixed scene."),
            ("Paired ratios raycast:embree / raster:tiled",
             ("scene", "x", "at", "ratio [95% interval]", "pairs"), ratio_rows,
             "The geometric mean of the paired ratios at each measured x, with Student's t "
             "interval on their logarithms."),
            ("Fitted growth exponents",
             ("plot", "line", "exponent [95% interval]", "R^2", "range", "points"), fit_rows,
             f"Each line's power law on the widest run of {exponents.MIN_POINTS} or more points "
             f"within {exponents.FIT_TOLERANCE}x of it; the interval holds both the fit's "
             "residuals and the repetitions' spread."),
            ("Targets", ("target", "scene", "ratio [95% interval]", "verdict"), target_rows,
             "Each target's ratio with its interval; met only where the interval's upper end is "
             "within the limit."),
            ("Memory: ledger against RSS", memory.HEADER, memory.rows(self.configs),
             "The ledger's peak beside the child's resident set above its baseline (medians "
             "over the repetitions)."),
            ("Where the time goes (streamed and large runs)",
             ("configuration", "child wall ms", "process start", "load", "build", "render",
              "write", "outside these"), self.accounting(),
             "Each child's wall time beside its phases (ms, medians over the repetitions; "
             "build and render per frame, load and write once)."),
            ("Failed configurations", ("configuration", "error"),
             [(e["name"], e.get("error_message", "")) for e in self.results.failed], ""),
            ("Every entry", ("configuration", "frame ms [95% interval]", "repetitions",
                             "frames", "build ms", "ledger MiB", "RSS MiB", "flagged"), entries,
             "Every configuration: the median over its repetitions with the bootstrap interval, "
             "(noisy) where the bench flagged a repetition, and why."),
        ]
        return out

    def median_interval(self, c):
        from stats import BOOTSTRAP_RESAMPLES, interval, make_rng, resample
        if len(c.reps) < 2:
            return None, None
        rng = make_rng(self.seed, "entry", c.name)
        return interval([median(resample(rng, c.values)) for _ in range(BOOTSTRAP_RESAMPLES)])

    @staticmethod
    def verdict_cell(r, unit=""):
        if not r["resolved"]:
            return f"not resolved at this noise: {r['reason']}"
        if r["value"] is None:
            return "none"
        return with_interval(r["value"], r["lo"], r["hi"]) + unit

    def accounting(self):
        rows = []
        for c in self.configs:
            if not cfg(c)["stream"] and c.entry.get("triangles", 0) < 1e7:
                continue

            def ms(key):
                v = c.counter(key)
                return "-" if v is None else figure(v)
            rows.append((c.name, ms("child_wall_ms"), ms("startup_ms"), ms("load_ms"),
                         ms("build_ms"), ms("render_ms"), ms("write_ms"), ms("unaccounted_ms")))
        return rows


def shape_line(results):
    """'K child processes of M timed frames' from the data."""
    ks = sorted({len(c.reps) for c in results.configurations})
    ms = sorted({len(r.frames) for c in results.configurations for r in c.reps})
    return (f"Each configuration ran as {prose.listing(ks)} child process(es) of "
            f"{prose.listing(ms)} timed frame(s) each")


def main(argv):
    parser = argparse.ArgumentParser(description="the performance report of rvr bench")
    parser.add_argument("results")
    parser.add_argument("out_dir")
    parser.add_argument("--baseline", help="an older results file to compare against")
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED,
                        help="the seed of every bootstrap interval")
    args = parser.parse_args(argv)
    results = samples.read(args.results)
    os.makedirs(args.out_dir, exist_ok=True)
    report = Report(results, args.out_dir, args.seed)
    report.triangles()
    report.other_axes()
    report.memory()
    report.targets = targets.records(results.configurations, args.seed)
    noise_line, noise_figures = noise.summary(results)
    sections = report.sections()
    comparison = None
    if args.baseline:
        comparison = baseline.compare(samples.read(args.baseline), results, args.seed)
        sections.insert(0, ("Against the baseline", baseline.HEADER,
                            baseline.table_rows(comparison), baseline.summary(comparison)))
    ctx = results.context
    host = (f"{ctx.get('host_name', '?')}, {ctx.get('num_cpus', '?')} CPUs, "
            f"build {ctx.get('rvr_build', {}).get('id', '?')}, {ctx.get('date', '')}")
    intro = (f"When does ray casting win, when does rasterization, and why? {shape_line(results)}"
             "; a configuration's figure is the median over its repetitions of each "
             "repetition's median frame, and every derived figure carries its 95% bootstrap "
             f"interval (seed {args.seed}). A ray caster's frame leaves out its build (the "
             "acceleration structure, once per scene), which the crossovers add back over 1, 10 "
             "and 100 frames; a rasterizer's frame includes its build (every frame). Compare "
             "times as ratios within one report.")
    header = [host, noise_line, intro]
    write_markdown(os.path.join(args.out_dir, "report.md"), header, report.figures.items,
                   sections)
    write_html(os.path.join(args.out_dir, "report.html"), header, report.figures.items, sections)
    derived = {"seed": args.seed, "noise": noise_figures, "crossovers": report.crossovers,
               "flips": report.flips, "exponents": report.exponents, "targets": report.targets,
               "plots": [f["file"] for f in report.figures.items]}
    if comparison is not None:
        derived["baseline"] = comparison
    with open(os.path.join(args.out_dir, "report.json"), "w") as out:
        json.dump(derived, out, indent=1)
    samples.write_csv(results, os.path.join(args.out_dir, "samples.csv"))
    print(f"{len(report.figures.items)} plots, {len(results.configurations)} configurations, "
          f"{len(results.failed)} failed")


if __name__ == "__main__":
    main(sys.argv[1:])
