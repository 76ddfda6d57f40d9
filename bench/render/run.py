#!/usr/bin/env python3
"""The raster renderer against Mesa's llvmpipe, side by side, measured in one run.

For each scene and thread count it alternates, round after round,
    softgfx render SCENE --method raster --shading gouraud --shadows off --threads T --repeat 10 --json
    compare_llvmpipe SCENE --threads T --repeat 10
and takes each program's median frame time (time_ms.render, file loading and scene preparation
excluded) per round, then the median over the rounds.  Shadows are off because llvmpipe's fixed
function pipeline has none (the images must match); the default (shadows on) is timed as well.
Then both render the scene once more with their depths, and the images are compared: pixels
covered by one only, colour differences (8-bit), relative depth differences.
Last, the whole process of each (start, file loading, scene preparation, one frame, the PNG
written, exit), wall clock, alternating round after round, with softgfx's own split
(time_ms.load / build / render) beside it.

With --baseline OTHER_SOFTGFX another softgfx binary (an earlier build) is timed in the same
rounds, shadows off, and the frame table gains its column: before and after on the same machine.

Usage: bench/render/run.py [--build build-bench] [--rounds 5] [--scenes stanford-bunny ogre] [--baseline BIN]
Build first: cmake --preset bench && cmake --build --preset bench
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run_json(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build-bench"))
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--repeat", type=int, default=10)
    ap.add_argument("--scenes", nargs="+", default=["stanford-bunny", "ogre"])
    ap.add_argument("--threads", nargs="+", type=int, default=[1, 2])
    ap.add_argument("--baseline", help="another softgfx binary, timed in the same rounds (shadows off)")
    a = ap.parse_args()
    softgfx = os.path.join(a.build, "softgfx")
    llvmpipe = os.path.join(a.build, "bench", "render", "compare_llvmpipe")
    for exe in (softgfx, llvmpipe):
        if not os.path.exists(exe):
            sys.exit(f"run.py: {exe} is missing (cmake --preset bench && cmake --build --preset bench)")
    scenes_dir = os.path.join(ROOT, "..", "shared", "scenes")
    tmp = tempfile.mkdtemp(prefix="raster-bench-")
    load_before = os.getloadavg()[0]

    rows, baseline_rows = [], []
    for scene in a.scenes:
        path = os.path.join(scenes_dir, scene + ".json")
        for t in a.threads:
            sg, sg_shadows, lp, before = [], [], [], []
            triangles = 0
            for _ in range(a.rounds):
                base = [softgfx, "render", path, "--method", "raster", "--shading", "gouraud", "--threads", str(t),
                        "--repeat", str(a.repeat), "--json", "-o", os.path.join(tmp, "sg.png")]
                r = run_json(base + ["--shadows", "off"])
                sg.append(r["time_ms"]["render"])
                triangles = r["triangles"]
                r = run_json([llvmpipe, path, "--threads", str(t), "--repeat", str(a.repeat)])
                lp.append(r["time_ms"]["render"])
                if a.baseline:
                    r = run_json([a.baseline] + base[1:] + ["--shadows", "off"])
                    before.append(r["time_ms"]["render"])
                r = run_json(base + ["--shadows", "on"])
                sg_shadows.append(r["time_ms"]["render"])
            rows.append((scene, triangles, t, statistics.median(sg), statistics.median(lp), statistics.median(sg_shadows)))
            if a.baseline:
                baseline_rows.append((scene, t, statistics.median(before), statistics.median(sg), statistics.median(lp)))

    print(f"machine: {os.cpu_count()} hardware threads, load average {load_before:.1f} before and "
          f"{os.getloadavg()[0]:.1f} after; medians of {a.rounds} rounds of {a.repeat} frames\n")
    print("| scene | triangles | threads | softgfx (ms) | llvmpipe (ms) | ratio | softgfx, shadows on (ms) |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for scene, tri, t, s, l, sh in rows:
        print(f"| {scene} | {tri} | {t} | {s:.1f} | {l:.1f} | {s / l:.2f} | {sh:.1f} |")
    print()
    if baseline_rows:
        print("| scene | threads | before (ms) | after (ms) | llvmpipe (ms) | before / llvmpipe | after / llvmpipe |")
        print("|---|---:|---:|---:|---:|---:|---:|")
        for scene, t, b, s, l in baseline_rows:
            print(f"| {scene} | {t} | {b:.1f} | {s:.1f} | {l:.1f} | {b / l:.2f} | {s / l:.2f} |")
        print()
    print("| scene | softgfx speed-up 1 → 2 threads | llvmpipe speed-up 1 → 2 threads |")
    print("|---|---:|---:|")
    for scene in a.scenes:
        r = {t: (s, l) for sc, _, t, s, l, _ in rows if sc == scene}
        if 1 in r and 2 in r:
            print(f"| {scene} | {r[1][0] / r[2][0]:.2f} | {r[1][1] / r[2][1]:.2f} |")
    print()

    # The images: coverage, colour and depth against llvmpipe's.
    print("| scene | pixels covered | covered by one only | colour diff > 1 (8-bit) | max colour diff | "
          "depth rel. diff median / p99 / max |")
    print("|---|---:|---:|---:|---:|---|")
    for scene in a.scenes:
        path = os.path.join(scenes_dir, scene + ".json")
        sp, sd = os.path.join(tmp, scene + "-softgfx.png"), os.path.join(tmp, scene + "-softgfx.pfm")
        lp_, ld = os.path.join(tmp, scene + "-llvmpipe.png"), os.path.join(tmp, scene + "-llvmpipe.pfm")
        run_json([softgfx, "render", path, "--method", "raster", "--shading", "gouraud", "--shadows", "off", "--json",
                  "-o", sp, "--depth-out", sd])
        run_json([llvmpipe, path, "--threads", "2", "--repeat", "1", "-o", lp_, "--depth-out", ld])
        d = run_json([llvmpipe, "diff", sp, sd, lp_, ld])
        print(f"| {scene} | {d['covered_b']} | {d['coverage_mismatch']} | {d['color_diff_gt1']} | {d['color_max_diff']} | "
              f"{d['depth_median_rel']:.1e} / {d['depth_p99_rel']:.1e} / {d['depth_max_rel']:.1e} |")

    # The whole process, one frame each, the PNG written: wall clock of the subprocess.
    print()
    print("| scene | threads | softgfx process (ms) | load / build / render (ms) | llvmpipe process (ms) | ratio |")
    print("|---|---:|---:|---|---:|---:|")
    for scene in a.scenes:
        path = os.path.join(scenes_dir, scene + ".json")
        for t in a.threads:
            sg, lp, split = [], [], []
            for _ in range(a.rounds):
                t0 = time.perf_counter()
                r = run_json([softgfx, "render", path, "--method", "raster", "--shading", "gouraud", "--shadows", "off",
                              "--threads", str(t), "--json", "-o", os.path.join(tmp, "whole-sg.png")])
                sg.append(1000 * (time.perf_counter() - t0))
                split.append(r["time_ms"])
                t0 = time.perf_counter()
                run_json([llvmpipe, path, "--threads", str(t), "--repeat", "1", "-o", os.path.join(tmp, "whole-lp.png")])
                lp.append(1000 * (time.perf_counter() - t0))
            med = {k: statistics.median(x[k] for x in split) for k in ("load", "build", "render")}
            print(f"| {scene} | {t} | {statistics.median(sg):.1f} | {med['load']:.1f} / {med['build']:.1f} / "
                  f"{med['render']:.1f} | {statistics.median(lp):.1f} | {statistics.median(sg) / statistics.median(lp):.2f} |")
    print(f"\nload average {os.getloadavg()[0]:.1f} at the end")
    print(f"\n(images in {tmp})")


if __name__ == "__main__":
    main()
