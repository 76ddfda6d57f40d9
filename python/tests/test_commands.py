"""Every function of softgfx against the CLI's --json answer for the same input, and against
values derived by hand from the formulas."""
import math

import numpy as np
import pytest

import softgfx
from conftest import cli_json


def test_transform_matches_cli_and_the_rotation_formula():
    m = softgfx.transform("rotate(90)")
    assert m.dtype == np.float64 and m.shape == (3, 3)
    np.testing.assert_array_equal(m, np.array(cli_json("transform", "rotate(90)")["matrix"]))
    # R(90°) maps +x to +y (counterclockwise): columns (0,1,0), (-1,0,0).
    np.testing.assert_allclose(m, [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=1e-15)


def test_transform_3d_product_order():
    e = "translate(1,2,3) scale(2,2,2)"
    m = softgfx.transform(e)
    assert m.shape == (4, 4)
    np.testing.assert_array_equal(m, np.array(cli_json("transform", e)["matrix"]))
    # T·S: scale first, then translate.
    np.testing.assert_allclose(m @ [1, 1, 1, 1], [3, 4, 5, 1])


def test_apply_matches_cli_and_maps_points():
    e = "rotate(90,1,1)"
    pts = [(2, 1), (1, 1), (-0.5, 3)]
    got = softgfx.apply(e, pts)
    assert got.shape == (3, 2)
    np.testing.assert_array_equal(got, np.array(cli_json("transform", e, "--apply", "2,1 1,1 -0.5,3")["points"]))
    # About (1,1): (2,1) → (1,2); the centre stays.
    np.testing.assert_allclose(got[:2], [[1, 2], [1, 1]], atol=1e-12)


def test_apply_3d_perspective_divides():
    got = softgfx.apply("view_plane(2)", [(1, 2, 4)])
    assert got.shape == (1, 3)
    np.testing.assert_array_equal(got, np.array(cli_json("transform", "view_plane(2)", "--apply", "1,2,4")["points"]))
    np.testing.assert_allclose(got[0, :2], [0.5, 1.0])  # x' = x·d/z


@pytest.mark.parametrize("algo", ["bresenham", "dda"])
def test_draw_line_matches_cli(algo):
    got = softgfx.draw_line(-5, -3, 4, 2, algo=algo)
    assert got.dtype == np.int64 and got.shape[1] == 2
    np.testing.assert_array_equal(got, np.array(cli_json("draw", "line", -5, -3, 4, 2, "--algo", algo)["pixels"]))
    # One pixel per step of the major axis (dx = 9), both ends included.
    assert len(got) == 10 and tuple(got[0]) == (-5, -3) and tuple(got[-1]) == (4, 2)


@pytest.mark.parametrize("algo,extra", [("midpoint", []), ("explicit", []), ("polygon", ["--segments", "12"])])
def test_draw_circle_matches_cli(algo, extra):
    segments = 12 if extra else None
    got = softgfx.draw_circle(3, -2, 7, algo=algo, segments=segments)
    np.testing.assert_array_equal(got, np.array(cli_json("draw", "circle", 3, -2, 7, "--algo", algo, *extra)["pixels"]))
    assert len({tuple(p) for p in got}) == len(got)  # a set
    if algo == "midpoint":
        d = np.hypot(got[:, 0] - 3, got[:, 1] + 2)
        assert np.all(np.abs(d - 7) < 0.75)  # every pixel within half a pixel (diagonally) of the circle


def test_draw_ellipse_matches_cli_and_reaches_the_axes():
    got = softgfx.draw_ellipse(0, 0, 8, 3)
    np.testing.assert_array_equal(got, np.array(cli_json("draw", "ellipse", 0, 0, 8, 3)["pixels"]))
    s = {tuple(p) for p in got}
    assert {(8, 0), (-8, 0), (0, 3), (0, -3)} <= s


@pytest.mark.parametrize("rule", ["evenodd", "nonzero"])
def test_fill_polygon_matches_cli(rule):
    pts = [(0, 0), (10, 0), (10, 6), (5, 2), (0, 6)]
    got = softgfx.fill_polygon(pts, rule=rule)
    assert got.dtype == np.int64 and got.shape[1] == 3
    ref = cli_json("fill", "polygon", "0,0 10,0 10,6 5,2 0,6", "--rule", rule)
    np.testing.assert_array_equal(got, np.array(ref["spans"]))
    assert int((got[:, 2] - got[:, 1] + 1).sum()) == ref["count"]


def test_fill_polygon_square_by_the_half_open_rule():
    # Centres (x, y) with 0 <= x < 4, 0 <= y < 3: rows 0..2, pixels 0..3 (right and top edges out).
    got = softgfx.fill_polygon([(0, 0), (4, 0), (4, 3), (0, 3)])
    np.testing.assert_array_equal(got, [[0, 0, 3], [1, 0, 3], [2, 0, 3]])


@pytest.mark.parametrize("algo", ["cohen-sutherland", "liang-barsky"])
def test_clip_line_window_matches_cli(algo):
    got = softgfx.clip_line((-2, 1), (8, 6), (0, 0, 4, 4), algo=algo)
    ref = cli_json("clip", "line", -2, 1, 8, 6, "--window", 0, 0, 4, 4, "--algo", algo)
    assert ref["visible"]
    assert got == (tuple(ref["segment"][:2]), tuple(ref["segment"][2:]))
    # The line y = 1 + (x + 2)/2 enters at x = 0 (y = 2) and leaves at y = 4 (x = 4).
    np.testing.assert_allclose(np.array(got).ravel(), [0, 2, 4, 4], atol=1e-12)


def test_clip_line_invisible_and_cyrus_beck():
    assert softgfx.clip_line((5, 5), (6, 7), (0, 0, 4, 4)) is None
    assert cli_json("clip", "line", 5, 5, 6, 7, "--window", 0, 0, 4, 4) == {"visible": False}
    tri = [(0, 0), (4, 0), (0, 4)]
    got = softgfx.clip_line((-1, 1), (5, 1), tri, algo="cyrus-beck")
    ref = cli_json("clip", "line", -1, 1, 5, 1, "--polygon", "0,0 4,0 0,4", "--algo", "cyrus-beck")
    assert got == (tuple(ref["segment"][:2]), tuple(ref["segment"][2:]))
    np.testing.assert_allclose(np.array(got).ravel(), [0, 1, 3, 1], atol=1e-12)


@pytest.mark.parametrize("value,to", [("rgb:1,0.5,0", "hsv"), ("hex:#336699", "cmyk"), ("rgb8:10,200,30", "hex"),
                                      ("hls:120,0.5,1", "rgb8"), ("rgb:0.2,0.4,0.6", "yiq")])
def test_convert_color_matches_cli(value, to):
    got = softgfx.convert_color(value, to)
    ref = cli_json("color", value, "--to", to)
    space, values = got.split(":", 1)
    assert space == ref["space"]
    if to == "hex":
        assert values == ref["values"][0]
    else:
        np.testing.assert_array_equal([float(v) for v in values.split(",")], ref["values"])


def test_convert_color_by_the_formulas():
    assert softgfx.convert_color("rgb:1,0.5,0", "hsv") == "hsv:30,1,1"  # H = 60·(G−B)/(max−min)
    assert softgfx.convert_color("rgb:1,1,1", "cmy") == "cmy:0,0,0"     # 1 − rgb


def test_mesh_info_matches_cli_and_a_tetrahedron(tmp_path):
    obj = tmp_path / "tetra.obj"
    obj.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n")
    got = softgfx.mesh_info(obj)
    assert got == cli_json("mesh", "info", obj)
    assert (got["vertices"], got["edges"], got["faces"], got["euler"]) == (4, 6, 4, 2)
    assert got["closed"] and got["oriented"] and got["genus"] == 0


def test_formfactor_matches_cli_and_the_parallel_squares_value():
    a = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]       # faces +z
    b = [(0, 0, 1), (0, 1, 1), (1, 1, 1), (1, 0, 1)]       # faces -z
    got = softgfx.formfactor(a, b)
    ref = cli_json("formfactor", "--from", "0,0,0 1,0,0 1,1,0 0,1,0", "--to", "0,0,1 0,1,1 1,1,1 1,0,1")
    assert got == ref["F"]
    # Two directly opposed unit squares one apart: F = 0.19982 (Howell's catalogue, C-11).
    assert abs(got - 0.19982) < 1e-4
    p = softgfx.formfactor(a, b, point=True)
    assert p == cli_json("formfactor", "--from", "0,0,0 1,0,0 1,1,0 0,1,0", "--to", "0,0,1 0,1,1 1,1,1 1,0,1",
                         "--point")["F"]
    # From the centre: four corner rectangles a = b = 1/2 at height c = 1, each
    # F = 1/(2π) [A/√(1+A²) atan(B/√(1+A²)) + B/√(1+B²) atan(A/√(1+B²))], A = a/c, B = b/c.
    A = B = 0.5
    corner = (A / math.sqrt(1 + A * A) * math.atan(B / math.sqrt(1 + A * A)) +
              B / math.sqrt(1 + B * B) * math.atan(A / math.sqrt(1 + B * B))) / (2 * math.pi)
    assert abs(p - 4 * corner) < 1e-9


def test_scenes_lists_the_builtin_ones():
    got = softgfx.scenes()
    assert got == cli_json("scenes")["scenes"]
    assert "cornell" in [s["name"] for s in got]


def test_draw_trace_is_the_clis_decision_table():
    pixels, trace = softgfx.draw_line(0, 0, 5, 2, trace=True)
    ref = cli_json("draw", "line", 0, 0, 5, 2, "--trace")
    assert trace == ref["trace"]
    np.testing.assert_array_equal(pixels, ref["pixels"])
    # Bresenham's d starts at 2·dy − dx = −1 (the midpoint (1, 1/2) lies above the line).
    assert trace[0]["d"] == -1
    _, trace = softgfx.draw_circle(0, 0, 5, trace=True)
    assert trace == cli_json("draw", "circle", 0, 0, 5, "--trace")["trace"]
    _, trace = softgfx.draw_ellipse(0, 0, 6, 3, trace=True)
    assert trace == cli_json("draw", "ellipse", 0, 0, 6, 3, "--trace")["trace"]


def test_formfactor_hemicube_resolution_matches_cli():
    a = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
    b = [(0, 0, 1), (0, 1, 1), (1, 1, 1), (1, 0, 1)]
    got = softgfx.formfactor(a, b, method="hemicube", resolution=32)
    ref = cli_json("formfactor", "--from", "0,0,0 1,0,0 1,1,0 0,1,0", "--to", "0,0,1 0,1,1 1,1,1 1,0,1",
                   "--method", "hemicube", "--resolution", 32)
    assert got == ref["F"]
    assert abs(got - 0.19982) < 0.01  # the hemicube's estimate of the exact value
