#!/usr/bin/env python3
"""Scene preparation against the BVH build in thread CPU time and wall time, fresh processes.

Runs bench/scene/prepare_cpu (see prepare_cpu.cpp) for each scene, round after round, the binaries
alternating (their order reversed every other round, so that both see the same machine), and
prints the medians: the ray tracer's preparation (trace::scene_geometry), its BVH, and the
rasterizer's whole build, each against that BVH, and the minor page faults of each phase (where the
binary reports them).

Usage: bench/scene/prepare_cpu.py [--before OTHER_BUILD/bench/scene/prepare_cpu]
                                  [--after build-bench/bench/scene/prepare_cpu]
                                  [--scenes ../shared/scenes/stanford-bunny.json ...] [--rounds 11]
"""
import argparse
import os
import statistics
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENES = [os.path.join(ROOT, "..", "shared", "scenes", f"{s}.json") for s in ("stanford-bunny", "ogre")]


def numbers(cmd):
    return [float(x) for x in subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.split()]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--after", default=os.path.join(ROOT, "build-bench", "bench", "scene", "prepare_cpu"))
    ap.add_argument("--before")
    ap.add_argument("--scenes", nargs="+", default=SCENES)
    ap.add_argument("--rounds", type=int, default=11)
    a = ap.parse_args()
    binaries = [("before", a.before), ("after", a.after)] if a.before else [("after", a.after)]
    keys = ("prep_cpu", "bvh_cpu", "prep_wall", "bvh_wall", "prep_faults", "bvh_faults", "raster_cpu", "raster_wall",
            "raster_faults")
    rows = {(name, s): {k: [] for k in keys} for name, _ in binaries for s in a.scenes}
    load_before = os.getloadavg()[0]
    for r in range(a.rounds):
        for s in a.scenes:
            for name, exe in (binaries if r % 2 == 0 else binaries[::-1]):
                row = rows[(name, s)]
                for k, v in zip(keys[:6], numbers([exe, s, "rt"])):
                    row[k].append(v)
                for k, v in zip(keys[6:], numbers([exe, s, "raster"])):
                    row[k].append(v)
    print(f"machine: {os.cpu_count()} hardware threads, load average {load_before:.1f} before and "
          f"{os.getloadavg()[0]:.1f} after; medians of {a.rounds} rounds\n")
    print("| scene | binary | ray tracer preparation, CPU / wall (ms) | BVH, CPU / wall (ms) | / BVH, CPU / wall "
          "| raster build, CPU / wall (ms) | / BVH, CPU / wall | minor faults: preparation / BVH / raster build |")
    print("|---|---|---|---|---|---|---|---|")
    for s in a.scenes:
        for name, _ in binaries:
            m = {k: statistics.median(v) for k, v in rows[(name, s)].items() if v}
            faults = " / ".join(f"{m[k]:.0f}" if k in m else "–" for k in ("prep_faults", "bvh_faults", "raster_faults"))
            print(f"| {os.path.basename(s).removesuffix('.json')} | {name} | {m['prep_cpu']:.1f} / {m['prep_wall']:.1f} "
                  f"| {m['bvh_cpu']:.1f} / {m['bvh_wall']:.1f} "
                  f"| {m['prep_cpu'] / m['bvh_cpu']:.2f} / {m['prep_wall'] / m['bvh_wall']:.2f} "
                  f"| {m['raster_cpu']:.1f} / {m['raster_wall']:.1f} "
                  f"| {m['raster_cpu'] / m['bvh_cpu']:.2f} / {m['raster_wall'] / m['bvh_wall']:.2f} | {faults} |")


if __name__ == "__main__":
    main()
