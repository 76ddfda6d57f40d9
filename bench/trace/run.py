#!/usr/bin/env python3
"""The ray tracer's benchmark table: softgfx's BVH against Embree 3 on identical primary rays.

For each scene it runs bench/trace's trace_vs_embree (build times and nearest-hit throughput of
both, measured in one process, frame by frame in turn, medians over --runs) and `softgfx render
--method raytrace --max-depth 0 --shadows off --repeat N --json` on 1 and 2 threads (the whole
renderer: rays, shading and the image), then prints a Markdown table.  The frame columns
come from trace_vs_embree too: RayTracer::render on 1 and 2 threads against Embree's rtcIntersect1
frame, and on 1 thread against the traversal alone of the same rays in the renderer's packets,
interleaved; softgfx's single rays and 8-ray packets (intersect8 on 4 x 2 pixel blocks) against
rtcIntersect1, the 4-wide BVH's traversal time over the binary one's, and shadow rays (one by one
and in packets of 8) against rtcOccluded1.  A
second table splits the frame: its rays made alone, the traversal, writing the image alone, and
shading as what is left; and the frame with shadows (the renderer's shadow rays towards the scene's
lights, in packets) against Embree's rtcIntersect1 frame plus rtcOccluded1 of one shadow ray per hit.
Besides the bunny and the ogre (most of whose rays miss the model, so most tiles are skipped),
two scenes that fill the view: the bunny seen from close by (SCENE@AZ,EL,ZOOM,PAN_X,PAN_Y: the
camera turned as `softgfx render --view-turn` turns it) and the built-in Cornell box.

    cmake --preset bench && cmake --build --preset bench && cmake --preset release && cmake --build --preset release
    bench/trace/run.py [--runs 5] [SCENE.json[@VIEW_TURN] ...]
        (default: the bunny, the ogre, the bunny close up and the Cornell box)
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
COMPARE = os.path.join(ROOT, "build-bench", "bench", "trace", "trace_vs_embree")
SOFTGFX = os.path.join(ROOT, "build", "softgfx")
DEFAULT_SCENES = ["../shared/scenes/stanford-bunny.json", "../shared/scenes/ogre.json",
                  "../shared/scenes/stanford-bunny.json@" + "0,0,0.2,0,-0.5", "cornell"]


def split_spec(spec):
    """SCENE[@VIEW_TURN] -> (scene, view turn or None, the row's name)."""
    scene, _, turn = spec.partition("@")
    name = os.path.splitext(os.path.basename(scene))[0]
    return scene, turn or None, name + (" (close up)" if turn else "")


def run_json(cmd):
    out = subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def cli_render(scene, turn, threads, runs):
    j = run_json([SOFTGFX, "render", scene, "--method", "raytrace", "--max-depth", "0", "--shadows", "off",
                  "--repeat", str(runs), "--threads", str(threads), "--quiet", "-o", "/tmp/softgfx_trace_bench.png",
                  "--json"] + (["--view-turn", turn] if turn else []))
    return j["time_ms"]["render"], j["bvh"]["build_ms"], j["width"] * j["height"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenes", nargs="*", default=DEFAULT_SCENES)
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    for exe in (COMPARE, SOFTGFX):
        if not os.path.exists(exe):
            sys.exit(f"{exe} is missing: build the bench and release presets first")

    rows = []
    for spec in args.scenes:
        scene, turn, name = split_spec(spec)
        c = run_json([COMPARE, scene, "--runs", str(args.runs), "--json"] + (["--view-turn", turn] if turn else []))
        cli = {t: cli_render(scene, turn, t, args.runs) for t in (1, 2)}
        rows.append((name, c, cli))

    print("| scene | triangles | BVH build softgfx / Embree (ms) | build ratio | nodes / depth "
          "| threads | softgfx single rays Mrays/s | softgfx 8-ray packets Mrays/s | Embree rtcIntersect1 Mrays/s "
          "| packets / Embree throughput | `RayTracer::render` frame (ms) | frame / Embree rtcIntersect1 throughput "
          "| `softgfx render` frame (ms) | Embree 8-wide / 16-wide packets, 1 thread (ms) | max rel. t error "
          "| frame / traversal (packets), 1 thread | 4-wide / binary BVH time "
          "| shadow rays single / packets / Embree rtcOccluded1 (ms) | shadow packets / Embree time |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, c, cli in rows:
        s, e = c["softgfx"], c["embree"]
        mrays = c["width"] * c["height"] / 1e3
        for t in (1, 2):
            ours, emb = s[f"mrays_{t}t"], e[f"mrays_{t}t"]
            pk = mrays / s[f"packets_frame_ms_{t}t"]
            fr = s[f"render_frame_ms_{t}t"]
            first = t == 1
            print(f"| {name if first else ''} | {c['triangles'] if first else ''} "
                  f"| {s['build_ms']:.1f} / {e['build_ms']:.1f} | {s['build_ms'] / e['build_ms']:.2f} "
                  f"| {s['nodes']} / {s['depth']} | {t} | {ours:.1f} | {pk:.1f} | {emb:.1f} | {pk / emb:.2f} "
                  f"| {fr:.1f} | {e[f'frame_ms_{t}t'] / fr:.2f} "
                  f"| {cli[t][0]:.1f} | {e['packet8_frame_ms']:.1f} / {e['packet16_frame_ms']:.1f} "
                  f"| {c['max_relative_t_error']:.2g} "
                  + (f"| {s['render_frame_ms_1t'] / s['render_traversal_ms_1t']:.2f} " if first else "| ")
                  + f"| {s[f'frame_ms_{t}t'] / s[f'binary_frame_ms_{t}t']:.2f} "
                  f"| {s[f'shadow_ms_{t}t']:.1f} / {s[f'shadow_packets_ms_{t}t']:.1f} / {e[f'occluded1_ms_{t}t']:.1f} "
                  f"| {s[f'shadow_packets_ms_{t}t'] / e[f'occluded1_ms_{t}t']:.2f} |")
    print()
    print("| scene | frame, 1 thread (ms) | rays | traversal (packets) | shading (the rest) | write | frame / traversal "
          "| traversal of the same rays one by one | hits shaded in batches |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, c, _ in rows:
        s = c["softgfx"]
        print(f"| {name} | {s['render_frame_ms_1t']:.1f} | {s['render_rays_ms_1t']:.1f} "
              f"| {s['render_traversal_ms_1t']:.1f} | {s['render_shading_ms_1t']:.1f} | {s['render_write_ms_1t']:.1f} "
              f"| {s['render_frame_ms_1t'] / s['render_traversal_ms_1t']:.2f} | {s['render_single_traversal_ms_1t']:.1f} "
              f"| {s['render_batched_hits']} of {c['hits']} |")
    print()
    print("| scene | frame with shadows, 1 thread (ms) | its shadow rays | frame without (ms) "
          "| Embree rtcIntersect1 + rtcOccluded1, 1 thread (ms) | shadow rays (Embree) | frame with shadows / Embree time |")
    print("|---|---|---|---|---|---|---|")
    for name, c, _ in rows:
        s, e = c["softgfx"], c["embree"]
        emb = e["frame_ms_1t"] + e["occluded1_ms_1t"]
        print(f"| {name} | {s['render_shadows_frame_ms_1t']:.1f} | {s['render_shadows_frame_shadow_rays']} "
              f"| {s['render_frame_ms_1t']:.1f} | {e['frame_ms_1t']:.1f} + {e['occluded1_ms_1t']:.1f} "
              f"| {c['shadow_rays']} | {s['render_shadows_frame_ms_1t'] / emb:.2f} |")
    print()
    for name, c, _ in rows:
        print(f"{name}: {c['hits']} of {c['width'] * c['height']} rays hit, "
              f"{c['hit_miss_disagreements']} hit/miss disagreements with Embree; "
              f"{c['t_differences_over_1e-5']} hit distances differ by more than 1e-5 relative, softgfx's "
              f"nearer the double-precision nearest hit in {c['softgfx_nearer_exact_hit']} of "
              f"{c['exact_hits_checked']} checked")


if __name__ == "__main__":
    main()
