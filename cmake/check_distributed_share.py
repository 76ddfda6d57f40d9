#!/usr/bin/python3
"""render --distribute depth with K processes, each reading only its share of the scene's mesh
files, against the one-process render, byte for byte (PNG and --depth-out), and each rank's
"triangles_loaded" (--json per_rank) about 1/K of the mesh files' triangles.
The meshes are written here: a hill of quads as OBJ (so shares cut polygons) and a torus of
triangles as binary little-endian PLY, in one scene with a floor, a sphere and two shadowing lights.

usage: check_distributed_share.py SOFTGFX MPIEXEC K WORKDIR"""
import json
import math
import os
import struct
import subprocess
import sys


def hill_obj(path, n):
    with open(path, "w") as f:
        for j in range(n + 1):
            for i in range(n + 1):
                x, z = 2.0 * i / n - 1, 2.0 * j / n - 1
                f.write("v %.6f %.6f %.6f\n" % (x, 0.5 * math.exp(-3 * (x * x + z * z)), z))
        for j in range(n):
            for i in range(n):
                a = j * (n + 1) + i + 1
                f.write("f %d %d %d %d\n" % (a, a + n + 1, a + n + 2, a + 1))
    return n * n * 2


def torus_ply(path, segments, rings):
    with open(path, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
                 "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
                 % (segments * rings, 2 * segments * rings)).encode())
        for j in range(rings):
            v = 2 * math.pi * j / rings
            for i in range(segments):
                u = 2 * math.pi * i / segments
                r = 2 + 0.7 * math.cos(v)
                f.write(struct.pack("<fff", r * math.cos(u), 0.7 * math.sin(v), -r * math.sin(u)))
        for j in range(rings):
            for i in range(segments):
                a = j * segments + i
                b = j * segments + (i + 1) % segments
                c = ((j + 1) % rings) * segments + (i + 1) % segments
                d = ((j + 1) % rings) * segments + i
                f.write(struct.pack("<BiiiBiii", 3, a, b, c, 3, a, c, d))
    return 2 * segments * rings


SCENE = {
    "camera": {"eye": [0.5, 2.4, 3.6], "target": [0, 0.2, 0], "fov_y": 45},
    "image": {"width": 96, "height": 72, "background": [0.1, 0.1, 0.2]},
    "ambient": [0.15, 0.15, 0.15],
    "lights": [{"type": "point", "position": [1.5, 3, 1.5], "color": [0.8, 0.8, 0.8]},
               {"type": "directional", "direction": [-1, -2, -0.5], "color": [0.5, 0.5, 0.5]}],
    "materials": {"clay": {"color": [0.8, 0.6, 0.4], "ks": 0.4, "shininess": 20},
                  "grey": {"color": [0.7, 0.7, 0.7]}, "teal": {"color": [0.2, 0.7, 0.7], "ks": 0.3}},
    "objects": [
        {"type": "quad", "corner": [-2, -0.01, 2], "edge1": [4, 0, 0], "edge2": [0, 0, -4], "material": "grey"},
        {"type": "mesh", "file": "hill.obj", "material": "clay"},
        {"type": "mesh", "file": "torus.ply", "crease_angle": 30, "material": "teal",
         "transform": "translate(0.3, 0.35, 0.2) scale(0.3, 0.3, 0.3)"},
        {"type": "sphere", "center": [-0.7, 0.7, 0.6], "radius": 0.25, "tessellation": 12, "material": "teal"}]}


def main():
    softgfx, mpiexec, k, work = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
    os.makedirs(work, exist_ok=True)
    os.chdir(work)
    mesh_triangles = hill_obj("hill.obj", 24) + torus_ply("torus.ply", 36, 18)
    with open("scene.json", "w") as f:
        json.dump(SCENE, f)
    for name in ("ref.png", "ref.pfm", "dist.png", "dist.pfm"):
        if os.path.exists(name):
            os.remove(name)
    subprocess.run([softgfx, "render", "scene.json", "-o", "ref.png", "--depth-out", "ref.pfm", "--quiet"],
                   check=True, stdout=subprocess.DEVNULL)
    out = subprocess.run([mpiexec, "--oversubscribe", "--timeout", "50", "-n", str(k), softgfx, "render", "scene.json",
                          "--distribute", "depth", "-o", "dist.png", "--depth-out", "dist.pfm", "--json", "--quiet"],
                         check=True, capture_output=True, text=True).stdout
    for ext in (".png", ".pfm"):
        with open("ref" + ext, "rb") as a, open("dist" + ext, "rb") as b:
            if a.read() != b.read():
                sys.exit("ref%s and dist%s differ (%d ranks)" % (ext, ext, k))
    summary = json.loads(out)
    ranks, scene_triangles = summary["per_rank"], summary["triangles"]
    loaded = [r["triangles_loaded"] for r in ranks]
    # Each rank holds its share's faces: about T/K of the mesh files' T triangles (a quad cut by a
    # share boundary is held by both ranks, and the floor and sphere take part of some shares).
    if len(loaded) != k or sum(loaded) < mesh_triangles or sum(loaded) > mesh_triangles + 2 * k:
        sys.exit("triangles_loaded %s do not add up to the meshes' %d" % (loaded, mesh_triangles))
    if max(loaded) > -(-scene_triangles // k) + 1:
        sys.exit("a rank loaded more than its share: %s of %d" % (loaded, mesh_triangles))
    print("%d ranks: .png and .pfm identical, triangles loaded %s of %d" % (k, loaded, mesh_triangles))


main()
