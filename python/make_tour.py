"""Writes docs/notebooks/tour.ipynb: its cells, executed, outputs included (so the notebook reads
well on any viewer).  Run after building:  PYTHONPATH=build/python /usr/bin/python3 python/make_tour.py
The test python/tests/test_notebook.py executes the committed notebook again."""
import os
import sys

import nbformat
from nbclient import NotebookClient

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "docs", "notebooks", "tour.ipynb")

CELLS = [
    ("md", """# A tour of softgfx from Python

The classical graphics pipeline of the course, called from Python: each function is the
command-line tool's command run in process, so the answers are exactly those of
`softgfx ... --json`, as numpy arrays. No OpenGL context, no display."""),
    ("code", """import numpy as np
import matplotlib
import matplotlib.pyplot as plt
import softgfx

plt.rcParams.update({"figure.dpi": 60, "font.size": 9})"""),
    ("md", """## Bresenham's line and its decision variable

`draw_line(..., trace=True)` also gives the decision table: at each step the decision variable
`d` (the midpoint test, scaled to integers) picks E (`d < 0` or `d = 0`: stay on the row) or NE.
The plot shows the chosen pixels over the ideal segment and, below, `d` step by step."""),
    ("code", """pixels, trace = softgfx.draw_line(0, 0, 12, 5, trace=True)
d = [row["d"] for row in trace]
step = [row["step"] for row in trace]

fig, (a, b) = plt.subplots(2, 1, figsize=(6, 4.4), gridspec_kw={"height_ratios": [3, 2]})
for x, y in pixels:
    a.add_patch(plt.Rectangle((x - 0.5, y - 0.5), 1, 1, color="tab:blue", alpha=0.6))
a.plot([0, 12], [0, 5], "k-", lw=1)
a.set_xlim(-1, 13); a.set_ylim(-1, 6); a.set_aspect("equal"); a.set_title("pixels of (0,0) → (12,5)")
b.bar(range(len(d)), d, color=["tab:orange" if s == "NE" else "tab:green" for s in step])
b.axhline(0, color="k", lw=0.8); b.set_xlabel("step"); b.set_ylabel("d  (orange: NE, green: E)")
fig.tight_layout()
print(pixels.T)"""),
    ("md", """## The midpoint circle

One octant is computed, from (0, R) while `y > x`, with `h = 1 − R`; the other seven are its
symmetric images. The decision variable `h` decides E (`h < 0`) or SE."""),
    ("code", """pixels, trace = softgfx.draw_circle(0, 0, 14, trace=True)
fig, (a, b) = plt.subplots(1, 2, figsize=(7, 3.4))
a.scatter(pixels[:, 0], pixels[:, 1], s=9, marker="s")
t = np.linspace(0, 2 * np.pi, 200)
a.plot(14 * np.cos(t), 14 * np.sin(t), "k-", lw=0.7)
a.set_aspect("equal"); a.set_title(f"midpoint circle R = 14: {len(pixels)} pixels")
b.plot([row["x"] for row in trace], [row["d"] for row in trace], "o-", ms=3)
b.axhline(0, color="k", lw=0.8); b.set_xlabel("x"); b.set_ylabel("h"); b.set_title("decision variable h")
fig.tight_layout()"""),
    ("md", """## The ellipse: two regions

Region 1 steps in x while the slope is above −1, region 2 steps in y; the decision variables are
`d1` and `d2`."""),
    ("code", """pixels, trace = softgfx.draw_ellipse(0, 0, 16, 7, trace=True)
region = np.array([row["region"] for row in trace])
dv = np.array([row["d"] for row in trace], dtype=float)
fig, (a, b) = plt.subplots(1, 2, figsize=(7.5, 3))
a.scatter(pixels[:, 0], pixels[:, 1], s=8, marker="s"); a.set_aspect("equal"); a.set_title("midpoint ellipse A = 16, B = 7")
for r, c in ((1, "tab:blue"), (2, "tab:red")):
    k = np.flatnonzero(region == r)
    b.plot(k, dv[k], "o-", ms=3, color=c, label=f"d{r} (region {r})")
b.axhline(0, color="k", lw=0.8); b.legend(); b.set_xlabel("step")
fig.tight_layout()"""),
    ("md", """## Filling a polygon, and clipping

`fill_polygon` gives spans `[y, x_first, x_last]` by the half-open rule (left edges in, right and
top edges out); `clip_line` clips a segment to a window (Cohen–Sutherland here)."""),
    ("code", """poly = [(1, 1), (17, 3), (12, 9), (9, 5), (3, 11)]
spans = softgfx.fill_polygon(poly)
fig, (a, b) = plt.subplots(1, 2, figsize=(7.5, 3.3))
for y, x0, x1 in spans:
    a.add_patch(plt.Rectangle((x0 - 0.5, y - 0.5), x1 - x0 + 1, 1, color="tab:purple", alpha=0.5))
a.add_patch(plt.Polygon(poly, fill=False, ec="k"))
a.set_xlim(0, 18); a.set_ylim(0, 12); a.set_aspect("equal"); a.set_title(f"{len(spans)} spans")

window = (2, 2, 8, 6)
b.add_patch(plt.Rectangle((2, 2), 6, 4, fill=False, ec="k"))
for p0, p1 in [((0, 0), (10, 7)), ((1, 7), (9, 3)), ((5, 0), (9, 1.5)), ((3, 3), (4, 5))]:
    b.plot(*zip(p0, p1), color="0.7", lw=1, ls="--")
    inside = softgfx.clip_line(p0, p1, window)
    if inside:
        b.plot(*zip(*inside), color="tab:red", lw=2)
b.set_aspect("equal"); b.set_title("clip_line: the parts inside")
fig.tight_layout()"""),
    ("md", """## Transforms

A transform expression is a product written left to right, so `rotate(θ, cx, cy)` is
`T(c) · R(θ) · T(−c)`. Here a square is turned about its corner (2, 1) in steps of 30°."""),
    ("code", """square = [(2, 1), (4, 1), (4, 3), (2, 3)]
fig, a = plt.subplots(figsize=(3.6, 3.6))
for k, angle in enumerate(range(0, 360, 30)):
    p = softgfx.apply(f"rotate({angle},2,1)", square)
    a.add_patch(plt.Polygon(p, fill=False, ec=plt.cm.viridis(k / 12)))
a.set_xlim(-1.5, 5.5); a.set_ylim(-2.5, 4.5); a.set_aspect("equal")
print(softgfx.transform("rotate(30,2,1)").round(4))"""),
    ("md", """## Form factors

The form factor between two opposed unit squares as they move apart: the exact formula
against the hemicube's estimate (64 × 64 cells on the top face)."""),
    ("code", """h = np.linspace(0.25, 3, 8)
base = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
def top(z):
    return [(0, 0, z), (0, 1, z), (1, 1, z), (1, 0, z)]
exact = [softgfx.formfactor(base, top(z)) for z in h]
cube = [softgfx.formfactor(base, top(z), method="hemicube", resolution=64) for z in h]
fig, a = plt.subplots(figsize=(4.5, 2.8))
a.plot(h, exact, "k-", label="analytic"); a.plot(h, cube, "o", ms=4, label="hemicube")
a.set_xlabel("distance"); a.set_ylabel("F"); a.legend()
print(f"F at distance 1: {softgfx.formfactor(base, top(1)):.5f}")"""),
    ("md", """## Rendering

`render` takes the CLI's options as keywords and returns an `Image`; a cell that ends in one shows
it. `numpy.asarray(image)` is its linear RGB without a copy, and `image.depth` the view depth of
each pixel."""),
    ("code", """image = softgfx.render("cornell", width=160, height=120)
image"""),
    ("code", """traced = softgfx.render("glass", method="raytrace", width=160, height=120, max_depth=4)
fig, (a, b) = plt.subplots(1, 2, figsize=(7, 2.6))
a.imshow(np.clip(np.asarray(traced), 0, 1)); a.set_title("ray traced"); a.axis("off")
depth = np.where(np.isinf(traced.depth), np.nan, traced.depth)
im = b.imshow(depth, cmap="magma"); b.set_title("depth z_v"); b.axis("off")
fig.colorbar(im, ax=b, shrink=0.8)
fig.tight_layout()
print({k: round(v, 1) for k, v in traced.time_ms.items()}, "ms")"""),
    ("md", """The same scene by the six hidden-surface methods of the raster pipeline gives the same
picture: the mean difference from the z-buffer's image, per method."""),
    ("code", """ref = np.asarray(softgfx.render("cornell", width=80, height=60))
for v in ["abuffer", "painter", "bsp", "scanline", "warnock"]:
    other = np.asarray(softgfx.render("cornell", width=80, height=60, visibility=v))
    print(f"{v:9s} mean |difference| = {np.abs(other - ref).mean():.2e}")"""),
]


def main():
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    for kind, text in CELLS:
        nb.cells.append(nbformat.v4.new_markdown_cell(text) if kind == "md" else nbformat.v4.new_code_cell(text))
    # Stable ids, so that regenerating changes only what changed.
    for i, cell in enumerate(nb.cells):
        cell["id"] = f"cell-{i:02d}"
    NotebookClient(nb, timeout=120, kernel_name="python3",
                   resources={"metadata": {"path": os.path.dirname(OUT)}}).execute()
    for cell in nb.cells:
        cell.get("metadata", {}).pop("execution", None)
    nbformat.write(nb, OUT)
    print(OUT, os.path.getsize(OUT), "bytes")


if __name__ == "__main__":
    sys.exit(main())
