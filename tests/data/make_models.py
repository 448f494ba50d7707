#!/usr/bin/env python3
"""Writes the small test models in this folder (made for fixel's tests; no
third-party data). Run from this folder: python3 make_models.py

- goblet.stl: ASCII STL in the style of lecture 4's TEATEST listing
  (`0.167500E+02` numbers, six significant digits), a closed goblet made by
  turning a profile around the y axis: 12 slices x 7 profile segments.
- goblet_bin.stl: the same facets as binary STL (float32).
- teatest.stl: lecture 4's two facets exactly as printed (with `Endfacet`),
  closed by `endsolid`.
- pyramid.obj: a square pyramid with a quad base, uv and normals, and
  negative indices (Wavefront OBJ).
"""
import math
import struct

PROFILE = [(0.0, 0.0), (0.9, 0.0), (0.9, 0.12), (0.25, 0.3), (0.18, 1.1), (0.8, 1.5), (1.0, 2.2), (0.0, 2.2)]
SLICES = 12


def goblet():
    facets = []
    ring = lambda r, y, k: (r * math.cos(2 * math.pi * k / SLICES), y, r * math.sin(2 * math.pi * k / SLICES))
    for (r0, y0), (r1, y1) in zip(PROFILE, PROFILE[1:]):
        for k in range(SLICES):
            a, b = ring(r0, y0, k), ring(r0, y0, k + 1)
            c, d = ring(r1, y1, k), ring(r1, y1, k + 1)
            # Counter-clockwise seen from outside (profile goes outwards/up).
            for t in ((a, c, b), (b, c, d)):
                if len({tuple(round(x, 6) for x in p) for p in t}) == 3:
                    facets.append(t)
    return facets


def normal(t):
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = t
    u, v = (bx - ax, by - ay, bz - az), (cx - ax, cy - ay, cz - az)
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    length = math.sqrt(sum(x * x for x in n)) or 1.0
    return tuple(x / length for x in n)


def e(x):
    # 0.167500E+02 style: mantissa in [0.1, 1), six digits.
    if x == 0:
        return " 0.000000E+00"
    exp = math.floor(math.log10(abs(x))) + 1
    m = x / 10 ** exp
    if round(abs(m), 6) >= 1.0:
        m, exp = m / 10, exp + 1
    return "%s%.6fE%+03d" % ("-" if m < 0 else " ", abs(m), exp)


def write_ascii(path, facets, name):
    with open(path, "w") as f:
        f.write("solid %s\n" % name)
        for i, t in enumerate(facets):
            f.write("facet normal %s\n" % " ".join(e(x) for x in normal(t)))
            f.write("  outer loop\n")
            for p in t:
                f.write("    vertex %s\n" % " ".join(e(x) for x in p))
            f.write("  endloop\n")
            f.write("Endfacet\n" if i % 5 == 4 else "endfacet\n")
        f.write("endsolid %s\n" % name)


def write_binary(path, facets):
    with open(path, "wb") as f:
        f.write(b"fixel test goblet".ljust(80, b" "))
        f.write(struct.pack("<I", len(facets)))
        for t in facets:
            f.write(struct.pack("<3f", *normal(t)))
            for p in t:
                f.write(struct.pack("<3f", *p))
            f.write(b"\0\0")


TEATEST = """solid TEATEST
facet normal  0.986544E+00  0.100166E+00  0.129220E+00
  outer loop
    vertex  0.167500E+02  0.505000E+02  0.000000E+00
    vertex  0.164599E+02  0.505000E+02  0.221480E+01
    vertex  0.166819E+02  0.483135E+02  0.221480E+01
  endloop
endfacet
facet normal  0.986495E+00  0.100374E+00  0.129434E+00
  outer loop
    vertex  0.166819E+02  0.483134E+02  0.221470E+01
    vertex  0.169653E+02  0.483840E+02  0.000000E+00
    vertex  0.167500E+02  0.505000E+02  0.000000E+00
  endloop
Endfacet
endsolid TEATEST
"""

PYRAMID = """# square pyramid: quad base (fanned), four sides, negative indices
o pyramid
v -1 0 -1
v 1 0 -1
v 1 0 1
v -1 0 1
v 0 1.5 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vt 0.5 0.5
vn 0 -1 0
s off
f 1/1/1 2/2/1 3/3/1 4/4/1
f -2/4 -3/3 -1/5
f 3/3 2/2 5/5
f 2/2 1/1 5/5
f 1/1 4/4 -1/-1
"""

if __name__ == "__main__":
    g = goblet()
    write_ascii("goblet.stl", g, "goblet")
    write_binary("goblet_bin.stl", g)
    with open("teatest.stl", "w") as f:
        f.write(TEATEST)
    with open("pyramid.obj", "w") as f:
        f.write(PYRAMID)
    print(len(g), "goblet facets")
