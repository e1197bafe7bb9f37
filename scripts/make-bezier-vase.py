#!/usr/bin/env python3
"""Writes scenes/bezier-vase.s3d: a closed body of revolution made of 32 bicubic Bezier
patches (8 around x 4 up), the top and bottom rows collapsed onto the axis (poles), like the
classic teapot's lid and bottom. Usage: make-bezier-vase.py [--copies N] > FILE. With --copies, N vases on a square grid
2.4 apart and no camera (readers frame the scene): the scale benchmarks' scenes."""
import math
import sys

copies = int(sys.argv[sys.argv.index("--copies") + 1]) if "--copies" in sys.argv else 0
columns = math.ceil(math.sqrt(copies)) if copies else 1
offsets = [(2.4 * (c % columns), 2.4 * (c // columns)) for c in range(copies)] or [(0, 0)]

# The profile (r, z): four cubic Bezier segments joined with C1 continuity, from the bottom
# pole to the top pole; both poles have horizontal tangents, so the surface is smooth there.
profile = [(0, 0), (0.6, 0), (1.0, 0.05), (1.0, 0.3),
           (1.0, 0.55), (0.5, 0.8), (0.45, 1.2),
           (0.4, 1.6), (0.9, 1.9), (0.9, 2.2),
           (0.9, 2.4), (0.3, 2.5), (0, 2.5)]

SEGMENTS = 8  # around the axis, 45 degrees each, each a cubic approximation of its arc
k = 4.0 / 3.0 * math.tan(math.pi / SEGMENTS / 2)

def arc(s):
    """Control points of the unit circle's cubic approximation from angle s to s + step."""
    a0, a1 = 2 * math.pi * s / SEGMENTS, 2 * math.pi * (s + 1) / SEGMENTS
    p0 = (math.cos(a0), math.sin(a0))
    p3 = (math.cos(a1), math.sin(a1))
    p1 = (p0[0] - k * p0[1], p0[1] + k * p0[0])
    p2 = (p3[0] + k * p3[1], p3[1] - k * p3[0])
    return [p0, p1, p2, p3]

def fmt(x):
    return f"{x:.10g}" if abs(x) > 1e-15 else "0"

print("# Patchwork s3d: a vase of 32 bicubic Bezier patches (8 around x 4 up) with collapsed")
print("# edges at both poles; written by scripts/make-bezier-vase.py.")
print("a 0.1 0.1 0.1")
if not copies:
    print("C 26 0 0\nv 4.2 -5.6 3.4\nv 0 0 1.2\nv 0 0 1\nE 0 0 0")
print("l 5 -6 9 0.9 0.9 0.9")
print("l -6 -3 5 0.3 0.3 0.35")
print("d 0.25 0.5 0.75\ns 0.6 0.6 0.6\ng 60 0 0")
for copy, (ox, oy) in enumerate(offsets):
    for band in range(4):
        rows = profile[3 * band:3 * band + 4]
        for s in range(SEGMENTS):
            circle = arc(s)
            prefix = f"Vase {copy} " if copies else "Vase "
            print(f"#@name {prefix}band {band} segment {s}")
            print("T 3 3 0\nk 0 0 0 0 0 1 1 1 1\nk 1 0 0 0 0 1 1 1 1")
            for r, z in rows:           # v: up the profile
                for cx, cy in circle:   # u: around the axis (fastest)
                    print(f"v {fmt(ox + r * cx)} {fmt(oy + r * cy)} {fmt(z)}")
            print("E 0 0 0")
