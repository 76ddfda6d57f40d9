"""Bad input: softgfx.Error (a ValueError) with the CLI's message, OSError for files, TypeError
naming the parameter for wrong Python types, and never a crash."""
import numpy as np
import pytest

import softgfx
from conftest import TINY_SCENE, cli_error


def test_error_is_a_value_error():
    assert issubclass(softgfx.Error, ValueError)


def test_unknown_render_option_says_did_you_mean_as_the_cli():
    with pytest.raises(softgfx.Error) as e:
        softgfx.render(TINY_SCENE, sampels=4)
    message, status = cli_error("render", "--sampels", "4")
    assert status == 2
    assert str(e.value) == message
    assert "did you mean --samples?" in str(e.value)


@pytest.mark.parametrize("options,flags", [
    ({"max_depth": -1}, ["--max-depth", "-1"]),
    ({"method": "magic"}, ["--method", "magic"]),
    ({"samples": 0}, ["--samples", "0"]),
    ({"width": 100000}, ["--width", "100000"]),
    ({"visibility": "zbufer"}, ["--visibility", "zbufer"]),
])
def test_bad_render_values_give_the_clis_message(options, flags):
    with pytest.raises(softgfx.Error) as e:
        softgfx.render(**options)
    message, status = cli_error("render", *flags)
    assert status == 2 and str(e.value) == message


@pytest.mark.parametrize("call,args", [
    (lambda: softgfx.transform("rotate(90) translate(1,2,3)"), ["transform", "rotate(90) translate(1,2,3)"]),
    (lambda: softgfx.transform("rotat(90)"), ["transform", "rotat(90)"]),
    (lambda: softgfx.apply("rotate(90)", [(1, 2, 3)]), ["transform", "rotate(90)", "--apply", "1.0,2.0,3.0"]),
    (lambda: softgfx.draw_line(0, 0, 2000000, 0), ["draw", "line", "0", "0", "2000000", "0"]),
    (lambda: softgfx.draw_circle(0, 0, 5, algo="polygon", segments=2),
     ["draw", "circle", "0", "0", "5", "--algo", "polygon", "--segments", "2"]),
    (lambda: softgfx.draw_ellipse(0, 0, -1, 2), ["draw", "ellipse", "0", "0", "-1", "2"]),
    (lambda: softgfx.fill_polygon([(0, 0), (float("nan"), 1), (2, 0)]), ["fill", "polygon", "0.0,0.0 nan,1.0 2.0,0.0"]),
    (lambda: softgfx.clip_line((0, 0), (1, 1), (0, 0, -1, 5)), ["clip", "line", "0.0", "0.0", "1.0", "1.0", "--window",
                                                                 "0.0", "0.0", "-1.0", "5.0"]),
    (lambda: softgfx.convert_color("rgb:2,0,0", "hsv"), ["color", "rgb:2,0,0", "--to", "hsv"]),
    (lambda: softgfx.convert_color("rgb:1,0,0", "lab"), ["color", "rgb:1,0,0", "--to", "lab"]),
    (lambda: softgfx.formfactor([(0, 0, 0)] * 4, [(0, 0, 1)] * 4),
     ["formfactor", "--from", "0.0,0.0,0.0 0.0,0.0,0.0 0.0,0.0,0.0 0.0,0.0,0.0", "--to",
      "0.0,0.0,1.0 0.0,0.0,1.0 0.0,0.0,1.0 0.0,0.0,1.0"]),
])
def test_bad_values_give_the_clis_message(call, args):
    with pytest.raises(softgfx.Error) as e:
        call()
    message, status = cli_error(*args)
    assert status == 2 and str(e.value) == message


def test_files_raise_os_error(tmp_path):
    missing = tmp_path / "missing.obj"
    with pytest.raises(OSError) as e:
        softgfx.mesh_info(missing)
    assert str(e.value) == cli_error("mesh", "info", missing)[0]
    with pytest.raises(OSError):
        softgfx.render(str(tmp_path / "missing.json"))
    image = softgfx.render(TINY_SCENE)
    with pytest.raises(OSError):
        image.save(tmp_path / "no" / "such" / "dir.png")
    with pytest.raises(softgfx.Error) as e:
        image.save(tmp_path / "image.gif")
    assert "gif" in str(e.value)
    assert not (tmp_path / "image.gif").exists()


def test_malformed_scenes_are_errors_with_warnings(tmp_path):
    with pytest.raises(softgfx.Error):
        softgfx.render({"objects": [{"type": "sphere", "radius": "big"}]})
    with pytest.warns(softgfx.Warning, match="colour"):
        softgfx.render(dict(TINY_SCENE, colour=1))
    bad = tmp_path / "bad.json"
    bad.write_text("{\"camera\": ")
    with pytest.raises(softgfx.Error) as e:
        softgfx.render(bad)
    assert str(e.value) == cli_error("render", bad)[0]


@pytest.mark.parametrize("call,name", [
    (lambda: softgfx.draw_line(0, 0, "5", 2), "x1"),
    (lambda: softgfx.draw_line(0, 0, 1.5, 2), "x1"),
    (lambda: softgfx.draw_circle(0, 0, 3, segments="8"), "segments"),
    (lambda: softgfx.draw_ellipse(0, 0, 3, None), "b"),
    (lambda: softgfx.transform(42), "expr"),
    (lambda: softgfx.apply("rotate(9)", 5), "points"),
    (lambda: softgfx.apply("rotate(9)", [(1, "a")]), "points[0]"),
    (lambda: softgfx.fill_polygon([(0, 0, 0, 0)]), "points[0]"),
    (lambda: softgfx.clip_line((0, 0), (1, 1), "window"), "window"),
    (lambda: softgfx.clip_line(0, (1, 1), (0, 0, 1, 1)), "p0"),
    (lambda: softgfx.convert_color(1, "rgb"), "value"),
    (lambda: softgfx.mesh_info(3), "path"),
    (lambda: softgfx.formfactor([(0, 0, 0)] * 4, [(0, 0, 1)] * 4, point="yes"), "point"),
    (lambda: softgfx.render(3), "scene"),
    (lambda: softgfx.render(TINY_SCENE, width=[1]), "width"),
    (lambda: softgfx.render(TINY_SCENE, ambient="on"), "ambient"),
    (lambda: softgfx.render({"x": object()}), "scene"),
    (lambda: softgfx.render(TINY_SCENE).save(1), "path"),
])
def test_wrong_types_name_the_parameter(call, name):
    with pytest.raises(TypeError) as e:
        call()
    assert name in str(e.value)


def test_file_options_are_not_render_options():
    with pytest.raises(TypeError, match="Image.save"):
        softgfx.render(TINY_SCENE, output="x.png")


def test_numpy_values_are_accepted():
    np.testing.assert_array_equal(softgfx.draw_line(np.int64(0), np.int32(0), np.int16(3), 1),
                                  softgfx.draw_line(0, 0, 3, 1))
    assert softgfx.render(TINY_SCENE, width=np.int64(8), height=6).width == 8
