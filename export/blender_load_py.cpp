// load.py (see blender_load_py.h, docs/export.md "Blender").
#include "export/blender_load_py.h"

namespace wc {

const char* const kBlenderLoadPy =
    R"PY(# Builds the exported watercast scene in Blender (docs/export.md "Blender"):
#   blender -b --python load.py [-- --save scene.blend] [--render-frame N --output PATH]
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
import json
import math
import os
import sys

import bpy
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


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
    obj.data.materials.append(water_material(s))
    return obj


def water_material(s):
    env = M["environment"]
    mat = bpy.data.materials.new(s["object"])
    mat.use_nodes = True
    nt = mat.node_tree
    bsdf = nt.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (1, 1, 1, 1)
    bsdf.inputs["Transmission"].default_value = 1.0
    bsdf.inputs["Roughness"].default_value = 0.02
    bsdf.inputs["IOR"].default_value = env["water_ior"]
    # Foam: the image sequence over the water, white and diffuse where it is opaque.
    img = bpy.data.images.load(os.path.join(HERE, s["foam"].replace("####", "%04d" % M["frames"][0])))
    img.source = "SEQUENCE"
    tex = nt.nodes.new("ShaderNodeTexImage")
    tex.image = img
    tex.image_user.frame_duration = M["frames"][1] - M["frames"][0] + 1
    tex.image_user.frame_start = M["frames"][0]
    tex.image_user.frame_offset = M["frames"][0] - 1
    tex.image_user.use_auto_refresh = True
    tex.interpolation = "Linear"
    foam = nt.nodes.new("ShaderNodeBsdfDiffuse")
    foam.inputs["Color"].default_value = tuple(env["foam_color"]) + (1,)
    mix = nt.nodes.new("ShaderNodeMixShader")
    out = nt.nodes["Material Output"]
    nt.links.new(tex.outputs["Color"], mix.inputs["Fac"])
    nt.links.new(bsdf.outputs["BSDF"], mix.inputs[1])
    nt.links.new(foam.outputs["BSDF"], mix.inputs[2])
    nt.links.new(mix.outputs["Shader"], out.inputs["Surface"])
    # Volume absorption: Beer-Lambert with the scene's per-channel coefficients.
    vol = nt.nodes.new("ShaderNodeVolumeAbsorption")
    a = env["water_absorption"]
    m = max(max(a), 1e-6)
    vol.inputs["Color"].default_value = (math.exp(-a[0] / m), math.exp(-a[1] / m), math.exp(-a[2] / m), 1)
    vol.inputs["Density"].default_value = m
    nt.links.new(vol.outputs["Volume"], out.inputs["Volume"])
    return mat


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


def build_world(scene, water_centre):
    env = M["environment"]
    world = bpy.data.worlds.new("Sky")
    world.use_nodes = True
    nt = world.node_tree
    bg = nt.nodes["Background"]
    coord = nt.nodes.new("ShaderNodeTexCoord")
    sep = nt.nodes.new("ShaderNodeSeparateXYZ")
    ramp = nt.nodes.new("ShaderNodeValToRGB")
    ramp.color_ramp.elements[0].color = tuple(env["sky_horizon"]) + (1,)
    ramp.color_ramp.elements[1].color = tuple(env["sky_zenith"]) + (1,)
    nt.links.new(coord.outputs["Generated"], sep.inputs["Vector"])
    nt.links.new(sep.outputs["Z"], ramp.inputs["Fac"])
    color = ramp.outputs["Color"]
    if not env["ground"]:
        # No ground: the water is a half-space (docs/rendering.md), so a ray that escapes from
        # inside it (an odd number of transmissions: it refracted down and not back up) sees
        # the sky attenuated to 0 plus the deep water's in-scattering, water_color times the
        # lights' downwelling irradiance / pi. Cycles applies no absorption to a ray that
        # leaves an open mesh's volume for the background, so that is done here.
        a = downwelling_irradiance(water_centre) / math.pi
        path = nt.nodes.new("ShaderNodeLightPath")
        odd = nt.nodes.new("ShaderNodeMath")
        odd.operation = "MODULO"
        odd.inputs[1].default_value = 2.0
        mix = nt.nodes.new("ShaderNodeMixRGB")
        mix.inputs["Color2"].default_value = tuple(c * a for c in env["water_color"]) + (1,)
        nt.links.new(path.outputs["Transmission Depth"], odd.inputs[0])
        nt.links.new(odd.outputs["Value"], mix.inputs["Fac"])
        nt.links.new(color, mix.inputs["Color1"])
        color = mix.outputs["Color"]
    nt.links.new(color, bg.inputs["Color"])
    scene.world = world


def downwelling_irradiance(x):
    """The lights' unoccluded irradiance on an upward-facing point x (W/m^2)."""
    e = 0.0
    for l in M["lights"]:
        if l["type"] == "sun":
            d = l["direction"]
            e += l["intensity"] * max(0.0, -d[2] / math.sqrt(sum(c * c for c in d)))
        else:
            v = [p - q for p, q in zip(l["position"], x)]
            r2 = max(sum(c * c for c in v), 1e-12)
            e += l["intensity"] * max(0.0, v[2] / math.sqrt(r2)) / r2
    return e


def build_ground(scene):
    env = M["environment"]
    if not env["ground"]:
        return
    mesh = bpy.data.meshes.new("Ground")
    s = 1000.0
    z = env["ground_z"]
    mesh.from_pydata([(-s, -s, z), (s, -s, z), (s, s, z), (-s, s, z)], [], [(0, 1, 2, 3)])
    mat = bpy.data.materials.new("Ground")
    mat.use_nodes = True
    mat.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = tuple(env["ground_color"]) + (1,)
    mesh.materials.append(mat)
    obj = bpy.data.objects.new("Ground", mesh)
    scene.collection.objects.link(obj)


def import_model(scene, path, name):
    """The OBJ file in its own axes (+z up, +x forward) under an empty named `name` (made
    first, so that it keeps the name when the file's own object has the same one)."""
    root = bpy.data.objects.new(name, None)
    scene.collection.objects.link(root)
    before = set(bpy.data.objects)
    if bpy.app.version >= (3, 6, 0):
        bpy.ops.wm.obj_import(filepath=path, forward_axis="NEGATIVE_Y", up_axis="Z")
    else:
        bpy.ops.import_scene.obj(filepath=path, axis_forward="-Y", axis_up="Z")
    imported = set(bpy.data.objects) - before
    for p in imported:
        p.parent = root
    return root


def build_set(scene):
    for k, it in enumerate(M["set"]):
        root = import_model(scene, it["model"], "Set%d" % k)
        root.location = it["position"]
        root.rotation_mode = "XYZ"
        root.rotation_euler = [math.radians(a) for a in it["rotation"]]
        root.scale = (it["scale"],) * 3


def build_objects(scene):
    for o in M["objects"]:
        root = import_model(scene, o["model"], o["name"])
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
    r = M["render"]
    scene.render.resolution_x, scene.render.resolution_y = r["resolution"]
    scene.render.resolution_percentage = 100
    scene.render.engine = "CYCLES"
    scene.cycles.samples = r["spp"]
    scene.cycles.use_denoising = False  # Debian's Blender has no OpenImageDenoise
    scene.cycles.device = "CPU"
    scene.view_settings.view_transform = "Filmic" if r["view_transform"] == "filmic" else "Standard"
    scene.view_settings.exposure = r["exposure"]
    scene.render.use_motion_blur = r["shutter"] > 0
    scene.render.motion_blur_shutter = max(r["shutter"], 0.01)
    # The water first, so that its objects get their names before any other object takes one.
    water = [build_water(scene, k) for k in range(len(SURFACES))]
    build_camera(scene)
    build_lights(scene)
    co = np.empty(3 * M["vertices"], dtype=np.float32)
    at = 0
    for w in water:
        n = 3 * len(w.data.vertices)
        w.data.vertices.foreach_get("co", co[at : at + n])
        at += n
    build_world(scene, co.reshape(-1, 3).mean(axis=0).tolist())
    build_ground(scene)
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


def main(argv):
    args = argv[argv.index("--") + 1 :] if "--" in argv else []
    scene = build()
    if "--save" in args:
        bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args[args.index("--save") + 1]))
    if "--render-frame" in args:
        scene.frame_set(int(args[args.index("--render-frame") + 1]))
        scene.render.filepath = os.path.abspath(args[args.index("--output") + 1])
        bpy.ops.render.render(write_still=True)


if __name__ == "watercast_handler":
    register_handlers()
elif __name__ == "__main__":
    main(sys.argv)
)PY";

}  // namespace wc
