#!/usr/bin/python3
"""Writes the CIE 1931 xy chromaticity diagram as SVG, every number from `softgfx spectrum`:
the spectral locus (mono:λ, 380..700 nm), the Planckian locus (blackbody:T, 1000..20000 K), the
illuminants A, D65 and E, the sRGB gamut triangle, and the inside of the locus filled with the
colours of its points (linear sRGB of xy at a fixed luminance, scaled into the cube and
sRGB-encoded for display).  Render it with `softgfx render2d`:

    scripts/chromaticity_svg.py build/softgfx > /tmp/color-xy.svg
    build/softgfx render2d /tmp/color-xy.svg -o docs/images/color-xy.png
"""
import json
import subprocess
import sys

exe = sys.argv[1] if len(sys.argv) > 1 else "build/softgfx"


def spectrum(spec):
    out = subprocess.run([exe, "spectrum", spec, "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


W, H, M = 360, 400, 30  # picture size and margin; x in [0, 0.8], y in [0, 0.9]


def px(x, y):
    return M + x / 0.8 * (W - 2 * M), H - M - y / 0.9 * (H - 2 * M)


locus = [spectrum("mono:%d" % nm)["xy"] for nm in range(380, 701, 5)]
planck = [spectrum("blackbody:%d" % t)["xy"] for t in list(range(1000, 10001, 500)) + [12000, 15000, 20000]]


def inside(p, poly):
    x, y = p
    c = False
    for i in range(len(poly)):
        (x1, y1), (x2, y2) = poly[i], poly[i - 1]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            c = not c
    return c


def encode(v):
    v = min(max(v, 0.0), 1.0)
    return 12.92 * v if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055


# XYZ → linear sRGB (IEC 61966-2-1), the matrix `softgfx spectrum` uses.
def srgb(x, y):
    X, Y, Z = x / y, 1.0, (1 - x - y) / y
    r = 3.2406 * X - 1.5372 * Y - 0.4986 * Z
    g = -0.9689 * X + 1.8758 * Y + 0.0415 * Z
    b = 0.0557 * X - 0.2040 * Y + 1.0570 * Z
    lo = min(r, g, b)
    r, g, b = r - min(lo, 0), g - min(lo, 0), b - min(lo, 0)  # desaturate into the cube
    hi = max(r, g, b)
    return "#%02x%02x%02x" % tuple(round(255 * encode(c / hi)) for c in (r, g, b))


cells = []
step = 0.01
for i in range(80):
    for j in range(90):
        cx, cy = (i + 0.5) * step, (j + 0.5) * step
        if inside((cx, cy), locus):
            x0, y0 = px(i * step, (j + 1) * step)
            x1, y1 = px((i + 1) * step, j * step)
            cells.append('<rect x="%.2f" y="%.2f" width="%.2f" height="%.2f" fill="%s"/>' %
                         (x0, y0, x1 - x0 + 0.6, y1 - y0 + 0.6, srgb(cx, cy)))


def poly(points, closed, colour, width):
    pts = " ".join("%.2f,%.2f" % px(*p) for p in points)
    tag = "polygon" if closed else "polyline"
    return '<%s points="%s" fill="none" stroke="%s" stroke-width="%g"/>' % (tag, pts, colour, width)


srgb_triangle = [(0.64, 0.33), (0.30, 0.60), (0.15, 0.06)]
marks = []
for spec, colour in (("illuminant:A", "#000000"), ("illuminant:D65", "#000000"), ("illuminant:E", "#000000")):
    x, y = px(*spectrum(spec)["xy"])
    marks.append('<circle cx="%.2f" cy="%.2f" r="3" fill="%s"/>' % (x, y, colour))
ax0, ay0 = px(0, 0)
ax1, _ = px(0.8, 0)
_, ay1 = px(0, 0.9)
axes = ['<line x1="%.2f" y1="%.2f" x2="%.2f" y2="%.2f" stroke="#808080"/>' % (ax0, ay0, ax1, ay0),
        '<line x1="%.2f" y1="%.2f" x2="%.2f" y2="%.2f" stroke="#808080"/>' % (ax0, ay0, ax0, ay1)]
for k in range(1, 9):
    tx, ty = px(k / 10, 0)
    axes.append('<line x1="%.2f" y1="%.2f" x2="%.2f" y2="%.2f" stroke="#808080"/>' % (tx, ty, tx, ty + 4))
    tx, ty = px(0, k / 10)
    axes.append('<line x1="%.2f" y1="%.2f" x2="%.2f" y2="%.2f" stroke="#808080"/>' % (tx - 4, ty, tx, ty))

print('<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d">' % (W, H))
print('<rect x="0" y="0" width="%d" height="%d" fill="#ffffff"/>' % (W, H))
print("\n".join(cells))
print("\n".join(axes))
print(poly(locus, True, "#000000", 1.5))
print(poly(srgb_triangle, True, "#404040", 1))
print(poly(planck, False, "#000000", 1))
print("\n".join(marks))
print("</svg>")
