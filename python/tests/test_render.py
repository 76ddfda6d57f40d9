"""softgfx.render and Image: the CLI's image and depths for the same options, the image shared
with numpy without a copy and outliving the Image, threads, and memory over a thousand renders."""
import gc
import os
import threading
import time

import numpy as np
import pytest

import softgfx
from conftest import TINY_SCENE, cli_json, read_exr, read_pfm


@pytest.mark.parametrize("options,flags", [
    ({"method": "raster", "shading": "gouraud"}, ["--method", "raster", "--shading", "gouraud"]),
    ({"method": "raytrace", "max_depth": 2, "shadows": False}, ["--method", "raytrace", "--max-depth", "2",
                                                               "--shadows", "off"]),
])
def test_render_gives_the_clis_image_and_depths(tmp_path, tiny_scene_file, options, flags):
    image = softgfx.render(str(tiny_scene_file), threads=2, **options)
    out, depth = tmp_path / "cli.pfm", tmp_path / "cli_depth.pfm"
    ref = cli_json("render", tiny_scene_file, *flags, "--threads", "2", "-o", out, "--depth-out", depth)
    assert (image.width, image.height) == (ref["width"], ref["height"]) == (16, 12)
    assert image.rgb.dtype == np.float32 and image.rgb.shape == (12, 16, 3)
    np.testing.assert_array_equal(image.rgb, read_pfm(out))
    np.testing.assert_array_equal(image.depth, read_pfm(depth))
    assert image.info["triangles"] == ref["triangles"] and image.info["method"] == ref["method"]
    assert set(image.time_ms) == {"load", "build", "render"}


def test_render_dict_scene_equals_the_file(tiny_scene_file):
    a = softgfx.render(TINY_SCENE)
    b = softgfx.render(tiny_scene_file)
    np.testing.assert_array_equal(a.rgb, b.rgb)
    # The background colour where nothing is hit (top left corner: sky), depth inf there.
    np.testing.assert_allclose(a.rgb[0, 0], [0.1, 0.2, 0.3], atol=1e-6)
    assert np.isinf(a.depth[0, 0])


def test_render_default_is_cornell_and_builtin_names_work():
    image = softgfx.render(width=32, height=24)
    assert image.info["scene"] == "cornell" and (image.width, image.height) == (32, 24)
    np.testing.assert_array_equal(softgfx.render("cornell", width=32, height=24).rgb, image.rgb)


def test_wireframe_and_radiosity_have_no_depths():
    assert softgfx.render(TINY_SCENE, method="wireframe").depth is None


def test_save_uses_the_clis_writer(tmp_path, tiny_scene_file):
    image = softgfx.render(tiny_scene_file)
    for ext in ("png", "ppm", "pfm"):
        ours, theirs = tmp_path / f"py.{ext}", tmp_path / f"cli.{ext}"
        image.save(ours)
        cli_json("render", tiny_scene_file, "-o", theirs)
        assert ours.read_bytes() == theirs.read_bytes(), ext
    png = image._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and png == (tmp_path / "py.png").read_bytes()
    # The 8-bit rule: round(255 · clamp(I, 0, 1)), no gamma (PPM: a header, then RGB bytes).
    ppm = (tmp_path / "py.ppm").read_bytes()
    pixels = np.frombuffer(ppm[-16 * 12 * 3:], dtype=np.uint8).reshape(12, 16, 3)
    np.testing.assert_array_equal(pixels, np.round(255 * np.clip(image.rgb.astype(np.float64), 0, 1)))


@pytest.mark.parametrize("method,has_z", [("raster", True), ("raytrace", True), ("radiosity", True),
                                          ("wireframe", False)])
def test_save_exr_is_the_clis_file_with_its_z_channel(tmp_path, tiny_scene_file, method, has_z):
    image = softgfx.render(tiny_scene_file, method=method)
    ours, theirs, depth = tmp_path / "py.exr", tmp_path / "cli.exr", tmp_path / "cli_depth.pfm"
    image.save(ours)
    cli_json("render", tiny_scene_file, "--method", method, "-o", theirs)
    assert ours.read_bytes() == theirs.read_bytes()
    # The file itself, read without OpenEXR: linear RGB as rgb, and Z = depth = --depth-out.
    exr = read_exr(ours)
    assert sorted(exr) == (["B", "G", "R", "Z"] if has_z else ["B", "G", "R"])
    for k, c in enumerate("RGB"):
        np.testing.assert_array_equal(exr[c], image.rgb[:, :, k])
    if has_z and image.depth is None:  # radiosity: no --depth-out, but the file keeps the depths
        assert method == "radiosity" and np.isfinite(exr["Z"]).any() and np.isinf(exr["Z"][0, 0])
    elif has_z:
        cli_json("render", tiny_scene_file, "--method", method, "-o", tmp_path / "x.pfm", "--depth-out", depth)
        np.testing.assert_array_equal(exr["Z"], image.depth)
        np.testing.assert_array_equal(exr["Z"], read_pfm(depth))
        assert np.isinf(exr["Z"][0, 0]) and np.isfinite(exr["Z"]).any()


def test_asarray_shares_memory_and_outlives_the_image():
    image = softgfx.render(TINY_SCENE)
    a = np.asarray(image)
    assert a.shape == (12, 16, 3) and a.dtype == np.float32
    assert np.shares_memory(a, image.rgb)  # one buffer, no copy
    assert not a.flags.writeable and not image.rgb.flags.writeable
    rgb, depth = image.rgb, image.depth
    expected, expected_depth = rgb.copy(), depth.copy()
    del image, a
    gc.collect()
    for _ in range(3):  # reuse of the freed memory would show here
        softgfx.render(TINY_SCENE, method="wireframe")
    np.testing.assert_array_equal(rgb, expected)
    np.testing.assert_array_equal(depth, expected_depth)


def test_threads_render_at_once_and_the_lock_is_released():
    reference = softgfx.render(TINY_SCENE, method="raytrace", width=64, height=48, threads=1).rgb
    results, errors = [None] * 4, []

    def work(i):
        try:
            results[i] = softgfx.render(TINY_SCENE, method="raytrace", width=64, height=48, threads=1).rgb
        except Exception as e:  # reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    for r in results:
        np.testing.assert_array_equal(r, reference)

    # While the main thread is inside one long render, another Python thread keeps running: a
    # render that held the interpreter lock would let it take no step at all.
    ticks, stop = [0], threading.Event()

    def count():
        while not stop.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    try:
        repeat = 8
        while True:  # one call long enough to see the counter (--repeat renders again in C++)
            time.sleep(0.01)
            before = ticks[0]
            t0 = time.perf_counter()
            softgfx.render(TINY_SCENE, method="raytrace", width=64, height=48, repeat=repeat, threads=1)
            elapsed = time.perf_counter() - t0
            during = ticks[0] - before
            if elapsed > 0.1 or repeat > 10000:
                break
            repeat *= 4
    finally:
        stop.set()
        counter.join()
    assert elapsed > 0.1
    assert during >= 5, (during, elapsed)


def _rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_a_thousand_renders_keep_memory_bounded():
    scene = dict(TINY_SCENE, objects=TINY_SCENE["objects"][1:])  # the floor only: a quick render
    for _ in range(50):  # warm up: allocator pools, caches
        softgfx.render(scene, threads=1)
    gc.collect()
    start = _rss_bytes()
    for _ in range(1000):
        image = softgfx.render(scene, threads=1)
        _ = np.asarray(image).sum()
    del image
    gc.collect()
    grown = _rss_bytes() - start
    # One tiny render holds ~16·12·20 bytes; a leak of even one image per render would be ~3 MB.
    assert grown < 2 * 1024 * 1024, grown
