# Run inside Blender after DIR/load.py (tests/cli/export_blender_surfaces.sh):
#   blender -b --python DIR/load.py --python export_blender_surfaces_check.py -- AUTHOR_DIR NAMES FRAMES OUT [SAVE]
# NAMES (a,b,...): the scene's surfaces. Prints, for each, the water object of that name (its
# vertex count, or -1 where there is none), and the floating "duck"'s imported meshes and
# keyframed frames; for each frame in FRAMES changes to it and prints
# per surface the largest distance between the evaluated mesh's vertices (the Mesh Cache
# modifier's) and AUTHOR_DIR/surface.NAME.####.ply, and whether it has a velocity attribute;
# then renders frame FRAMES[0] with Cycles (the scene's own settings: motion blur on;
# 192x128, 4 spp, film transparent, the models hidden so that only the water can be opaque)
# into OUT, and prints per surface the largest difference between its velocity attribute as
# the render starts (a render_pre handler after load.py's) and the PLY's velocities (-1:
# none), whether the attribute is left after the render, and the render's mean alpha over the
# pixels inside its projected triangles (a pixel from their edge and from any other
# surface's); last, the mean alpha two pixels or more away from every surface. With SAVE,
# saves the scene there as a .blend.
import os
import sys
import time

import bpy
import mathutils
import numpy as np
from bpy_extras.object_utils import world_to_camera_view

args = sys.argv[sys.argv.index("--") + 1 :]
author, names, frames, out = args[0], args[1].split(","), [int(f) for f in args[2].split(",")], args[3]
scene = bpy.context.scene


def read_ply(name, f):
    with open(os.path.join(author, "surface.%s.%04d.ply" % (name, f)), "rb") as fh:
        data = fh.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    n = int([l for l in data[:end].split(b"\n") if l.startswith(b"element vertex")][0].split()[2])
    return np.frombuffer(data[end : end + 48 * n], dtype="<f4").reshape(n, 12)


water = {}
for name in names:
    obj = bpy.data.objects.get(name)
    ok = obj is not None and obj.type == "MESH" and "WaterCache" in obj.modifiers
    print("WATERCAST_OBJECT", name, len(obj.data.vertices) if ok else -1, flush=True)
    if ok:
        water[name] = obj

# The floating model: its root (an empty) with its imported meshes, keyframed each frame.
duck = bpy.data.objects.get("duck")
keys = sorted({int(k.co[0]) for c in duck.animation_data.action.fcurves for k in c.keyframe_points}) \
    if duck is not None and duck.animation_data and duck.animation_data.action else []
print("WATERCAST_MODEL duck children", len(duck.children) if duck else -1, "keyframes",
      ",".join(map(str, keys)) or "-", flush=True)


def evaluated(obj):
    """The evaluated object's positions and its velocity attribute (None where it has none)."""
    ev = obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
    n = len(ev.vertices)
    co = np.empty(3 * n, dtype=np.float32)
    ev.vertices.foreach_get("co", co)
    if "velocity" not in ev.attributes:
        return co.reshape(n, 3), None
    v = np.empty(3 * n, dtype=np.float32)
    ev.attributes["velocity"].data.foreach_get("vector", v)
    return co.reshape(n, 3), v.reshape(n, 3)


for f in frames:
    t0 = time.perf_counter()
    scene.frame_set(f)
    dt = time.perf_counter() - t0
    for name, obj in water.items():
        co, vel = evaluated(obj)
        ply = read_ply(name, f)
        err = float(np.abs(co - ply[:, 0:3]).max()) if co.shape == ply[:, 0:3].shape else 1e9
        print("WATERCAST_FRAME", f, name, "pos_err", err, "velocity", vel is not None, "seconds", dt, flush=True)

scene.frame_set(frames[0])
W, H = 192, 128
scene.render.resolution_x, scene.render.resolution_y = W, H
scene.cycles.samples = 4
scene.cycles.seed = 1
scene.render.film_transparent = True
scene.render.image_settings.file_format = "PNG"
scene.render.image_settings.color_mode = "RGBA"
water_names = set(water)
for o in scene.objects:
    if o.type == "MESH" and o.name not in water_names:
        o.hide_render = True

seen = {}


def velocity_at_render(scene, depsgraph=None):
    for name, obj in water.items():
        a = obj.data.attributes.get("velocity")
        if a is None:
            seen[name] = -1.0
            continue
        n = len(obj.data.vertices)
        v = np.empty(3 * n, dtype=np.float32)
        a.data.foreach_get("vector", v)
        seen[name] = float(np.abs(v.reshape(n, 3) - read_ply(name, frames[0])[:, 8:11]).max())


def footprint(obj):
    """The pixels (rows from the bottom, as Blender stores images) whose centres lie inside the
    camera projection of one of the object's evaluated triangles."""
    ev = obj.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
    co, _ = evaluated(obj)
    tri = np.empty(len(ev.loops), dtype=np.int32)
    ev.loops.foreach_get("vertex_index", tri)
    xy = np.array([world_to_camera_view(scene, scene.camera, obj.matrix_world @ mathutils.Vector(p))[:2]
                   for p in co]) * (W, H)
    mask = np.zeros((H, W), dtype=bool)
    for a, b, c in xy[tri.reshape(-1, 3)]:
        x0, x1 = max(int(np.floor(min(a[0], b[0], c[0]))), 0), min(int(np.ceil(max(a[0], b[0], c[0]))), W)
        y0, y1 = max(int(np.floor(min(a[1], b[1], c[1]))), 0), min(int(np.ceil(max(a[1], b[1], c[1]))), H)
        if x0 >= x1 or y0 >= y1:
            continue
        px, py = np.meshgrid(np.arange(x0, x1) + 0.5, np.arange(y0, y1) + 0.5)
        e = lambda p, q: (q[0] - p[0]) * (py - p[1]) - (q[1] - p[1]) * (px - p[0])
        e0, e1, e2 = e(a, b), e(b, c), e(c, a)
        inside = ((e0 >= 0) & (e1 >= 0) & (e2 >= 0)) | ((e0 <= 0) & (e1 <= 0) & (e2 <= 0))
        mask[y0:y1, x0:x1] |= inside
    return mask


def grow(m, r):
    """m dilated by r pixels (a square)."""
    out = m.copy()
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            out |= np.roll(np.roll(m, dy, axis=0), dx, axis=1)
    return out


hits = {name: footprint(obj) for name, obj in water.items()}

bpy.app.handlers.render_pre.append(velocity_at_render)
scene.render.filepath = out
bpy.ops.render.render(write_still=True)
bpy.app.handlers.render_pre.remove(velocity_at_render)
img = bpy.data.images.load(out)
alpha = np.array(img.pixels[:], dtype=np.float32).reshape(H, W, 4)[..., 3]
anywhere = np.zeros((H, W), dtype=bool)
for m in hits.values():
    anywhere |= m
near = grow(anywhere, 2)
for name, m in hits.items():
    # Inside this surface's footprint, one pixel away from its edge and from every other's.
    only = ~grow(~m, 1)
    for other, mo in hits.items():
        if other != name:
            only &= ~grow(mo, 1)
    print("WATERCAST_RENDER", name, "velocity_err", seen.get(name, -1.0), "after",
          "velocity" in water[name].data.attributes, "pixels", int(only.sum()), "alpha",
          float(alpha[only].mean()) if only.any() else -1.0, flush=True)
print("WATERCAST_BACKGROUND pixels", int((~near).sum()), "alpha", float(alpha[~near].mean()), flush=True)
if len(args) > 4:  # SAVE: the scene (as load.py built it, render settings aside) as a .blend
    bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args[4]))
print("WATERCAST_DONE", flush=True)
