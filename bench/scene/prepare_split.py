#!/usr/bin/env python3
"""Scene preparation against the BVH build, from `softgfx render --json`, round after round.

For each binary (the build's softgfx and, with --baseline, another one, alternating so both see the
same machine) and each round it runs
    softgfx render SCENE --method raytrace --max-depth 0 --shadows off --threads 1 --json
    softgfx render SCENE --method raster --shading gouraud --shadows off --threads 1 --json
and reports the medians of time_ms.build, the BVH's own build_ms, the ray tracer's preparation
(time_ms.build − bvh.build_ms: tessellation, vertex normals, the closed test and the tracer's copy
into its primitive arrays), the raster build (tessellation, normals, closed test, face normals)
and each against the BVH.

Usage: bench/scene/prepare_split.py [--softgfx build-bench/softgfx] [--baseline OTHER/softgfx]
                                    [--scene ../shared/scenes/stanford-bunny.json] [--rounds 7]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run_json(cmd):
    return json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--softgfx", default=os.path.join(ROOT, "build-bench", "softgfx"))
    ap.add_argument("--baseline")
    ap.add_argument("--scene", default=os.path.join(ROOT, "..", "shared", "scenes", "stanford-bunny.json"))
    ap.add_argument("--rounds", type=int, default=7)
    a = ap.parse_args()
    binaries = {"softgfx": a.softgfx}
    if a.baseline:
        binaries = {"baseline": a.baseline, "softgfx": a.softgfx}
    out = os.path.join(tempfile.mkdtemp(prefix="prepare-split-"), "out.png")
    load_before = os.getloadavg()[0]
    rows = {k: {"rt_build": [], "bvh": [], "rt_prep": [], "raster_build": []} for k in binaries}
    for _ in range(a.rounds):
        for name, exe in binaries.items():
            d = run_json([exe, "render", a.scene, "--method", "raytrace", "--max-depth", "0", "--shadows", "off",
                          "--threads", "1", "--json", "-o", out])
            r = rows[name]
            r["rt_build"].append(d["time_ms"]["build"])
            r["bvh"].append(d["bvh"]["build_ms"])
            r["rt_prep"].append(d["time_ms"]["build"] - d["bvh"]["build_ms"])
            d = run_json([exe, "render", a.scene, "--method", "raster", "--shading", "gouraud", "--shadows", "off",
                          "--threads", "1", "--json", "-o", out])
            r["raster_build"].append(d["time_ms"]["build"])
    print(f"machine: {os.cpu_count()} hardware threads, load average {load_before:.1f} before and "
          f"{os.getloadavg()[0]:.1f} after; medians of {a.rounds} rounds; {os.path.basename(a.scene)}\n")
    print("| binary | raytrace build (ms) | BVH (ms) | raytrace preparation (ms) | / BVH | raster build (ms) | / BVH |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, r in rows.items():
        m = {k: statistics.median(v) for k, v in r.items()}
        print(f"| {name} | {m['rt_build']:.1f} | {m['bvh']:.1f} | {m['rt_prep']:.1f} | {m['rt_prep'] / m['bvh']:.2f} | "
              f"{m['raster_build']:.1f} | {m['raster_build'] / m['bvh']:.2f} |")


if __name__ == "__main__":
    main()
