#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The Markdown tables of bench/coherence/coherence.sh, from its work folder.

    coherence_table.py WORK SCENE WxH SMALLxH ORDER[:BASELINE]...

WORK holds cg.ORDER.SIZE.REPEAT.out (cachegrind's files: --repeat 1 and 3 of each ORDER at
WxH, of each BASELINE at SMALLxH) and t.ORDER.ROUND.json (rvr render --stats of the timing
rounds). A frame's counts are (repeat 3 - repeat 1) / 2. Where an ORDER names a BASELINE, a
second table gives the work that grows with the pixels: ORDER's frame at WxH less BASELINE's
at the small size (the same renderer's per-frame setup), per sample of the difference."""
import glob
import json
import statistics
import sys

LABELS = {
    "packets": "raycast:embree, packets (mode=packet)",
    "single": "raycast:embree, single rays in tile order (mode=single)",
    "shuffled": "raycast:embree, single rays in shuffled order (mode=shuffled)",
    "tiled": "raster:tiled",
}


def cachegrind_totals(path):
    """Event name -> the program's total, and the simulated caches ('desc:' lines)."""
    events, totals, caches = None, None, []
    with open(path) as f:
        for line in f:
            if line.startswith("events:"):
                events = line.split()[1:]
            elif line.startswith("summary:"):
                totals = [int(v) for v in line.split()[1:]]
            elif line.startswith("desc:"):
                caches.append(line[len("desc:"):].strip())
    if events is None or totals is None:
        sys.exit(f"coherence: {path} has no events or summary line")
    return dict(zip(events, totals)), caches


def one_frame(work, order, size):
    """(repeat 3 - repeat 1) / 2 of every event: one frame, start-up and writing cancelled."""
    r1, caches = cachegrind_totals(f"{work}/cg.{order}.{size}.1.out")
    r3, _ = cachegrind_totals(f"{work}/cg.{order}.{size}.3.out")
    return {e: (r3[e] - r1[e]) / 2 for e in r1}, caches


def samples(size):
    w, h = size.split("x")
    return int(w) * int(h)


def measures(frame):
    return (frame["Ir"], frame["D1mr"] + frame["D1mw"], frame["DLmr"] + frame["DLmw"])


def median_seconds(work, order, phases):
    runs = []
    for path in sorted(glob.glob(f"{work}/t.{order}.*.json")):
        seconds = json.load(open(path))["seconds"]
        runs.append(sum(seconds.get(p, 0.0) for p in phases))
    return statistics.median(runs), len(runs)


def main():
    work, scene, size, small, *pairs = sys.argv[1:]
    orders = [p.split(":")[0] for p in pairs]
    big_n, small_n = samples(size), samples(small)
    rows_pixels, rows_frame, caches = [], [], []
    for pair in pairs:
        order, _, baseline = pair.partition(":")
        big, caches = one_frame(work, order, size)
        rows_frame.append([v / big_n for v in measures(big)])
        if baseline:
            little, _ = one_frame(work, baseline, small)
            grows = {e: big[e] - little[e] for e in big}
            rows_pixels.append([v / (big_n - small_n) for v in measures(grows)])
    render_time = [median_seconds(work, o, ["render", "shade"]) for o in orders]
    frame_time = [median_seconds(work, o, ["build", "render", "shade"]) for o in orders]
    rounds = render_time[0][1]

    def ratio(times, k):
        t, _ = times[k]
        return f"{t / times[0][0]:.2f} ({t * 1e3:.1f} ms)"

    def table(title, rows):
        print(f"{title}\n")
        print("| order | instructions / sample | D1 misses / sample | LL misses / sample "
              "| render time vs packets | frame time vs packets |")
        print("|---|---:|---:|---:|---:|---:|")
        for k, (order, (ir, d1, ll)) in enumerate(zip(orders, rows)):
            print(f"| {LABELS.get(order, order)} | {ir:,.0f} | {d1:.2f} | {ll:.3f} "
                  f"| {ratio(render_time, k)} | {ratio(frame_time, k)} |")
        print()

    print(f"`{scene}` at {size} ({big_n} samples), 1 thread.\n")
    table("Per sample, the whole frame as `rvr render` runs it (the BVH build or the triangle "
          "setup included):", rows_frame)
    if len(rows_pixels) == len(rows_frame):
        table(f"Per sample, the work that grows with the pixels (the {size} frame less the "
              f"{small} one):", rows_pixels)
    print(f"Counts: cachegrind, (--repeat 3 - --repeat 1) / 2. Times: the median of {rounds} "
          "rounds of --repeat 5 (each run's median), without valgrind, in one run; render: "
          "the render phase (trace and shade, or rasterize and shade), frame: build + render.")
    print("Simulated caches: " + "; ".join(caches) + ".")


if __name__ == "__main__":
    main()
