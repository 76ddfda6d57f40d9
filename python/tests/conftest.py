"""Shared helpers: the built CLI (SOFTGFX_BINARY, set by ctest) as the reference answer."""
import json
import os
import subprocess

import numpy as np
import pytest

BINARY = os.environ.get("SOFTGFX_BINARY", os.path.join(os.path.dirname(__file__), "..", "..", "build", "softgfx"))

# A small scene: one sphere on a quad, a point light; small enough for a thousand renders.
TINY_SCENE = {
    "camera": {"eye": [0, 1, 4], "target": [0, 0.5, 0], "fov_y": 45},
    "image": {"width": 16, "height": 12, "background": [0.1, 0.2, 0.3]},
    "ambient": [0.1, 0.1, 0.1],
    "lights": [{"type": "point", "position": [2, 4, 3]}],
    "materials": {"red": {"color": [0.8, 0.2, 0.2], "ks": 0.5}},
    "objects": [
        {"type": "sphere", "center": [0, 0.5, 0], "radius": 0.5, "material": "red"},
        {"type": "quad", "corner": [-2, 0, -2], "edge1": [4, 0, 0], "edge2": [0, 0, 4], "material": "red"},
    ],
}


def cli_run(*args):
    """(exit status, stdout, stderr) of the built `softgfx ARGS`."""
    p = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, timeout=60)
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    status, out, err = cli_run(*args, "--json")
    assert status == 0, err
    return json.loads(out)


def cli_error(*args):
    """The CLI's error message (without "softgfx: error: ") and exit status."""
    status, out, err = cli_run(*args)
    assert status != 0 and out == ""
    line = [l for l in err.splitlines() if l.startswith("softgfx: error: ")][-1]
    return line[len("softgfx: error: "):], status


def read_pfm(path):
    """A PFM file as a float32 array (H, W, 3) or (H, W), row 0 at the top (the file is bottom-up)."""
    with open(path, "rb") as f:
        kind = f.readline().strip()
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        data = np.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4")
    channels = 3 if kind == b"PF" else 1
    a = data.reshape(h, w, channels)[::-1]
    return a if channels == 3 else a[:, :, 0]


@pytest.fixture
def tiny_scene_file(tmp_path):
    path = tmp_path / "tiny.json"
    path.write_text(json.dumps(TINY_SCENE))
    return path


def read_exr(path):
    """The channels of a scanline OpenEXR file of 32-bit floats, uncompressed or ZIP(S), as
    {name: float32 (H, W)}: the file format's own layout (openexr.com, "OpenEXR File Layout"),
    read without the OpenEXR library the tool writes it with."""
    import struct
    import zlib
    data = open(path, "rb").read()
    assert data[:4] == b"\x76\x2f\x31\x01", "not an OpenEXR file"
    pos, header = 8, {}
    while data[pos] != 0:
        end = data.index(b"\0", pos)
        name = data[pos:end].decode()
        end2 = data.index(b"\0", end + 1)
        size = struct.unpack_from("<i", data, end2 + 1)[0]
        header[name] = data[end2 + 5:end2 + 5 + size]
        pos = end2 + 5 + size
    pos += 1
    channels, p, chlist = [], 0, header["channels"]
    while chlist[p] != 0:
        end = chlist.index(b"\0", p)
        pixel_type = struct.unpack_from("<i", chlist, end + 1)[0]
        assert pixel_type == 2, "only FLOAT channels"
        channels.append(chlist[p:end].decode())
        p = end + 1 + 16
    compression = header["compression"][0]
    lines = {0: 1, 2: 1, 3: 16}[compression]  # none, ZIPS, ZIP
    xmin, ymin, xmax, ymax = struct.unpack("<4i", header["dataWindow"])
    w, h = xmax - xmin + 1, ymax - ymin + 1
    chunks = (h + lines - 1) // lines
    offsets = struct.unpack_from(f"<{chunks}Q", data, pos)
    out = {c: np.zeros((h, w), dtype=np.float32) for c in channels}
    for offset in offsets:
        y, size = struct.unpack_from("<ii", data, offset)
        block = data[offset + 8:offset + 8 + size]
        n = min(lines, ymax + 1 - y)
        raw_size = n * w * 4 * len(channels)
        if compression != 0 and size < raw_size:
            t = np.frombuffer(zlib.decompress(block), dtype=np.uint8).astype(np.int64)
            t = (np.cumsum(t - 128 * (np.arange(len(t)) > 0)) % 256).astype(np.uint8)  # undo the predictor
            half = (len(t) + 1) // 2
            raw = np.empty_like(t)
            raw[0::2], raw[1::2] = t[:half], t[half:]  # undo the byte split
            block = raw.tobytes()
        rows = np.frombuffer(block, dtype="<f4").reshape(n, len(channels), w)
        for k, c in enumerate(channels):
            out[c][y - ymin:y - ymin + n] = rows[:, k]
    return out
