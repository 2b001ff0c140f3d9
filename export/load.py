# Builds the exported watercast scene in Blender (docs/export.md "Blender"), and renders it:
#   blender -b --python load.py [-- OPTIONS]
# OPTIONS (after `--`; `blender -b --python load.py -- --help` lists them):
#   --frames A-B        the scene's frame range (default: every exported frame)
#   --resolution WxH    the render size (default: the scene's render.resolution)
#   --samples N         samples per pixel (default: the scene's render.spp)
#   --output PATTERN    render the frames to PATTERN (#### is the frame number; without it the
#                       frame number goes before the extension, except for --render-frame,
#                       which writes PATTERN as given); the extension picks the
#                       format: .exr linear float RGBA (watercast's channel names R G B A),
#                       .png 8-bit RGBA through the view transform
#   --render-frame N    with --output: render frame N only
#   --save FILE.blend   save the built scene
# Reads blender.json and, per water surface it lists (`surfaces`: one object each, "Water" in a
# one-surface scene, else named after the surface), its topology file, point cache and
# per-frame files beside this file (topology.bin, water.pc2, water.####.bin; several surfaces:
# topology.NAME.bin, water.NAME.pc2, water.NAME.####.bin). Each water mesh keeps one topology
# (and its UVs) as written once; a Mesh Cache modifier moves its vertices to the frame's
# positions from its point cache (linearly between frames at subframes, so Cycles' motion blur
# follows the deformation), which leaves the mesh data unchanged and makes a frame change
# cheap. With motion blur on, a render_pre handler loads the rendered frame's velocities
# (numpy) into each water mesh's `velocity` point attribute, along which Cycles blurs, and a
# render_post handler removes them again (a full mesh update at each, at render time only).
# The materials, world, lighting and render settings follow watercast's renderer: they are
# built by watercast_look.py beside this file (docs/rendering.md; what Cycles cannot carry is
# listed in docs/export.md).
import argparse
import json
import math
import os
import sys

import bpy
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import watercast_look as look  # noqa: E402  (beside this file)


def manifest():
    with open(os.path.join(HERE, "blender.json")) as f:
        return json.load(f)


M = manifest()
SURFACES = M["surfaces"]


def frame_file(s, t):
    """Surface s's water.####.bin (positions then velocities) of frame t."""
    return os.path.join(HERE, s["positions"].replace("####", "%04d" % t))


def water_meshes():
    """(surface, mesh) for each water mesh load.py built (tagged with its surface's index, so
    a renamed object or a saved .blend still finds it)."""
    for mesh in bpy.data.meshes:
        k = mesh.get("watercast_surface")
        if k is not None and 0 <= k < len(SURFACES) and len(mesh.vertices) == SURFACES[k]["vertices"]:
            yield SURFACES[k], mesh


def load_velocity(s, mesh, time):
    """Surface s's exported velocities of the frame nearest `time` (frames; fractional where
    Cycles' motion blur evaluates subframes) into the mesh's `velocity` point attribute."""
    n = s["vertices"]
    t = min(max(int(math.floor(time + 0.5)), M["frames"][0]), M["frames"][1])
    data = np.fromfile(frame_file(s, t), dtype="<f4")
    if data.size != 6 * n:
        raise RuntimeError("%s: expected %d floats" % (frame_file(s, t), 6 * n))
    if "velocity" not in mesh.attributes:
        mesh.attributes.new("velocity", "FLOAT_VECTOR", "POINT")
    mesh.attributes["velocity"].data.foreach_set("vector", data[3 * n :])
    mesh.update()


@bpy.app.handlers.persistent
def watercast_render_pre(scene, depsgraph=None):
    """Before each rendered frame (a still or every frame of an animation), with motion blur on:
    each water surface's velocities of the frame into its `velocity` attribute, along which
    Cycles blurs (the modifier's deformation alone moves the grid's vertices only up and down).
    Cycles' motion steps re-evaluate the scene at subframes, whose nearest frame is the rendered
    one, so the attribute stays right for the whole shutter."""
    if scene.render.use_motion_blur:
        for s, mesh in water_meshes():
            load_velocity(s, mesh, scene.frame_current + scene.frame_subframe)


@bpy.app.handlers.persistent
def watercast_render_post(scene, depsgraph=None):
    """After a rendered frame: no velocity attribute, so a frame change never writes the meshes
    (positions come from the Mesh Cache modifiers) and no stale velocities remain."""
    for _, mesh in water_meshes():
        if "velocity" in mesh.attributes:
            mesh.attributes.remove(mesh.attributes["velocity"])
            mesh.update()


def register_handlers():
    h = bpy.app.handlers
    for handlers, f in ((h.render_pre, watercast_render_pre), (h.render_post, watercast_render_post),
                        (h.render_cancel, watercast_render_post)):
        if f not in handlers:
            handlers.append(f)


def build_water(scene, k):
    """Surface k's object: its mesh (topology, UVs, the first frame's positions) deformed by a
    Mesh Cache modifier from its point cache, with its own material and foam."""
    s = SURFACES[k]
    n, f = s["vertices"], s["triangles"]
    path = os.path.join(HERE, s["topology"])
    topo = np.fromfile(path, dtype="<i4", count=3 * f)
    uv = np.fromfile(path, dtype="<f4", offset=12 * f)
    if topo.size != 3 * f or uv.size != 2 * n:
        raise RuntimeError("%s: expected %d triangles and %d (s,t)" % (path, f, n))
    uv = uv.reshape(n, 2)
    mesh = bpy.data.meshes.new(s["object"])
    mesh.vertices.add(n)
    mesh.loops.add(3 * f)
    mesh.polygons.add(f)
    mesh.loops.foreach_set("vertex_index", topo)
    mesh.polygons.foreach_set("loop_start", np.arange(0, 3 * f, 3, dtype=np.int32))
    mesh.polygons.foreach_set("loop_total", np.full(f, 3, dtype=np.int32))
    mesh.polygons.foreach_set("use_smooth", np.ones(f, dtype=bool))
    layer = mesh.uv_layers.new(name="st")
    layer.data.foreach_set("uv", uv[topo].ravel())
    # The first frame's positions as the rest shape (what the modifier replaces).
    co = np.fromfile(frame_file(s, M["frames"][0]), dtype="<f4", count=3 * n)
    if co.size != 3 * n:
        raise RuntimeError("%s: expected %d floats" % (frame_file(s, M["frames"][0]), 3 * n))
    mesh.vertices.foreach_set("co", co)
    mesh.validate()
    mesh["watercast_surface"] = k
    obj = bpy.data.objects.new(s["object"], mesh)
    scene.collection.objects.link(obj)
    # Frame k of the cache is scene frame first + k (the modifier reads sample
    # frame_scale * frame - frame_start, in the cache's own axes: +y forward, +z up = ours).
    cache = obj.modifiers.new("WaterCache", "MESH_CACHE")
    cache.cache_format = "PC2"
    cache.filepath = os.path.join(HERE, s["cache"])
    cache.time_mode = "FRAME"
    cache.play_mode = "SCENE"
    cache.frame_start = M["frames"][0]
    cache.frame_scale = 1.0
    cache.interpolation = "LINEAR"
    cache.forward_axis = "POS_Y"
    cache.up_axis = "POS_Z"
    obj.data.materials.append(look.water_material(M, s, HERE))
    return obj


def build_camera(scene):
    c = M["camera"]
    cam = bpy.data.cameras.new("Camera")
    cam.sensor_fit = "VERTICAL"
    cam.angle_y = math.radians(c["fov"])
    cam.clip_start = 0.01
    cam.clip_end = 10000
    if c["aperture"] > 0:
        cam.dof.use_dof = True
        cam.dof.focus_distance = c["focus_distance"]
        cam.dof.aperture_fstop = cam.lens / (2000 * c["aperture"])
    obj = bpy.data.objects.new("Camera", cam)
    scene.collection.objects.link(obj)
    # Blender's camera looks along its -z with +y up.
    import mathutils
    pos = mathutils.Vector(c["position"])
    fwd = (mathutils.Vector(c["look_at"]) - pos).normalized()
    right = fwd.cross(mathutils.Vector(c["up"])).normalized()
    up = right.cross(fwd)
    rot = mathutils.Matrix((right, up, -fwd)).transposed()
    obj.matrix_world = mathutils.Matrix.Translation(pos) @ rot.to_4x4()
    scene.camera = obj


def build_lights(scene):
    import mathutils
    for k, l in enumerate(M["lights"]):
        if l["type"] == "sun":
            data = bpy.data.lights.new("Sun%d" % k, "SUN")
            data.angle = math.radians(l["angle"])
            data.energy = l["intensity"]
            obj = bpy.data.objects.new("Sun%d" % k, data)
            # A sun shines along its -z.
            d = mathutils.Vector(l["direction"]).normalized()
            obj.rotation_euler = (-d).to_track_quat("Z", "Y").to_euler()
        else:
            data = bpy.data.lights.new("Point%d" % k, "POINT")
            data.energy = l["intensity"] * 4 * math.pi
            data.shadow_soft_size = 0
            obj = bpy.data.objects.new("Point%d" % k, data)
            obj.location = l["position"]
        data.color = l["color"]
        scene.collection.objects.link(obj)


def import_model(scene, path, name):
    """The OBJ file in its own axes (+z up, +x forward: the file's coordinates are world
    axes, Blender's own, so the import is the identity) under an empty named `name` (made
    first, so that it keeps the name when the file's own object has the same one)."""
    root = bpy.data.objects.new(name, None)
    scene.collection.objects.link(root)
    before = set(bpy.data.objects)
    if bpy.app.version >= (3, 6, 0):
        bpy.ops.wm.obj_import(filepath=path, forward_axis="Y", up_axis="Z")
    else:
        bpy.ops.import_scene.obj(filepath=path, axis_forward="Y", axis_up="Z")
    imported = set(bpy.data.objects) - before
    for p in imported:
        p.parent = root
    return root, imported


def build_set(scene):
    for k, it in enumerate(M["set"]):
        # A relative path (the set pieces' set.obj) is in this folder.
        root, parts = import_model(scene, os.path.join(HERE, it["model"]), "Set%d" % k)
        look.lambertian_materials(parts, it.get("material"))
        root.location = it["position"]
        root.rotation_mode = "XYZ"
        root.rotation_euler = [math.radians(a) for a in it["rotation"]]
        root.scale = (it["scale"],) * 3


def build_objects(scene):
    for o in M["objects"]:
        root, parts = import_model(scene, o["model"], o["name"])
        look.lambertian_materials(parts)
        root.rotation_mode = "QUATERNION"
        root.scale = (o["scale"],) * 3
        for fr in o["frames"]:
            root.location = fr["position"]
            root.rotation_quaternion = fr["rotation"]
            root.keyframe_insert("location", frame=fr["frame"])
            root.keyframe_insert("rotation_quaternion", frame=fr["frame"])


def build():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    fps = M["fps"]
    scene.render.fps = max(1, round(fps))
    scene.render.fps_base = scene.render.fps / fps
    scene.frame_start, scene.frame_end = M["frames"]
    scene.frame_current = M["frames"][0]
    look.render_settings(scene, M["render"])
    # The water first, so that its objects get their names before any other object takes one.
    for k in range(len(SURFACES)):
        build_water(scene, k)
    build_camera(scene)
    build_lights(scene)
    look.build_world(M, scene)
    if M["render"]["caustics"] == "off":
        look.caustics_off_lighting(scene)
    look.build_ground(M, scene)
    build_set(scene)
    build_objects(scene)
    # The handler, saved with a .blend as a registered text block (Run Python Scripts must be
    # allowed when the .blend is opened).
    text = bpy.data.texts.new("watercast_handler.py")
    text.write("import bpy, runpy\nrunpy.run_path(%r, run_name='watercast_handler')\n" % os.path.abspath(__file__))
    text.use_module = True
    register_handlers()
    scene.frame_set(M["frames"][0])
    return scene


def fail(message):
    """One line naming the option, and exit status 2 (nothing is rendered or saved)."""
    print("load.py: error: " + message, file=sys.stderr, flush=True)
    sys.exit(2)


def parse_args(argv):
    p = argparse.ArgumentParser(prog="blender -b --python load.py --", allow_abbrev=False,
                                description="Builds (and renders) the exported watercast scene.")
    p.add_argument("--frames", help="A-B: the frame range (default: every exported frame)")
    p.add_argument("--resolution", help="WxH: the render size")
    p.add_argument("--samples", type=int, help="samples per pixel")
    p.add_argument("--output", help="render to PATTERN (.exr linear RGBA, .png 8-bit RGBA; #### the frame)")
    p.add_argument("--render-frame", type=int, help="with --output: render this frame only")
    p.add_argument("--save", help="save the scene as FILE.blend")
    # Unknown options and words are left to a script run after this one (blender -b --python
    # load.py --python other.py -- ... gives both the same arguments; ../shared interfaces:
    # "Unknown options after -- are left to later scripts"); no abbreviations, so that a later
    # script's --sample is not taken for --samples.
    a, _ = p.parse_known_args(argv)
    first, last = M["frames"]
    if a.frames is not None:
        try:
            lo, _, hi = a.frames.partition("-")
            a.frames = (int(lo), int(hi or lo))
        except ValueError:
            fail("--frames: expected A-B, got '%s'" % a.frames)
        if not (first <= a.frames[0] <= a.frames[1] <= last):
            fail("--frames: %d-%d is outside the exported frames %d-%d" % (a.frames + (first, last)))
    if a.render_frame is not None and not (first <= a.render_frame <= last):
        fail("--render-frame: %d is outside the exported frames %d-%d" % (a.render_frame, first, last))
    if a.render_frame is not None and a.output is None:
        fail("--render-frame: needs --output")
    if a.resolution is not None:
        try:
            w, h = (int(x) for x in a.resolution.lower().split("x"))
            if w < 1 or h < 1 or w > 16384 or h > 16384:
                raise ValueError
            a.resolution = (w, h)
        except ValueError:
            fail("--resolution: expected WxH (1..16384 each), got '%s'" % a.resolution)
    if a.samples is not None and a.samples < 1:
        fail("--samples: expected a positive count, got %d" % a.samples)
    if a.output is not None:
        ext = os.path.splitext(a.output)[1].lower()
        if ext not in (".exr", ".png"):
            fail("--output: '%s': the extension must be .exr or .png" % a.output)
    if a.save is not None and not a.save.lower().endswith(".blend"):
        fail("--save: '%s': expected a .blend file" % a.save)
    return a


def set_output(scene, pattern):
    """Blender's output for PATTERN: its extension's format; #### (Blender's own frame
    placeholder) the frame number, added before the extension where the pattern has none."""
    root, ext = os.path.splitext(os.path.abspath(pattern))
    im = scene.render.image_settings
    if ext.lower() == ".exr":
        # Linear scene-referred float, channels R G B A (watercast's names for the beauty).
        im.file_format = "OPEN_EXR"
        im.color_depth = "32"
        im.exr_codec = "ZIP"
        im.color_mode = "RGBA"
    else:
        im.file_format = "PNG"
        im.color_depth = "8"
        im.color_mode = "RGBA"
        im.compression = 15
    scene.render.filepath = root + ext
    scene.render.use_file_extension = False


def main(argv):
    args = parse_args(argv[argv.index("--") + 1 :] if "--" in argv else [])
    scene = build()
    if args.frames is not None:
        scene.frame_start, scene.frame_end = args.frames
    if args.resolution is not None:
        scene.render.resolution_x, scene.render.resolution_y = args.resolution
    if args.samples is not None:
        scene.cycles.samples = args.samples
    if args.save is not None:
        bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args.save))
    if args.output is not None:
        set_output(scene, args.output)
        if args.render_frame is not None:  # a still: PATTERN as given (#### the frame)
            scene.frame_set(args.render_frame)
            bpy.ops.render.render(write_still=True)
        else:  # every frame; the number goes before the extension where PATTERN has no #
            if "#" not in args.output:
                root, ext = os.path.splitext(scene.render.filepath)
                scene.render.filepath = root + "####" + ext
            bpy.ops.render.render(animation=True)


if __name__ == "watercast_handler":
    register_handlers()
elif __name__ == "__main__":
    main(sys.argv)
