#!/usr/bin/env python3
"""An independent glTF reader for `softgfx mesh info`: writes hand-made glTF files (.gltf with a
base64 buffer and the same as .glb), counts the triangles and vertex positions of each default
scene here with json + struct only (node trees walked from the scene's roots, each mesh once per
node that names it; TRIANGLES give n // 3 triangles, strips and fans n - 2, points and lines
none; indices read from the buffer to count the triangles that repeat a vertex), and checks
that `softgfx mesh info --json` reports the same numbers.

    gltf_reference_test.py SOFTGFX_BINARY
"""
import base64
import json
import os
import struct
import subprocess
import sys
import tempfile

FMT = {5121: "B", 5123: "H", 5125: "I", 5126: "f"}


class Doc:
    def __init__(self):
        self.j = {"asset": {"version": "2.0"}, "bufferViews": [], "accessors": []}
        self.bin = b""

    def view(self, data, stride=0):
        while len(self.bin) % 4:
            self.bin += b"\0"
        v = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if stride:
            v["byteStride"] = stride
        self.bin += data
        self.j["bufferViews"].append(v)
        return len(self.j["bufferViews"]) - 1

    def acc(self, fmt, values, ctype, type_, comps):
        data = struct.pack("<%d%s" % (len(values), fmt), *values)
        self.j["accessors"].append({"bufferView": self.view(data), "componentType": ctype,
                                    "count": len(values) // comps, "type": type_})
        return len(self.j["accessors"]) - 1

    def gltf(self):
        j = dict(self.j)
        j["buffers"] = [{"byteLength": len(self.bin),
                         "uri": "data:application/octet-stream;base64," + base64.b64encode(self.bin).decode()}]
        return json.dumps(j).encode()

    def glb(self):
        j = dict(self.j)
        j["buffers"] = [{"byteLength": len(self.bin)}]
        js = json.dumps(j).encode()
        js += b" " * (-len(js) % 4)
        bn = self.bin + b"\0" * (-len(self.bin) % 4)
        body = struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(bn), b"BIN\0") + bn
        return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


def load(raw):
    """(json, bin) of a .gltf (data: buffer) or .glb, parsed here."""
    if raw[:4] == b"glTF":
        _, _, length = struct.unpack_from("<4sII", raw, 0)
        jlen, _ = struct.unpack_from("<I4s", raw, 12)
        j = json.loads(raw[20:20 + jlen])
        off = 20 + jlen
        blen, _ = struct.unpack_from("<I4s", raw, off)
        return j, raw[off + 8:off + 8 + blen]
    j = json.loads(raw)
    uri = j["buffers"][0]["uri"]
    return j, base64.b64decode(uri.split(",", 1)[1])


def read_indices(j, data, a):
    acc = j["accessors"][a]
    bv = j["bufferViews"][acc["bufferView"]]
    fmt = FMT[acc["componentType"]]
    start = bv.get("byteOffset", 0) + acc.get("byteOffset", 0)
    return list(struct.unpack_from("<%d%s" % (acc["count"], fmt), data, start))


def reference_counts(raw):
    j, data = load(raw)
    triangles = positions = 0
    scene = j["scenes"][j.get("scene", 0)]
    stack = list(scene["nodes"])
    while stack:
        node = j["nodes"][stack.pop()]
        stack.extend(node.get("children", []))
        if "mesh" not in node:
            continue
        for p in j["meshes"][node["mesh"]]["primitives"]:
            mode = p.get("mode", 4)
            if mode not in (4, 5, 6):
                continue
            nv = j["accessors"][p["attributes"]["POSITION"]]["count"]
            seq = read_indices(j, data, p["indices"]) if "indices" in p else list(range(nv))
            n = len(seq)
            triangles += n // 3 if mode == 4 else max(0, n - 2)
            positions += nv
    return triangles, positions


def documents():
    """Hand-made files: name → Doc."""
    docs = {}
    # A tetrahedron (indexed, u16) drawn by a parent node and, nested, by its child; a third
    # node that no scene names; the default scene is the second one.
    d = Doc()
    pos = d.acc("f", [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1], 5126, "VEC3", 3)
    idx = d.acc("H", [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3], 5123, "SCALAR", 1)
    d.j["meshes"] = [{"primitives": [{"attributes": {"POSITION": pos}, "indices": idx}]}]
    d.j["nodes"] = [{"mesh": 0, "children": [1], "translation": [1, 0, 0]},
                    {"mesh": 0, "scale": [2, 2, 2]},
                    {"mesh": 0}]
    d.j["scenes"] = [{"nodes": [2]}, {"nodes": [0]}]
    d.j["scene"] = 1
    docs["tetra_instanced"] = d
    # Strips, fans, a non-indexed list, u8 and u32 indices and a POINTS primitive.
    d = Doc()
    pos = d.acc("f", [float(i % 3) for i in range(3 * 7)], 5126, "VEC3", 3)
    i8 = d.acc("B", [0, 1, 2, 3, 4, 5], 5121, "SCALAR", 1)
    i32 = d.acc("I", [6, 5, 4, 3, 2], 5125, "SCALAR", 1)
    d.j["meshes"] = [{"primitives": [
        {"attributes": {"POSITION": pos}, "mode": 5},
        {"attributes": {"POSITION": pos}, "mode": 6, "indices": i32},
        {"attributes": {"POSITION": pos}, "indices": i8},
        {"attributes": {"POSITION": pos}},
        {"attributes": {"POSITION": pos}, "mode": 0},
    ]}]
    d.j["nodes"] = [{"mesh": 0}]
    d.j["scenes"] = [{"nodes": [0]}]
    docs["modes"] = d
    return docs


def main():
    binary = sys.argv[1]
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        for name, d in documents().items():
            for ext, raw in ((".gltf", d.gltf()), (".glb", d.glb())):
                path = os.path.join(tmp, name + ext)
                with open(path, "wb") as f:
                    f.write(raw)
                want_triangles, want_positions = reference_counts(raw)
                out = subprocess.run([binary, "mesh", "info", path, "--json"], capture_output=True, text=True)
                if out.returncode != 0:
                    print("FAIL %s: exit %d: %s" % (name + ext, out.returncode, out.stderr.strip()))
                    failures += 1
                    continue
                got = json.loads(out.stdout)
                ok = got["triangles"] == want_triangles and got["positions"] == want_positions
                print("%s %s: triangles %d (reference %d), positions %d (reference %d)" % (
                    "ok  " if ok else "FAIL", name + ext, got["triangles"], want_triangles, got["positions"],
                    want_positions))
                failures += 0 if ok else 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
