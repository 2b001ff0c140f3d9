#!/usr/bin/env python3
"""The sun of an equirectangular HDRI: the direction of its brightest region, in the renderer's
mapping (render/light_hdri.cpp, Blender's): the image's top row is the zenith (+z), its centre
column looks along +x, u growing clockwise seen from above; phi = (0.5 - u) 2 pi + rotation,
theta = pi (row + 0.5) / height.

Usage: sun_direction.py IMAGE.exr [ROTATION_DEG]
Prints the sun's pixel, its azimuth (degrees from +x towards +y) and elevation, and the
`lights[].direction` of a sun light placed there (the way its light travels: towards the ground).

Method: the image is read as linear RGB through oiiotool (PFM), its luminance
(0.2126 R + 0.7152 G + 0.0722 B) box-filtered over 9 x 9 texels (about 3 degrees); the sun is
the luminance-weighted centroid of the texels within 16 texels of the filtered maximum whose
own luminance is at least half the largest there (the disc and its halo's core, not the sky);
its irradiance is the sum of those texels' luminance times their solid angle.
"""
import math
import os
import subprocess
import sys


def read_luminance(image):
    """(width, height, rows of luminance, top row first) from oiiotool --dumpdata."""
    out = subprocess.run(["oiiotool", "--dumpdata", image], check=True, capture_output=True,
                         text=True).stdout.splitlines()
    head = out[0].split(":")[-1].split(",")[0].split("x")
    w, h = int(head[0]), int(head[1])
    rows = [[0.0] * w for _ in range(h)]
    for line in out[1:]:
        if "Pixel (" not in line:
            continue
        xy, vals = line.split("):")
        x, y = map(int, xy.split("(")[1].split(","))
        c = [float(v) for v in vals.split()]
        rows[y][x] = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]
    return w, h, rows


def main():
    image = sys.argv[1]
    rotation = float(sys.argv[2]) if len(sys.argv) > 2 else 0.0
    w, h, lum = read_luminance(image)
    r = 4
    # Box filter: rows then columns (x wraps, y clamps).
    rowsum = [[sum(row[(x + k) % w] for k in range(-r, r + 1)) for x in range(w)] for row in lum]
    best, bx, by = -1.0, 0, 0
    for y in range(h):
        for x in range(w):
            s = sum(rowsum[min(max(y + k, 0), h - 1)][x] for k in range(-r, r + 1))
            if s > best:
                best, bx, by = s, x, y
    R = 16
    near = [(x % w, y) for y in range(max(0, by - R), min(h, by + R + 1))
            for x in range(bx - R, bx + R + 1)]
    peak = max(lum[y][x] for x, y in near)
    sw = sx = sy = irr = 0.0
    for x, y in near:
        l = lum[y][x]
        if l >= 0.5 * peak:
            dx = (x - bx + w // 2) % w - w // 2  # unwrapped offset from the maximum
            sw += l
            sx += l * (bx + dx)
            sy += l * y
            # the texel's solid angle: (2 pi / w) (pi / h) sin(theta)
            irr += l * (2 * math.pi / w) * (math.pi / h) * math.sin(math.pi * (y + 0.5) / h)
    cx, cy = sx / sw, sy / sw
    u = (cx + 0.5) / w
    theta = math.pi * (cy + 0.5) / h
    phi = (0.5 - u) * 2 * math.pi + math.radians(rotation)
    d = (math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta))
    az = math.degrees(math.atan2(d[1], d[0]))
    el = 90 - math.degrees(theta)
    print("%s: sun at texel (%.1f, %.1f) of %dx%d, peak luminance %.4g; azimuth %.1f deg, "
          "elevation %.1f deg (hdri_rotation %g); irradiance of that region %.3g; sun light "
          "direction [%.3f, %.3f, %.3f]"
          % (os.path.basename(image), cx, cy, w, h, peak, az, el, rotation, irr, -d[0], -d[1],
             -d[2]))


main()
