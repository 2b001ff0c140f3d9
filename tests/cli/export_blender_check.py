# Run inside Blender after DIR/load.py (tests/cli/export_blender.sh):
#   blender -b --python DIR/load.py --python export_blender_check.py -- AUTHOR_DIR FRAMES OUT [W H]
# Prints the water's vertex count and the frame range; for each frame in FRAMES (a,b,...)
# changes to it and prints the largest distance between Blender's vertices (the evaluated
# mesh: the Mesh Cache modifier's) and the PLY of `watercast author`, the same for the
# `velocity` attribute (-1 where the mesh has none: load.py loads it only for renders with
# motion blur on), and the frame change's time; with OUT "-" stops there (prints
# WATERCAST_DONE); otherwise renders frame FRAMES[0] with Cycles (4 spp) with motion blur off and on, and a mask
# (the water white on a transparent film), into OUT_*.png, then the water as an emitting
# checker of its UVs sharp and blurred (OUT_checker_*.png) and how well the blurred one fits
# the sharp one averaged along x (the flow's direction on screen) and along y, the
# largest difference between the velocity attribute as the blurred render starts (a render_pre
# handler after load.py's) and the PLY's, and whether the attribute is left after the render.
import os
import sys
import time

import bpy
import numpy as np

args = sys.argv[sys.argv.index("--") + 1 :]
author, frames, out = args[0], [int(f) for f in args[1].split(",")], args[2]
scene = bpy.context.scene
water = bpy.data.objects["Water"]
mesh = water.data
N = len(mesh.vertices)
print("WATERCAST_VERTICES", N, "FRAMES", scene.frame_start, scene.frame_end, flush=True)


def read_ply(path):
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    n = int([l for l in data[:end].split(b"\n") if l.startswith(b"element vertex")][0].split()[2])
    return np.frombuffer(data[end : end + 48 * n], dtype="<f4").reshape(n, 12)


def vertices():
    """The evaluated water's positions and its velocity attribute (None where it has none)."""
    ev = water.evaluated_get(bpy.context.evaluated_depsgraph_get()).data
    co = np.empty(3 * N, dtype=np.float32)
    ev.vertices.foreach_get("co", co)
    if "velocity" not in ev.attributes:
        return co.reshape(N, 3), None
    v = np.empty(3 * N, dtype=np.float32)
    ev.attributes["velocity"].data.foreach_get("vector", v)
    return co.reshape(N, 3), v.reshape(N, 3)


previous = None
for f in frames:
    t0 = time.perf_counter()
    scene.frame_set(f)
    dt = time.perf_counter() - t0
    co, vel = vertices()
    ply = read_ply(os.path.join(author, "surface.%04d.ply" % f))
    moved = 0.0 if previous is None else float(np.abs(co - previous).max())
    vel_err = -1.0 if vel is None else float(np.abs(vel - ply[:, 8:11]).max())
    print("WATERCAST_FRAME", f, "pos_err", float(np.abs(co - ply[:, 0:3]).max()), "vel_err",
          vel_err, "moved", moved, "seconds", dt, flush=True)
    previous = co


def render_checks():
    scene.frame_set(frames[0])
    scene.render.resolution_x, scene.render.resolution_y = 96, 64
    scene.cycles.samples = 4
    scene.cycles.seed = 1
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGBA"

    def render(path, blur):
        scene.render.use_motion_blur = blur
        scene.render.filepath = path
        bpy.ops.render.render(write_still=True)
        img = bpy.data.images.load(path)
        px = np.array(img.pixels[:], dtype=np.float32).reshape(img.size[1], img.size[0], 4)
        bpy.data.images.remove(img)
        return px

    ply = read_ply(os.path.join(author, "surface.%04d.ply" % frames[0]))
    seen = []

    def velocity_at_render(scene, depsgraph=None):
        a = mesh.attributes.get("velocity")
        if a is None:
            seen.append(-1.0)
            return
        v = np.empty(3 * N, dtype=np.float32)
        a.data.foreach_get("vector", v)
        seen.append(float(np.abs(v.reshape(N, 3) - ply[:, 8:11]).max()))

    bpy.app.handlers.render_pre.append(velocity_at_render)
    sharp = render(out + "_sharp.png", False)
    blurred = render(out + "_blur.png", True)
    bpy.app.handlers.render_pre.remove(velocity_at_render)
    print("WATERCAST_RENDER_VELOCITY sharp", seen[0], "blur", seen[1], "after", "velocity" in mesh.attributes,
          flush=True)
    g = lambda a, ax: float(np.abs(np.diff(a[..., :3], axis=ax)).mean())
    diff = float(np.abs(sharp[..., :3] - blurred[..., :3]).mean())
    print("WATERCAST_BLUR diff", diff, "gx", g(sharp, 1), g(blurred, 1), "gy", g(sharp, 0), g(blurred, 0),
          flush=True)

    # The mask: the water as a white emitter on a transparent film, everything else hidden.
    for o in scene.objects:
        if o.type == "MESH" and o.name != "Water":
            o.hide_render = True
        if o.type == "EMPTY":
            for c in o.children:
                c.hide_render = True
    mat = bpy.data.materials.new("Mask")
    mat.use_nodes = True
    nt = mat.node_tree
    em = nt.nodes.new("ShaderNodeEmission")
    nt.links.new(em.outputs["Emission"], nt.nodes["Material Output"].inputs["Surface"])
    water.data.materials[0] = mat
    scene.render.film_transparent = True
    scene.render.use_motion_blur = False
    scene.render.resolution_x, scene.render.resolution_y = args[3:5] and (int(args[3]), int(args[4])) or (96, 64)
    scene.render.filepath = out + "_mask.png"
    bpy.ops.render.render(write_still=True)
    # Which smear of the sharp frame the blurred one is. A pair of renders with the water an
    # emitting checker of its UVs (st: they move with the vertices as the velocity attribute
    # moves them over the shutter) and nothing else (the mask's set-up), free of the shading's
    # Monte Carlo noise; over the water (the mask, shrunk by 4 px: no edge in it), the mean
    # |blurred - S_a,L| for S_a,L the sharp frame averaged over L pixels along axis a (L = 1:
    # the sharp frame itself), the best L per axis. The blur is along the flow (x on screen)
    # where the smear along x fits better than any across it and better than none.
    if scene.render.resolution_x == 96:
        img = bpy.data.images.load(out + "_mask.png")
        m = np.array(img.pixels[:], dtype=np.float32).reshape(img.size[1], img.size[0], 4)[..., 3] > 0.5
        bpy.data.images.remove(img)
        inner = m.copy()
        for d in range(1, 5):
            for ax in (0, 1):
                inner &= np.roll(m, d, axis=ax) & np.roll(m, -d, axis=ax)
        uv = nt.nodes.new("ShaderNodeUVMap")
        uv.uv_map = "st"
        checker = nt.nodes.new("ShaderNodeTexChecker")
        checker.inputs["Scale"].default_value = 6.0
        checker.inputs["Color1"].default_value = (1, 1, 1, 1)
        checker.inputs["Color2"].default_value = (0, 0, 0, 1)
        nt.links.new(uv.outputs["UV"], checker.inputs["Vector"])
        nt.links.new(checker.outputs["Color"], em.inputs["Color"])
        scene.cycles.samples = 32
        c_sharp = render(out + "_checker_sharp.png", False)
        c_blur = render(out + "_checker_blur.png", True)

        def smear(a, ax, n):
            acc = np.zeros_like(a)
            for k in range(n):
                acc += np.roll(a, k - n // 2, axis=ax)
            return acc / n

        def fit(ax):
            errs = [float(np.abs(c_blur[..., :3] - smear(c_sharp[..., :3], ax, n))[inner].mean())
                    for n in range(1, 12)]
            best = int(np.argmin(errs))
            return errs[best], best + 1, errs[0]

        ex, lx, e1 = fit(1)
        ey, ly, _ = fit(0)
        print("WATERCAST_BLUR_FIT pixels", int(inner.sum()), "x", ex, lx, "y", ey, ly, "none", e1, flush=True)
    print("WATERCAST_DONE", flush=True)


if out != "-":
    render_checks()
else:
    print("WATERCAST_DONE", flush=True)
