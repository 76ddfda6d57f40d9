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
