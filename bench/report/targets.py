# SPDX-License-Identifier: Apache-2.0
"""The targets against the peers, each with its ratio's 95% interval and a verdict that counts
the interval: met where its upper end is within the limit, not met where its lower end is over
it, and "not resolved at this noise" where the interval holds the limit.

- raster:tiled <= 0.45x llvmpipe_app (bench_llvmpipe's application draw, peers.sh), with the
  witness gl:llvmpipe beside it for reference;
- raycast:embree with robust traversal off <= 1.0x Embree's viewer_stream (which builds its
  scene with Embree's default flags), with robust mode's cost beside it;
- Phong over the store-only frame (raycast:embree over bench_raycast's embree_store, the bare
  intersect loop beside it): a figure, no target;
- raster streaming 1e8 triangles within the framebuffers + 32 MiB.
"""
from rounding import with_interval
from stats import make_rng, ratio_of_medians

MIB = 1024.0 * 1024.0
RAY, RASTER = "raycast:embree", "raster:tiled"
SIZE = (1920, 1080)
SCENES = [("bunny", lambda s: s.endswith("bunny.obj")),
          ("sphere 1M", lambda s: s == "gen:sphere?tris=1000000"),
          ("sphere 4M", lambda s: s == "gen:sphere?tris=4000000")]
PLANE = ("full-screen plane", lambda s: "plane" in s)


def robust_off(c):
    """Whether an entry ran raycast:embree's scene without RTC_SCENE_FLAG_ROBUST."""
    options = c.config.get("options") or {}
    return "robust=off" in c.name or "robust=off" in c.label or \
        str(options.get("robust", "")).lower() in ("off", "false", "0")


def _find(configurations, who, pred, want_robust_off=False):
    for c in configurations:
        cf = c.config
        if c.label.split(" ")[0] != who or cf.get("stream") or cf.get("spp", 1) != 1 or \
                (cf.get("width"), cf.get("height")) != SIZE or not pred(cf.get("scene", "")):
            continue
        if robust_off(c) == want_robust_off:
            return c
    return None


def _ratio(a, b, seed, salt):
    return ratio_of_medians(make_rng(seed, *salt), a.values, b.values)


def verdict(value, lo, hi, limit):
    """(verdict text, resolved)."""
    if lo is None:
        side = "met" if value <= limit else "not met"
        return f"{side} on one repetition each (no interval)", False
    if hi <= limit:
        return "met (the interval's upper end included)", True
    if lo > limit:
        return "not met", True
    return f"not resolved at this noise: the interval holds {limit:g}", False


def _record(target, scene, a, b, seed, limit=None, note=""):
    value, lo, hi = _ratio(a, b, seed, (target, scene))
    rec = {"target": target, "scene": scene, "value": value, "lo": lo, "hi": hi,
           "limit": limit, "figure": with_interval(value, lo, hi) + note,
           "noisy": a.noisy or b.noisy}
    if limit is None:
        rec["verdict"], rec["resolved"] = "a figure, no target", lo is not None
    else:
        rec["verdict"], rec["resolved"] = verdict(value, lo, hi, limit)
    return rec


def _missing(target, scene, who, limit=None):
    return {"target": target, "scene": scene, "value": None, "lo": None, "hi": None,
            "limit": limit, "figure": "no data", "verdict": f"{who} not in these results",
            "resolved": False, "noisy": False}


def records(configurations, seed):
    out = []
    pairs = [("llvmpipe_app", RASTER, 0.45, False), ("gl:llvmpipe", RASTER, None, False)]
    for peer, ours, limit, _ in pairs:
        target = (f"{ours} <= {limit}x {peer}" if limit else f"{ours} / {peer} (the witness)")
        for scene, pred in SCENES:
            a, b = _find(configurations, ours, pred), _find(configurations, peer, pred)
            out.append(_record(target, scene, a, b, seed, limit) if a and b else
                       _missing(target, scene, ours if not a else peer, limit))
    target = f"{RAY} robust=off <= 1.0x viewer_stream"
    for scene, pred in SCENES:
        off, peer = _find(configurations, RAY, pred, True), _find(configurations, "viewer_stream",
                                                                    pred)
        if not (off and peer):
            out.append(_missing(target, scene, f"{RAY} robust=off" if not off else
                                "viewer_stream", 1.0))
            continue
        rec = _record(target, scene, off, peer, seed, 1.0)
        on = _find(configurations, RAY, pred)
        if on:
            cost = _record("robust traversal's cost", scene, on, off, seed)
            rec["robust_cost"] = {k: cost[k] for k in ("value", "lo", "hi")}
            rec["figure"] += f" (robust on / off: {cost['figure']})"
        out.append(rec)
    target = "Phong / store-only (raycast:embree / embree_store)"
    for scene, pred in SCENES + [PLANE]:
        ours = _find(configurations, "embree_full", pred) or _find(configurations, RAY, pred)
        store, bare = _find(configurations, "embree_store", pred), \
            _find(configurations, "embree_bare", pred)
        if ours and store:
            note = ""
            if bare:
                note = f" (against the bare loop: {_record(target, scene + ' bare', ours, bare, seed)['figure']})"
            out.append(_record(target, scene, ours, store, seed, None, note))
        elif scene != PLANE[0]:
            out.append(_missing(target, scene, "embree_store (bench_raycast)"))
    out.append(_streaming(configurations))
    return out


def _streaming(configurations):
    target = "raster streaming 1e8 within framebuffers + 32 MiB"
    for c in configurations:
        cf = c.config
        if cf.get("stream") and c.entry.get("triangles", 0) >= 1e8 - 1e6 and \
                (cf.get("width"), cf.get("height")) == SIZE:
            over = max(r.entry.get("rss_above_baseline_bytes", 0) -
                       r.entry.get("ledger_framebuffers_peak_bytes", 0) for r in c.reps)
            return {"target": target, "scene": "sphere 1e8", "value": over / MIB, "lo": None,
                    "hi": None, "limit": 32.0,
                    "figure": f"{over / MIB:.1f} MiB over the framebuffers (the largest of "
                              f"{len(c.reps)} repetitions)",
                    "verdict": "met" if over <= 32 * MIB else "not met", "resolved": True,
                    "noisy": c.noisy}
    return _missing(target, "sphere 1e8", "a streamed 1e8 entry at 1920x1080")
