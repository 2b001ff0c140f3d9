# Region means of another renderer's image against watercast's (tests/cli/export_compare.sh,
# docs/export.md "Comparison"), run in Blender's Python (numpy, EXR/PNG readers):
#   blender -b --factory-startup --python export_compare.py -- WC_BEAUTY WC_AOV OTHER LABEL TOL K [EXPECT]
# WC_BEAUTY: watercast's beauty (R G B), WC_AOV: its first-hit albedo as R G B and Z as A
# (oiiotool splits them from the render's EXR), OTHER: the other renderer's linear image.
# Regions from the AOVs: water (albedo 1, the dielectric's), ground (albedo the ground's
# colour, seen directly), sky (nothing hit: Z 1e9 or more), objects (an object's albedo,
# within 0.03); a pixel counts only
# when its 3x3 neighbourhood is of its region (the renderers' pixel filters differ at edges).
# Per region and channel it prints both means, their relative difference and the noise
# allowance: TOL (relative) + K standard errors of the difference of the two means (each
# image's pixel standard deviation over the region / sqrt(pixels), an upper bound of the
# Monte Carlo error of a mean since it includes the region's own variation). A channel of a
# region passes when |other - watercast| <= TOL x watercast + K x SE. EXPECT "region=v,tol"
# (e.g. water=1,0.02) also checks watercast's and the other's means against v within tol
# (relative). A scene with set pieces: "objects=R,G,B[/R,G,B...]" gives the objects' albedos
# (each within 0.03) and "set" makes every other opaque pixel (not water, sky, ground or an
# object: the set pieces' textured albedo) the region `set`.
# Prints WATERCAST_COMPARE lines and WATERCAST_COMPARE_RESULT PASS|FAIL.
import sys

import bpy
import numpy as np

args = sys.argv[sys.argv.index("--") + 1 :]
wc_path, aov_path, other_path, label = args[0], args[1], args[2], args[3]
tol, k = float(args[4]), float(args[5])
expect = {}
object_albedos, with_set = None, False
for e in args[6:]:
    if e == "set":
        with_set = True
        continue
    if e.startswith("objects="):
        object_albedos = [[float(x) for x in c.split(",")] for c in e[8:].split("/") if c]
        continue
    name, v = e.split("=")
    value, t = v.split(",")
    expect[name] = (float(value), float(t))


def load(path):
    img = bpy.data.images.load(path)
    img.colorspace_settings.name = "Non-Color" if path.endswith(".exr") else img.colorspace_settings.name
    w, h = img.size
    px = np.array(img.pixels[:], dtype=np.float64).reshape(h, w, img.channels)
    bpy.data.images.remove(img)
    return px


wc, aov, other = load(wc_path), load(aov_path), load(other_path)
if other.shape[:2] != wc.shape[:2]:
    print("WATERCAST_COMPARE_RESULT FAIL sizes", wc.shape, other.shape, flush=True)
    sys.exit(0)
albedo, z = aov[..., :3], aov[..., 3]
ground = None
# Classes: 0 sky, 1 water, 2 ground, 3 object; -1 an albedo between (an edge pixel).
cls = np.full(z.shape, 3, dtype=int)
cls[np.all(np.abs(albedo - 1) < 0.01, axis=-1)] = 1
cls[(z > 1e9) | ~np.isfinite(z)] = 0
ground_color = [float(x) for x in label.split(":")[1].split(",")] if ":" in label else None
if ground_color is not None:
    cls[np.all(np.abs(albedo - np.array(ground_color)) < 0.01, axis=-1) & (cls != 0)] = 2
# An object's albedo is one of few values (its MTL's); a pixel whose mean albedo is more than
# 0.03 from every value that at least 5% of the object pixels share is an edge (a mix).
obj = cls == 3
if object_albedos is not None:  # the objects' albedos given: the rest is the set (or edges)
    ok = np.zeros(z.shape, dtype=bool)
    for v in object_albedos:
        ok |= np.all(np.abs(albedo - np.array(v)) < 0.03, axis=-1)
    cls[obj & ~ok] = 4 if with_set else -1
elif obj.any():
    vals, counts = np.unique(np.round(albedo[obj], 2), axis=0, return_counts=True)
    main = vals[counts >= max(3, 0.05 * counts.sum())]
    ok = np.zeros(z.shape, dtype=bool)
    for v in main:
        ok |= np.all(np.abs(albedo - v) < 0.03, axis=-1)
    cls[obj & ~ok] = -1
h, w = cls.shape
inner = np.zeros_like(cls, dtype=bool)
inner[1:-1, 1:-1] = True
for dy in (-1, 0, 1):
    for dx in (-1, 0, 1):
        inner[1:-1, 1:-1] &= cls[1 + dy : h - 1 + dy, 1 + dx : w - 1 + dx] == cls[1:-1, 1:-1]
names = {0: "sky", 1: "water", 2: "ground", 3: "objects", 4: "set"}
passed = True
for c, name in names.items():
    m = inner & (cls == c)
    n = int(m.sum())
    if n < 4:
        continue
    a, b = wc[m][:, :3], other[m][:, :3]
    ma, mb = a.mean(axis=0), b.mean(axis=0)
    se = np.sqrt(a.var(axis=0) / n + b.var(axis=0) / n)
    allow = tol * np.abs(ma) + k * se
    good = np.abs(mb - ma) <= allow
    if name in expect:
        v, t = expect[name]
        good &= (np.abs(ma - v) <= t * v) & (np.abs(mb - v) <= t * v)
    passed &= bool(good.all())
    rel = (mb - ma) / np.maximum(np.abs(ma), 1e-9)
    print("WATERCAST_COMPARE", label.split(":")[0], name, "pixels", n,
          "watercast", " ".join("%.4f" % x for x in ma), "other", " ".join("%.4f" % x for x in mb),
          "rel", " ".join("%+.3f" % x for x in rel), "allowed", " ".join("%.4f" % x for x in allow),
          "ok" if good.all() else "FAIL", flush=True)
print("WATERCAST_COMPARE_RESULT", "PASS" if passed else "FAIL", flush=True)
