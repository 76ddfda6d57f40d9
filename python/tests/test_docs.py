"""Docstrings: every public name documented; help(softgfx.render) lists the CLI's options."""
import inspect
import pydoc
import re

import softgfx
from conftest import cli_run


def test_every_public_name_has_a_docstring():
    assert softgfx.__doc__ and "softgfx.Error" in softgfx.__doc__
    for name in softgfx.__all__:
        doc = inspect.getdoc(getattr(softgfx, name))
        assert doc and len(doc) > 40, name
    for name in ("save", "rgb", "depth", "time_ms", "_repr_png_"):
        assert inspect.getdoc(getattr(softgfx.Image, name)), name


def test_render_help_lists_every_option_of_the_cli():
    text = pydoc.render_doc(softgfx.render, renderer=pydoc.plaintext)
    assert "render(scene=None, **options)" in text
    status, out, _ = cli_run("render", "--help")
    assert status == 0
    # Each long option of `softgfx render --help` (but the file and terminal ones) as a keyword:
    # the option column of each line (descriptions may name other flags).
    keys = re.findall(r"^\s+(?:-\w,)?--([\w-]+)", out, flags=re.M)
    assert "max-depth" in keys
    for flag in keys:
        key = flag.replace("-", "_")
        if key in ("output", "depth_out", "srgb", "json", "progress", "quiet", "help", "help_all", "scene"):
            continue
        assert f"        {key}" in text, key
    assert "max_depth: " in text


def test_image_help_reads_well():
    text = pydoc.render_doc(softgfx.Image, renderer=pydoc.plaintext)
    assert "numpy.asarray(image)" in text and "save(path" in text
