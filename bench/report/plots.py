# SPDX-License-Identifier: Apache-2.0
"""The report's plots (matplotlib), each saved as an SVG file beside report.md and inlined in
report.html: medians with interquartile bars, hollow markers where the bench flagged the
configuration as noisy, each crossover drawn with its interval, one line style per scene
family (sphere solid, soup dashed, streamed dotted, a build dash-dotted), base-2 axes for
layers and spp, and the memory ledger stacked by category."""
import io
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FixedLocator, NullLocator, ScalarFormatter  # noqa: E402

from rounding import figure, with_interval  # noqa: E402

STYLES = {"sphere": "-", "soup": "--", "streamed": ":", "build": "-."}
_COLORS = {}


def color_of(name):
    """One colour per renderer in every plot: its build, streamed runs and families alike."""
    base = name.split(" ")[0]
    if base not in _COLORS:
        palette = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        _COLORS[base] = palette[len(_COLORS) % len(palette)]
    return _COLORS[base]


def style_of(name):
    for key in ("build", "streamed", "soup", "sphere"):
        if key in name:
            return STYLES[key]
    return "-"


class Figures:
    """Each figure as an SVG file in the report's folder and as inline SVG for the page."""

    def __init__(self, out_dir):
        self.out_dir = out_dir
        self.items = []

    def add(self, fig, slug, title, paragraph):
        buf = io.StringIO()
        fig.savefig(buf, format="svg", bbox_inches="tight")
        plt.close(fig)
        svg = buf.getvalue()
        file = f"plot_{len(self.items) + 1:02d}_{slug}.svg"
        with open(os.path.join(self.out_dir, file), "w") as out:
            out.write(svg)
        self.items.append({"title": title, "svg": svg[svg.index("<svg"):], "file": file,
                           "paragraph": paragraph})


def new_figure(width=7.5, height=4.5, columns=1):
    fig, axes = plt.subplots(1, columns, figsize=(width, height), squeeze=False)
    return fig, axes[0]


def series_plot(ax, series, xlabel, ylabel, base2=False):
    """series: {name: [(x, configuration or (median, q1, q3, noisy))]}: medians joined, with
    interquartile bars."""
    ticks = set()
    for name in sorted(series):
        pts = sorted(series[name], key=lambda p: p[0])
        if not pts:
            continue
        xs = [p[0] for p in pts]
        ms = [p[1] for p in pts]
        lows = [p[1] - p[2] for p in pts]
        highs = [p[3] - p[1] for p in pts]
        color = color_of(name)
        ax.errorbar(xs, ms, yerr=[lows, highs], fmt="none", ecolor=color, capsize=2, lw=1)
        ax.plot(xs, ms, style_of(name), color=color, label=name, lw=1.2)
        for x, m, _, _, noisy in pts:
            ax.plot([x], [m], "o", markersize=4, color=color,
                    markerfacecolor="white" if noisy else color)
        ticks.update(xs)
    ax.set_yscale("log")
    if base2:
        ax.set_xscale("log", base=2)
        ax.xaxis.set_major_locator(FixedLocator(sorted(ticks)))
        ax.xaxis.set_minor_locator(NullLocator())
        ax.xaxis.set_major_formatter(ScalarFormatter())
    else:
        ax.set_xscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, which="both", alpha=0.3)


def point(c, value=None):
    """(median, q1, q3, noisy) of a configuration's frames, or of value(configuration)."""
    if value is not None:
        v = value(c)
        return v, v, v, c.noisy
    q1, q3 = c.quartiles()
    return c.median, q1, q3, c.noisy


def mark_crossovers(ax, records, what):
    """Each resolved crossover as a line with its interval shaded; an unresolved one as its
    interval only, hatched."""
    for rec in records:
        if rec["value"] is None:
            continue
        if rec.get("lo") is not None:
            ax.axvspan(rec["lo"], rec["hi"], color="grey", alpha=0.15,
                       hatch=None if rec["resolved"] else "//")
        text = with_interval(rec["value"], rec["lo"], rec["hi"])
        label = f"{what}: {text}" + ("" if rec["resolved"] else " (not resolved)")
        ax.axvline(rec["value"], color="black", lw=0.8,
                   ls="-" if rec["resolved"] else ":", label=label)


def finish(ax, title):
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7)


def ledger_bars(fig, axes, by_renderer):
    """by_renderer: {name: [(n, {category: bytes}, triangles)]}: stacked bars per N, labelled
    with the ledger's bytes per triangle."""
    categories = sorted({k for rows in by_renderer.values() for _, cats, _ in rows for k in cats})
    palette = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for ax, name in zip(axes, sorted(by_renderer)):
        rows = sorted(by_renderer[name], key=lambda r: r[0])
        positions = range(len(rows))
        bottom = [0.0] * len(rows)
        for i, cat in enumerate(categories):
            mib = [cats.get(cat, 0.0) / (1024.0 * 1024.0) for _, cats, _ in rows]
            if any(mib):
                ax.bar(positions, mib, bottom=bottom, color=palette[i % len(palette)],
                       label=cat)
                bottom = [b + m for b, m in zip(bottom, mib)]
        for p, (_, cats, tris), top in zip(positions, rows, bottom):
            if tris:
                ax.text(p, top, f"{figure(sum(cats.values()) / tris, 2)} B/tri", ha="center",
                        va="bottom", fontsize=6)
        ax.set_xticks(list(positions))
        ax.set_xticklabels([figure(float(n), 2) for n, _, _ in rows], fontsize=7)
        ax.set_xlabel("triangles N")
        ax.set_ylabel("ledger peak MiB")
        ax.set_title(name, fontsize=9)
        ax.legend(fontsize=6)
