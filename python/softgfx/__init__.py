"""softgfx: the classical computer-graphics pipeline in software, from Python.

Every function gives the same answer as the command ``softgfx ... --json`` for the
same input: each runs that command in process (the same parser, checks and
messages), and ``render`` keeps its image in memory.  No OpenGL context, no display.

    >>> import softgfx
    >>> softgfx.draw_line(0, 0, 5, 2)
    array([[0, 0], [1, 0], [2, 1], [3, 1], [4, 2], [5, 2]])
    >>> image = softgfx.render("cornell", width=160, height=120, method="raytrace")
    >>> image.rgb.shape                      # float32, linear, shared with the image
    (120, 160, 3)
    >>> image.save("cornell.png")            # PNG/PPM/PFM/EXR by extension

Errors: bad input raises softgfx.Error (a ValueError) with softgfx's message;
unreadable or unwritable files raise OSError; arguments of the wrong Python type
raise TypeError naming the parameter.  The interpreter lock is released while a
command runs, so threads render in parallel.
"""

import json as _json
import numbers as _numbers
import os as _os
import tempfile as _tempfile
import warnings as _warnings

import numpy as _np

from softgfx._core import Error, Image
from softgfx import _core

__all__ = ["Error", "Image", "Warning", "transform", "apply", "draw_line", "draw_circle", "draw_ellipse",
           "fill_polygon", "clip_line", "convert_color", "mesh_info", "formfactor", "render", "scenes"]


class Warning(UserWarning):  # noqa: A001 (softgfx.Warning, as the CLI's "softgfx: warning:")
    """A warning of softgfx (an unknown scene key, an option the method does not use, ...)."""


_ERROR = "softgfx: error: "
_WARNING = "softgfx: warning: "


def _check(status, err):
    """Turns the command's stderr into Python: warnings, then its error as an exception."""
    message = None
    for line in err.splitlines():
        if line.startswith(_WARNING):
            _warnings.warn(line[len(_WARNING):], Warning, stacklevel=3)
        elif line.startswith(_ERROR):
            message = line[len(_ERROR):]
    if status == 0:
        return
    message = message or err.strip() or f"softgfx exited with status {status}"
    if status == 1:
        raise OSError(message)
    raise Error(message)


def _run(args, want_json=True):
    status, out, err = _core.run([str(a) for a in args] + (["--json"] if want_json else []))
    _check(status, err)
    return _json.loads(out) if want_json else out


# ---- arguments: Python values as the command's words (numbers exactly: repr is shortest round trip)

def _type_error(function, name, expected, value):
    return TypeError(f"{function}(): {name} must be {expected}, not {type(value).__name__}")


def _int(function, name, value):
    if isinstance(value, bool) or not isinstance(value, _numbers.Integral):
        raise _type_error(function, name, "an integer", value)
    return str(int(value))


def _real(function, name, value):
    if isinstance(value, bool) or not isinstance(value, _numbers.Real):
        raise _type_error(function, name, "a number", value)
    return repr(float(value))


def _str(function, name, value):
    if not isinstance(value, str):
        raise _type_error(function, name, "a string", value)
    return value


def _path(function, name, value):
    if not isinstance(value, (str, _os.PathLike)):
        raise _type_error(function, name, "a path (str or os.PathLike)", value)
    return _os.fspath(value)


def _points(function, name, points, dims=(2, 3)):
    """A point list as the CLI takes it: "x,y x,y ..." (or x,y,z)."""
    if isinstance(points, (str, bytes)) or not hasattr(points, "__iter__"):
        raise _type_error(function, name, "a sequence of points", points)
    words = []
    for i, p in enumerate(points):
        if isinstance(p, (str, bytes)) or not hasattr(p, "__len__") or len(p) not in dims:
            raise TypeError(f"{function}(): {name}[{i}] must be a point of {' or '.join(map(str, dims))} numbers")
        words.append(",".join(_real(function, f"{name}[{i}]", c) for c in p))
    return " ".join(words)


def _rows(args, columns, want_json=False):
    """A 2D command's pixels (N, 2) or spans (M, 3): int64 over the library's own list, no copy
    (the array owns it); with want_json also the command's --json answer."""
    status, out, err, rows = _core.run_rows([str(a) for a in args] + (["--json"] if want_json else []))
    _check(status, err)
    assert rows is not None and rows.shape[1] == columns  # (each of these commands hands its list over)
    return (rows, _json.loads(out)) if want_json else rows


def _drawn(function, args, trace):
    """The pixels of a draw command; with trace, also its per-step decision table (--trace)."""
    if not isinstance(trace, bool):
        raise _type_error(function, "trace", "a bool", trace)
    if not trace:
        return _rows(args, 2)
    pixels, answer = _rows(args + ["--trace"], 2, want_json=True)
    return pixels, answer["trace"]


# ---- the commands --------------------------------------------------------------------------

def transform(expr):
    """The matrix of a transform expression (``softgfx transform EXPR``).

    expr: a product of terms written left to right, e.g. ``"rotate(30,1,1) scale(2,2)"``
    ("A B C" = A·B·C, so C is applied first).  Returns a float64 numpy array, 3×3 for
    2D terms, 4×4 for 3D ones (column vectors: p' = M p).
    """
    return _np.array(_run(["transform", _str("transform", "expr", expr)])["matrix"], dtype=_np.float64)


def apply(expr, points):
    """The points mapped by a transform expression, after the homogeneous division.

    ``softgfx transform EXPR --apply POINTS``.  points: (x, y) pairs for a 2D expression,
    (x, y, z) for a 3D one.  Returns a float64 array of shape (N, 2) or (N, 3).
    """
    e = _str("apply", "expr", expr)
    p = _points("apply", "points", points)
    answer = _run(["transform", e, "--apply", p])
    return _np.array(answer["points"], dtype=_np.float64).reshape(-1, answer["dim"])


def draw_line(x0, y0, x1, y1, algo="bresenham", trace=False):
    """The pixels of the segment (x0, y0) → (x1, y1), both ends included (``softgfx draw line``).

    Integer lattice, y up.  algo: "bresenham" (the midpoint test; d = 0 stays on the major
    axis) or "dda".  Returns int64 (N, 2) pixels in drawing order: the library's own list,
    not a copy (the array owns it; so for every pixel and span array); with trace=True, also
    the decision table of --trace: a list of one dict per step ({"x", "y", "d", "step", ...}).
    """
    f = "draw_line"
    args = ["draw", "line", _int(f, "x0", x0), _int(f, "y0", y0), _int(f, "x1", x1), _int(f, "y1", y1),
            "--algo", _str(f, "algo", algo)]
    return _drawn(f, args, trace)


def draw_circle(xc, yc, r, algo="midpoint", segments=None, trace=False):
    """The pixels of the circle of centre (xc, yc) and radius r (``softgfx draw circle``).

    algo: "midpoint" (8-way symmetric), "explicit" (y = round(sqrt(R² − x²)), with gaps
    where the circle is steep) or "polygon" (``segments`` Bresenham chords, default 64).
    Returns int64 (N, 2) pixels, a set, in the CLI's order (trace: as for draw_line).
    """
    f = "draw_circle"
    args = ["draw", "circle", _int(f, "xc", xc), _int(f, "yc", yc), _int(f, "r", r), "--algo", _str(f, "algo", algo)]
    if segments is not None:
        args += ["--segments", _int(f, "segments", segments)]
    return _drawn(f, args, trace)


def draw_ellipse(xc, yc, a, b, trace=False):
    """The pixels of the axis-aligned ellipse with semi-axes a (along x) and b (along y).

    The two-region midpoint algorithm (``softgfx draw ellipse``).  Returns int64 (N, 2)
    (trace: as for draw_line, with each step's region).
    """
    f = "draw_ellipse"
    args = ["draw", "ellipse", _int(f, "xc", xc), _int(f, "yc", yc), _int(f, "a", a), _int(f, "b", b)]
    return _drawn(f, args, trace)


def fill_polygon(points, rule="evenodd"):
    """The scan-line fill of a polygon (``softgfx fill polygon``).

    points: the vertices, (x, y) pairs of real numbers.  rule: "evenodd" or "nonzero".  A
    pixel centre is filled with the half-open rule (left edges in, right and top edges out).
    Returns int64 (M, 3) spans ``[y, x_first, x_last]`` sorted by y then x.
    """
    f = "fill_polygon"
    args = ["fill", "polygon", _points(f, "points", points, (2,)), "--rule", _str(f, "rule", rule)]
    return _rows(args, 3)


def clip_line(p0, p1, window, algo="cohen-sutherland"):
    """The part of the segment p0 → p1 inside a window (``softgfx clip line``).

    window: (xmin, ymin, xmax, ymax) for "cohen-sutherland" and "liang-barsky"; for
    "cyrus-beck", a convex polygon as a sequence of (x, y) points.  The window is closed.
    Returns ``((x0, y0), (x1, y1))`` in the original direction, or None when nothing is visible.
    """
    f = "clip_line"
    for name, p in (("p0", p0), ("p1", p1)):
        if isinstance(p, (str, bytes)) or not hasattr(p, "__len__") or len(p) != 2:
            raise TypeError(f"{f}(): {name} must be a point (x, y)")
    args = ["clip", "line"] + [_real(f, n, v) for n, v in (("p0[0]", p0[0]), ("p0[1]", p0[1]), ("p1[0]", p1[0]),
                                                           ("p1[1]", p1[1]))]
    algo = _str(f, "algo", algo)
    if algo == "cyrus-beck":
        args += ["--polygon", _points(f, "window", window, (2,))]
    else:
        if isinstance(window, (str, bytes)) or not hasattr(window, "__len__") or len(window) != 4:
            raise TypeError(f"{f}(): window must be (xmin, ymin, xmax, ymax)")
        args += ["--window"] + [_real(f, f"window[{i}]", v) for i, v in enumerate(window)]
    answer = _run(args + ["--algo", algo])
    if not answer["visible"]:
        return None
    x0, y0, x1, y1 = answer["segment"]
    return ((x0, y0), (x1, y1))


def convert_color(value, to):
    """A colour in another space, as ``softgfx color VALUE --to SPACE`` prints it.

    value: "SPACE:V1,V2,V3[,V4]" (rgb, rgb8, hex, cmy, cmyk, yiq, hsv, hls), e.g.
    "rgb:1,0.5,0" or "hex:#336699".  Returns the converted value in the same form,
    e.g. "hsv:30,1,1".
    """
    f = "convert_color"
    return _run(["color", _str(f, "value", value), "--to", _str(f, "to", to)], want_json=False).strip()


def mesh_info(path):
    """Counts and topology of an OBJ or PLY mesh (``softgfx mesh info``), as a dict.

    Keys: vertices, edges, faces, euler, components, boundary_edges, boundary_loops,
    non_manifold_edges, unreferenced_vertices, degenerate_faces, oriented, closed, genus
    (None unless an oriented manifold), and more.
    """
    return _run(["mesh", "info", _path("mesh_info", "path", path)])


def formfactor(from_quad, to_quad, method="analytic", point=False, resolution=None):
    """The form factor from one quad to another (``softgfx formfactor``), a float.

    Quads: four (x, y, z) points, counterclockwise seen from the side the patch faces.
    method: "analytic", "hemicube" or "raycast"; point=True: from the differential area at
    the centre of from_quad instead of the whole patch.  resolution: the hemicube's cells per
    side (--resolution, default 256) or the ray caster's.
    """
    f = "formfactor"
    if not isinstance(point, bool):
        raise _type_error(f, "point", "a bool", point)
    args = ["formfactor", "--from", _points(f, "from_quad", from_quad, (3,)), "--to",
            _points(f, "to_quad", to_quad, (3,)), "--method", _str(f, "method", method)]
    if resolution is not None:
        args += ["--resolution", _int(f, "resolution", resolution)]
    return float(_run(args + (["--point"] if point else []))["F"])


def scenes():
    """The built-in scenes (``softgfx scenes``): a list of dicts with at least their names."""
    answer = _run(["scenes"])
    return answer.get("scenes", answer)


# ---- render ----------------------------------------------------------------------------------

# Options of `softgfx render` that render() does not take: the files and the terminal (Image.save
# writes files, with its own srgb), and --scene (the parameter scene).
_RENDER_NOT_OPTIONS = {"output", "depth_out", "srgb", "json", "progress", "quiet", "help", "help_all", "scene"}


def _render_options():
    options = {}
    for name, flag, help_line in _core.command_options(["render"]):
        key = name[2:].replace("-", "_")
        if key not in _RENDER_NOT_OPTIONS:
            options[key] = (name, flag, help_line)
    return options


_RENDER_OPTIONS = _render_options()


def _render_word(key, value, flag):
    """One keyword argument as the CLI's words."""
    f = "render"
    if flag:
        if not isinstance(value, bool):
            raise _type_error(f, key, "True or False (it is a flag)", value)
        return [] if not value else [True]
    if isinstance(value, bool):
        return ["on" if value else "off"]
    if isinstance(value, _numbers.Integral):
        return [str(int(value))]
    if isinstance(value, _numbers.Real):
        return [repr(float(value))]
    if isinstance(value, (str, _os.PathLike)):
        return [_os.fspath(value)]
    raise _type_error(f, key, "a number, a string or a bool", value)


def render(scene=None, **options):
    """Render a scene to an Image (``softgfx render``), without writing files.

    scene: None (the built-in "cornell"), a built-in scene's name (softgfx.scenes()),
    a scene file (JSON, OBJ/PLY, ...), or a dict in the scene format (relative file
    paths in it are relative to the current directory).

    options: the long options of ``softgfx render`` with "_" for "-", e.g.
    ``method="raytrace", width=320, max_depth=3, shadows=False, samples=4``.  A flag is
    True or False; an on/off option takes a bool; other values are numbers or strings.
    An unknown option raises softgfx.Error with the CLI's "did you mean" message.

    Returns an Image: ``rgb`` float32 (H, W, 3) linear, ``depth`` float32 (H, W)
    (view-space z_v, inf where nothing is hit; None for radiosity and wireframe),
    ``time_ms``, ``info`` (the --json answer), ``save(path)``; ``numpy.asarray(image)``
    is ``rgb`` without a copy.  The interpreter lock is released while rendering.

    The options (from the CLI's own table):
    """
    args = ["render"]
    scene_text = None
    if scene is None:
        pass
    elif isinstance(scene, dict):
        try:
            scene_text = _json.dumps(scene, allow_nan=False)
        except (TypeError, ValueError) as e:
            raise TypeError(f"render(): scene must be JSON data (dicts, lists, strings, finite numbers): {e}") from None
    elif isinstance(scene, (str, _os.PathLike)):
        args.append(_os.fspath(scene))
    else:
        raise _type_error("render", "scene", "None, a scene name, a file path or a dict", scene)
    for key, value in options.items():
        if value is None:
            continue
        if key in _RENDER_NOT_OPTIONS:
            raise TypeError(f"render(): '{key}' is not an option here (scene is the scene; Image.save writes files)")
        name, flag, _ = _RENDER_OPTIONS.get(key, ("--" + key.replace("_", "-"), False, ""))
        words = _render_word(key, value, flag)
        if words:
            args += [name] + [w for w in words if w is not True]
    status, out, err, image = _core.render(args + ["--json"], scene_text, "", "scene")
    _check(status, err)
    info = _json.loads(out)
    info.pop("output", None)
    info.pop("depth_output", None)
    image.info = info
    return image


def _render_doc():
    lines = []
    for key, (_, flag, help_line) in sorted(_RENDER_OPTIONS.items()):
        lines.append(f"        {key}{' (flag)' if flag else ''}: {help_line}")
    return "\n".join(lines)


render.__doc__ += "\n" + _render_doc() + "\n"


# ---- Image: the parts written in Python --------------------------------------------------------

def _time_ms(self):
    """{"load": ms, "build": ms, "render": ms}: reading files, preparing the scene, rendering."""
    return dict(self.info.get("time_ms", {}))


def _repr_png_(self):
    """The image as PNG bytes (the CLI's 8-bit rule): what Jupyter shows for an Image."""
    with _tempfile.TemporaryDirectory() as d:
        path = _os.path.join(d, "image.png")
        self.save(path)
        with open(path, "rb") as f:
            return f.read()


def _repr(self):
    return f"<softgfx.Image {self.width}x{self.height} {self.info.get('scene', '')} {self.info.get('method', '')}>"


def _save(self, path, srgb=False):
    """Write the image to path: PNG, PPM, PFM or EXR by the extension, with the CLI's writer (-o).

    8-bit files store round(255 * clamp(I, 0, 1)), no gamma curve unless srgb=True.  An EXR
    file holds linear float RGB and, but for a wireframe, the depths as its Z channel: the
    file ``softgfx render ... -o FILE.exr`` writes.
    """
    if not isinstance(srgb, bool):
        raise _type_error("save", "srgb", "a bool", srgb)
    self._save(_path("save", "path", path), srgb)


Image.time_ms = property(_time_ms)
Image.save = _save
Image._repr_png_ = _repr_png_
Image.__repr__ = _repr
