#!/usr/bin/python3
"""Scaling of `softgfx render --distribute tiles|depth|frames` under mpirun, K = 1 ... 5 ranks:
wall-clock time of the whole mpirun (medians of --runs interleaved runs: every K and mode in turn,
so that changes in the machine's load affect all alike), rank 0's render and composite times, and
for depth compositing the pixels and bytes each rank sends against the textbook binary-swap cost
A·(1 − 1/p) pixels per rank (p = the largest power of two ≤ K; a rank above p sends its whole
frame A in the fold), plus the geometry each rank prepares and its process's peak resident memory;
and per rank (medians over the runs) its preparation (build), render and compositing times, the
compositing's time in sends and receives (waiting for a slower partner, and the transfers) apart.
The machine's load average (os.getloadavg) before and after is printed with the tables, since
other work on the machine changes the times.  Prints Markdown tables (docs/distributed.md).

usage: bench/distribute/run.py [--runs 5] [--scene ../shared/scenes/stanford-bunny.json]
                               [--size 1024x768] [--ranks 1,2,3,4,5] [--modes tiles,depth,frames]
                               [--softgfx build/softgfx]"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_btl_vader_single_copy_mechanism="none")


def run(softgfx, scene, mode, k, w, h, out):
    args = ["mpirun", "--oversubscribe", "-n", str(k), softgfx, "render", scene, "--width", str(w),
            "--height", str(h), "--threads", "1", "--json", "--quiet"]
    if mode == "frames":
        args += ["--distribute", "frames", "--frames", "8", "--orbit", "360", "-o", os.path.join(out, "f_%d.png")]
    else:
        args += ["--distribute", mode, "-o", os.path.join(out, "d.png")]
    t0 = time.perf_counter()
    p = subprocess.run(args, env=ENV, capture_output=True, text=True, check=True)
    wall = (time.perf_counter() - t0) * 1000
    return wall, json.loads(p.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--scene", default=os.path.join(root, "..", "shared", "scenes", "stanford-bunny.json"))
    ap.add_argument("--size", default="1024x768")
    ap.add_argument("--ranks", default="1,2,3,4,5")
    ap.add_argument("--modes", default="tiles,depth,frames")
    ap.add_argument("--softgfx", default=os.path.join(root, "build", "softgfx"))
    a = ap.parse_args()
    w, h = (int(v) for v in a.size.split("x"))
    ranks = [int(v) for v in a.ranks.split(",")]
    modes = a.modes.split(",")
    load_before = os.getloadavg()
    walls = {(m, k): [] for m in modes for k in ranks}
    last = {}
    every = {(m, k): [] for m in modes for k in ranks}
    with tempfile.TemporaryDirectory() as out:
        for _ in range(a.runs):
            for m in modes:
                for k in ranks:
                    wall, j = run(a.softgfx, a.scene, m, k, w, h, out)
                    walls[(m, k)].append(wall)
                    last[(m, k)] = j
                    every[(m, k)].append(j)
    load_after = os.getloadavg()
    print(f"scene {os.path.basename(a.scene)}, {w}x{h}, --threads 1 per rank, medians of {a.runs} runs "
          f"(frames: 8 frames of a 360° orbit); {os.cpu_count()} CPUs, load average (1, 5, 15 min) "
          f"{' '.join(f'{v:.2f}' for v in load_before)} before, {' '.join(f'{v:.2f}' for v in load_after)} after\n")
    print("| mode | ranks | mpirun wall (ms) | speed-up | rank 0 render (ms) | composite (ms) |")
    print("|---|---|---|---|---|---|")
    for m in modes:
        base = statistics.median(walls[(m, ranks[0])])
        for k in ranks:
            med = statistics.median(walls[(m, k)])
            t = last[(m, k)]["time_ms"]
            print(f"| {m} | {k} | {med:.0f} | {base / med:.2f} | {t['render']:.1f} | {t.get('composite', 0):.1f} |")
    print("\nper rank, medians of the runs (ms; depth: composite, of which in sends and receives):\n")
    print("| mode | ranks | rank | build | render | composite | of which in send/receive |")
    print("|---|---|---|---|---|---|---|")
    for m in modes:
        for k in ranks:
            for r in range(k):
                def med(key):
                    v = [j["per_rank"][r]["time_ms"].get(key) for j in every[(m, k)]]
                    v = [x for x in v if x is not None]
                    return f"{statistics.median(v):.1f}" if v else "–"
                print(f"| {m} | {k} | {r} | {med('build')} | {med('render')} | {med('composite')} "
                      f"| {med('composite_wait')} |")
    if "depth" not in modes:
        return 0
    area = w * h
    print("\ndepth compositing, per rank (A = %d pixels):\n" % area)
    print("| ranks | rank | triangles | geometry (KiB) | peak RSS (MiB) | pixels sent (swap + fold) | textbook A·(1−1/p) "
          "| bytes sent (with the gather) |")
    print("|---|---|---|---|---|---|---|---|")
    for k in ranks:
        p = 1
        while p * 2 <= k:
            p *= 2
        for f in last[("depth", k)]["per_rank"]:
            textbook = area if f["rank"] >= p else area - area // p
            print(f"| {k} | {f['rank']} | {f['triangles']} | {f['geometry_bytes'] / 1024:.0f} "
                  f"| {f.get('peak_rss_bytes', 0) / 2**20:.1f} | {f['pixels_sent']} "
                  f"| {textbook} | {f['bytes_sent']} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
