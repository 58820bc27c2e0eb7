# SPDX-License-Identifier: Apache-2.0
"""Peak memory: the ledger's categories (what the renderers booked) beside the resident set the
kernel measured above the child's baseline, and why the two differ where they do."""
from rounding import figure

MIB = 1024.0 * 1024.0
SMALL_LEDGER = 32 * MIB


def ledger_categories(c):
    """{category: peak bytes} of a configuration's ledger, its total aside."""
    out = {}
    for key, v in c.entry.items():
        if key.startswith("ledger_") and key.endswith("_peak_bytes") and key != \
                "ledger_total_peak_bytes" and isinstance(v, (int, float)) and v > 0:
            out[key[len("ledger_"):-len("_peak_bytes")]] = float(v)
    return out


def explain_gap(ledger, ratio):
    """Why the RSS above baseline differs from the ledger's peak by more than 10%. Below the
    ledger comes first: a small frame's libraries only ever add to the resident set."""
    if ratio is None:
        return ""
    if 0.9 <= ratio <= 1.1:
        return "within 10%"
    if ratio < 0.9:
        return "below the ledger: booked memory never touched (reserved, not resident)"
    if ledger < SMALL_LEDGER:
        return "small frame: libraries, thread stacks and allocator arenas dominate"
    return "above the ledger: unbooked allocations (allocator slack, library buffers)"


def fmt_mib(b):
    return "-" if b is None or b < 0 else f"{b / MIB:.1f}"


def rows(configurations):
    out = []
    for c in sorted(configurations, key=lambda c: (c.config["group"], c.label,
                                                   c.entry.get("triangles", 0),
                                                   c.entry.get("pixels", 0),
                                                   c.entry.get("spp", 1))):
        ledger = c.counter("ledger_total_peak_bytes")
        rss = c.counter("rss_above_baseline_bytes")
        ratio = rss / ledger if ledger and rss and ledger > 0 and rss > 0 else None
        tris = c.entry.get("triangles", 0)
        per_tri = figure(ledger / tris) if ledger and tris else "-"
        out.append((c.name, fmt_mib(ledger), fmt_mib(rss), "-" if ratio is None else
                    f"{ratio:.2f}", per_tri, explain_gap(ledger or 0, ratio)))
    return out


HEADER = ("configuration", "ledger peak MiB", "RSS above baseline MiB", "RSS/ledger",
          "ledger bytes per triangle", "gap")
