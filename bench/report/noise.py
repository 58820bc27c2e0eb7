# SPDX-License-Identifier: Apache-2.0
"""How quiet the machine was, for the report's header: the load average and the CPU time of
other processes that the bench recorded around each repetition ("noise"), and the repetitions
it flagged ("noisy", "noise_reason").

From each repetition's "noise" object the header reads every number whose key names a load
average ("load..."; a list counts its first, 1-minute, value) and the other processes' CPU time
over the repetition's wall time: "other_cpu_fraction" as it is, or "other_cpu_ms" /
"other_cpu_seconds" over the repetition's "wall_ms" / "wall_seconds" (or the child's
child_wall_ms) and the machine's CPUs.
"""
from stats import median


def _first(v):
    if isinstance(v, list):
        return v[0] if v and isinstance(v[0], (int, float)) else None
    return v if isinstance(v, (int, float)) and not isinstance(v, bool) else None


def other_cpu_fraction(noise, entry, cpus):
    if isinstance(noise.get("other_cpu_fraction"), (int, float)):
        return float(noise["other_cpu_fraction"])
    other = noise.get("other_cpu_ms")
    if other is None and isinstance(noise.get("other_cpu_seconds"), (int, float)):
        other = noise["other_cpu_seconds"] * 1e3
    wall = noise.get("wall_ms")
    if wall is None and isinstance(noise.get("wall_seconds"), (int, float)):
        wall = noise["wall_seconds"] * 1e3
    if wall is None:
        wall = entry.get("child_wall_ms")
    if not isinstance(other, (int, float)) or not wall or not cpus:
        return None
    return other / (wall * cpus)


def summary(results):
    """(one sentence for the header, its figures for report.json)."""
    ctx = results.context
    cpus = ctx.get("num_cpus") or 1
    loads, others, reps, flagged = [], [], 0, 0
    for c in results.configurations:
        for r in c.reps:
            reps += 1
            flagged += r.noisy
            loads += [x for k, v in r.noise.items() if k.startswith("load")
                      for x in [_first(v)] if x is not None]
            f = other_cpu_fraction(r.noise, r.entry, cpus)
            if f is not None:
                others.append(f)
    figures = {"repetitions": reps, "flagged": flagged, "cpus": cpus,
               "context_load_avg": ctx.get("load_avg")}
    parts = []
    if loads:
        figures["load_avg"] = {"min": min(loads), "median": median(loads), "max": max(loads)}
        parts.append(f"load average {min(loads):.1f} to {max(loads):.1f} (median "
                     f"{median(loads):.1f}) on {cpus} CPUs around the repetitions")
    elif isinstance(ctx.get("load_avg"), list) and ctx["load_avg"]:
        parts.append(f"load average {ctx['load_avg'][0]:.1f} on {cpus} CPUs when the run "
                     "began (no load recorded per repetition)")
    if others:
        figures["other_cpu_fraction"] = {"median": median(others), "max": max(others)}
        parts.append(f"other processes took a median {100 * median(others):.0f}% (at most "
                     f"{100 * max(others):.0f}%) of the CPUs' time during the repetitions")
    parts.append(f"{flagged} of {reps} repetitions flagged as noisy, marked (noisy) below"
                 if flagged else f"none of the {reps} repetitions flagged as noisy")
    return "How quiet the machine was: " + "; ".join(parts) + ".", figures
