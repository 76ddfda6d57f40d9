#!/usr/bin/python3
"""Peak resident memory of reading one rank's share of a large mesh file, K = 1 ... 5 ranks:
`softgfx mesh share FILE --rank R --ranks K --json` for every rank (the streaming reader,
geometry/mesh_share.h) and the same share cut from the file read whole (`--whole`), each in a
process of its own, against a process that reads a one-triangle file (what every process costs).
The mesh is generated here into a temporary folder and removed afterwards: a torus of
--segments × --segments/2 ... quads cut into triangles (2·S·R triangles, S·R positions), written
as OBJ `v` and `f` lines or (--format ply) as binary little-endian PLY (float x y z, faces as a
uchar count and int indices).  Prints a Markdown table (docs/distributed.md).
With --render, the whole render instead: `mpirun --oversubscribe -n K softgfx render SCENE
--distribute depth --json` of a scene of the torus under one light, each rank's peak resident
memory from its per_rank figures, the torus with a scene material (each rank reads its share) and
without one (the material-less path reads the file whole on every rank, for its MTL materials).

usage: bench/distribute/share_memory.py [--segments 1600] [--rings 400] [--ranks 1,2,3,4,5]
                                        [--format obj|ply] [--softgfx build/softgfx]
                                        [--render] [--mpiexec mpiexec]"""
import argparse
import json
import math
import os
import struct
import subprocess
import tempfile


def torus_obj(path, segments, rings):
    with open(path, "w") as f:
        for j in range(rings):
            v = 2 * math.pi * j / rings
            for i in range(segments):
                u = 2 * math.pi * i / segments
                r = 2 + 0.5 * math.cos(v)
                f.write("v %.6f %.6f %.6f\n" % (r * math.cos(u), 0.5 * math.sin(v), -r * math.sin(u)))
        for j in range(rings):
            for i in range(segments):
                a = j * segments + i + 1
                b = j * segments + (i + 1) % segments + 1
                c = ((j + 1) % rings) * segments + (i + 1) % segments + 1
                d = ((j + 1) % rings) * segments + i + 1
                f.write("f %d %d %d\nf %d %d %d\n" % (a, b, c, a, c, d))


def torus_ply(path, segments, rings):
    with open(path, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
                 "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
                 % (segments * rings, 2 * segments * rings)).encode())
        for j in range(rings):
            v = 2 * math.pi * j / rings
            row = []
            for i in range(segments):
                u = 2 * math.pi * i / segments
                r = 2 + 0.5 * math.cos(v)
                row.append(struct.pack("<fff", r * math.cos(u), 0.5 * math.sin(v), -r * math.sin(u)))
            f.write(b"".join(row))
        for j in range(rings):
            row = []
            for i in range(segments):
                a = j * segments + i
                b = j * segments + (i + 1) % segments
                c = ((j + 1) % rings) * segments + (i + 1) % segments
                d = ((j + 1) % rings) * segments + i
                row.append(struct.pack("<BiiiBiii", 3, a, b, c, 3, a, c, d))
            f.write(b"".join(row))


def share(softgfx, path, r, k, whole):
    args = [softgfx, "mesh", "share", path, "--rank", str(r), "--ranks", str(k), "--json"]
    if whole:
        args.append("--whole")
    return json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)


def render_scene(d, mesh, material):
    scene = {"camera": {"eye": [0, 4, 6], "target": [0, 0, 0]}, "image": {"width": 320, "height": 240},
             "lights": [{"type": "directional", "direction": [-1, -2, -1]}],
             "materials": {"clay": {"color": [0.8, 0.6, 0.4]}},
             "objects": [dict({"type": "mesh", "file": mesh}, **({"material": "clay"} if material else {}))]}
    path = os.path.join(d, "scene-%s.json" % ("material" if material else "plain"))
    with open(path, "w") as f:
        json.dump(scene, f)
    return path


def render(a, scene, k, out):
    args = [a.mpiexec, "--oversubscribe", "-n", str(k), a.softgfx, "render", scene, "--distribute", "depth",
            "-o", out, "--json", "--quiet"]
    return json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)["per_rank"]


def render_table(a, d, path, mib):
    shared = render_scene(d, os.path.basename(path), True)
    whole = render_scene(d, os.path.basename(path), False)
    print("| ranks K | triangles loaded per rank | share read: peak RSS per rank (MiB) | file read whole: peak RSS per rank (MiB) |")
    print("|---|---|---|---|")
    for k in [int(x) for x in a.ranks.split(",")]:
        s = render(a, shared, k, os.path.join(d, "share.png"))
        w = render(a, whole, k, os.path.join(d, "whole.png"))
        def span(js, key, scale=1.0, fmt="%.1f"):
            v = [j[key] / scale for j in js]
            return (fmt % min(v)) + ("" if min(v) == max(v) else (" – " + fmt % max(v)))
        print("| %d | %s | %s | %s |" % (k, span(s, "triangles_loaded", 1.0, "%d"), span(s, "peak_rss_bytes", mib),
                                         span(w, "peak_rss_bytes", mib)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--segments", type=int, default=1600)
    ap.add_argument("--rings", type=int, default=400)
    ap.add_argument("--ranks", default="1,2,3,4,5")
    ap.add_argument("--format", choices=["obj", "ply"], default="obj")
    ap.add_argument("--softgfx", default="build/softgfx")
    ap.add_argument("--render", action="store_true")
    ap.add_argument("--mpiexec", default="mpiexec")
    a = ap.parse_args()
    mib = 1024.0 * 1024.0
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "torus." + a.format)
        (torus_obj if a.format == "obj" else torus_ply)(path, a.segments, a.rings)
        if a.render:
            print("torus: %d triangles, %.1f MiB of %s" % (2 * a.segments * a.rings, os.path.getsize(path) / mib,
                                                          a.format.upper()))
            print()
            render_table(a, d, path, mib)
            return
        tiny = os.path.join(d, "tiny.obj")
        with open(tiny, "w") as f:
            f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
        base = share(a.softgfx, tiny, 0, 1, False)["peak_rss_bytes"] / mib
        size = os.path.getsize(path) / mib
        first = share(a.softgfx, path, 0, 1, False)
        print("torus: %d triangles, %d positions, %.1f MiB of file; a process reading a one-triangle "
              "file: %.1f MiB" % (first["file_triangles"], first["file_positions"], size, base))
        print("(%s)" % a.format.upper())
        print()
        print("| ranks K | streamed: peak RSS per rank (MiB) | positions kept per rank | read whole: peak RSS per rank (MiB) |")
        print("|---|---|---|---|")
        for k in [int(x) for x in a.ranks.split(",")]:
            streamed = [share(a.softgfx, path, r, k, False) for r in range(k)]
            whole = [share(a.softgfx, path, r, k, True) for r in range(k)]
            def span(js, key, scale=1.0, fmt="%.1f"):
                v = [j[key] / scale for j in js]
                return (fmt % min(v)) + ("" if min(v) == max(v) else (" – " + fmt % max(v)))
            print("| %d | %s | %s | %s |" % (k, span(streamed, "peak_rss_bytes", mib), span(streamed, "positions", 1.0, "%d"),
                                             span(whole, "peak_rss_bytes", mib)))


if __name__ == "__main__":
    main()
