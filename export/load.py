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
# The materials, lights, world and render settings follow watercast's renderer
# (docs/rendering.md; what Cycles cannot carry is listed in docs/export.md).
import argparse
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


def node(nt, kind, **inputs):
    """A new node of `kind` with its inputs' default values set (by name or index)."""
    n = nt.nodes.new(kind)
    for k, v in inputs.items():
        n.inputs[k.replace("_", " ")].default_value = v
    return n


def clear_nodes(nt):
    for n in list(nt.nodes):
        if n.type not in ("OUTPUT_MATERIAL", "OUTPUT_WORLD"):
            nt.nodes.remove(n)


def rgba(c):
    return tuple(float(x) for x in c) + (1.0,)


def water_material(s):
    """The water as watercast's renderer has it (docs/rendering.md "Water, ground and
    absorption"): a perfect dielectric (sharp glass of the scene's IOR), foam a Lambertian of
    foam_color chosen with the foam opacity, and inside it Beer-Lambert absorption per channel
    plus water_color's single-scattering in-scatter. With render.caustics "off" the water
    passes shadow rays straight through, weighted by 1 - F at the air-side angle, as
    watercast does (the lights are then sampled only so, and the sky only by the paths, see
    caustics_off_lighting)."""
    env = M["environment"]
    mat = bpy.data.materials.new(s["object"])
    mat.use_nodes = True
    nt = mat.node_tree
    clear_nodes(nt)
    out = nt.nodes["Material Output"]
    # The dielectric: F x mirror + (1 - F) x refraction (Cycles' Fresnel node gives F of the
    # side the ray comes from, 1 past the critical angle). The refraction carries radiance as
    # watercast's does, L / n^2 conserved: x 1/n^2 into the water seen from the air (a camera
    # path entering it), x n^2 out of it (Cycles' glass leaves radiance unscaled, which
    # renders everything under the water n^2 = 1.78 times too bright).
    n = env["water_ior"]
    geo = nt.nodes.new("ShaderNodeNewGeometry")
    tint = nt.nodes.new("ShaderNodeMixRGB")
    nt.links.new(geo.outputs["Backfacing"], tint.inputs["Fac"])
    tint.inputs["Color1"].default_value = rgba([1 / (n * n)] * 3)
    tint.inputs["Color2"].default_value = rgba([n * n] * 3)
    refr = node(nt, "ShaderNodeBsdfRefraction", Roughness=0.0, IOR=n)
    refr.distribution = "SHARP"
    nt.links.new(tint.outputs["Color"], refr.inputs["Color"])
    refl = node(nt, "ShaderNodeBsdfGlossy", Color=(1, 1, 1, 1), Roughness=0.0)
    refl.distribution = "SHARP"
    fr = node(nt, "ShaderNodeFresnel", IOR=n)
    glass = nt.nodes.new("ShaderNodeMixShader")
    nt.links.new(fr.outputs["Fac"], glass.inputs["Fac"])
    nt.links.new(refr.outputs["BSDF"], glass.inputs[1])
    nt.links.new(refl.outputs["BSDF"], glass.inputs[2])
    # Foam: the image sequence (opacity, data) over the water, white and diffuse where it is 1.
    img = bpy.data.images.load(os.path.join(HERE, s["foam"].replace("####", "%04d" % M["frames"][0])))
    img.source = "SEQUENCE"
    img.colorspace_settings.name = "Non-Color"
    tex = nt.nodes.new("ShaderNodeTexImage")
    tex.image = img
    tex.image_user.frame_duration = M["frames"][1] - M["frames"][0] + 1
    tex.image_user.frame_start = M["frames"][0]
    tex.image_user.frame_offset = M["frames"][0] - 1
    tex.image_user.use_auto_refresh = True
    tex.interpolation = "Linear"
    foam = node(nt, "ShaderNodeBsdfDiffuse", Color=rgba(env["foam_color"]))
    mix = nt.nodes.new("ShaderNodeMixShader")
    nt.links.new(tex.outputs["Color"], mix.inputs["Fac"])
    nt.links.new(glass.outputs["Shader"], mix.inputs[1])
    nt.links.new(foam.outputs["BSDF"], mix.inputs[2])
    surface = mix.outputs["Shader"]
    if M["render"]["caustics"] == "off":
        # F of light arriving from the air (Cycles' Fresnel node inverts the IOR on a back
        # face; feeding it 1/ior there keeps the air-side ratio whichever way the ray crosses).
        ior = node(nt, "ShaderNodeMath")
        ior.operation = "MULTIPLY_ADD"
        nt.links.new(geo.outputs["Backfacing"], ior.inputs[0])
        ior.inputs[1].default_value = 1.0 / n - n
        ior.inputs[2].default_value = n
        fres = nt.nodes.new("ShaderNodeFresnel")
        nt.links.new(ior.outputs["Value"], fres.inputs["IOR"])
        through = nt.nodes.new("ShaderNodeMixShader")
        nt.links.new(fres.outputs["Fac"], through.inputs["Fac"])
        nt.links.new(node(nt, "ShaderNodeBsdfTransparent").outputs[0], through.inputs[1])
        mirror = node(nt, "ShaderNodeBsdfGlossy", Color=(1, 1, 1, 1), Roughness=0.0)
        mirror.distribution = "SHARP"
        nt.links.new(mirror.outputs[0], through.inputs[2])
        path = nt.nodes.new("ShaderNodeLightPath")
        pick = nt.nodes.new("ShaderNodeMixShader")
        nt.links.new(path.outputs["Is Shadow Ray"], pick.inputs["Fac"])
        nt.links.new(surface, pick.inputs[1])
        nt.links.new(through.outputs["Shader"], pick.inputs[2])
        surface = pick.outputs["Shader"]
    nt.links.new(surface, out.inputs["Surface"])
    # Inside: Cycles' Volume Absorption absorbs density x (1 - colour) per unit length, so
    # density m = max(a) and colour 1 - a/m give exp(-a d) per channel. The in-scatter
    # (1 - exp(-a d)) water_color A (A the lights' downwelling irradiance / pi) is what a
    # volume emitting a x water_color x A per unit length under that absorption adds.
    a = env["water_absorption"]
    m = max(a)
    if m > 0:
        vol = node(nt, "ShaderNodeVolumeAbsorption", Density=m)
        vol.inputs["Color"].default_value = rgba([1 - x / m for x in a])
        volume = vol.outputs["Volume"]
        e = [ai * ci * ai_ for ai, ci, ai_ in zip(a, env["water_color"], env["water_ambient"])]
        if max(e) > 0:
            emit = node(nt, "ShaderNodeEmission", Color=rgba(e), Strength=1.0)
            add = nt.nodes.new("ShaderNodeAddShader")
            nt.links.new(volume, add.inputs[0])
            nt.links.new(emit.outputs["Emission"], add.inputs[1])
            volume = add.outputs["Shader"]
        nt.links.new(volume, out.inputs["Volume"])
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


def caustics_off_lighting(scene):
    """render.caustics "off" (watercast's default): the suns and points light what lies under
    the water only through shadow rays that pass the surface (water_material), never through
    paths refracted by it; so a sun gets no multiple importance sampling (Cycles then counts
    it by its shadow rays alone, not also by a path that hits its disc after a refraction) and
    the sky is not sampled as a light (its shadow rays would pass the water too, and count
    the sky once more besides the paths that refract out to it, which Cycles weights 1 after
    a sharp refraction). The sky then lights everything through the paths: under the water
    through the refraction, which with the n^2 scaling gives a flat surface's bed the same
    (1 - F) times the sky's irradiance that watercast's shadow rays give."""
    scene.world.cycles.sampling_method = "NONE"
    for obj in scene.objects:
        if obj.type == "LIGHT" and obj.data.type == "SUN":
            obj.data.cycles.use_multiple_importance_sampling = False


def build_world(scene):
    """The environment as watercast's: the HDRI (environment texture, Blender's lat-long
    mapping, which watercast uses, rotated hdri_rotation degrees about +z, times
    hdri_strength) or the sky gradient horizon + (zenith - horizon) * max(0, z), the horizon
    colour below the horizon."""
    env = M["environment"]
    world = bpy.data.worlds.new("Sky")
    world.use_nodes = True
    nt = world.node_tree
    clear_nodes(nt)
    bg = node(nt, "ShaderNodeBackground", Strength=1.0)
    nt.links.new(bg.outputs["Background"], nt.nodes["World Output"].inputs["Surface"])
    coord = nt.nodes.new("ShaderNodeTexCoord")
    if env.get("hdri"):
        mapping = nt.nodes.new("ShaderNodeMapping")
        mapping.vector_type = "POINT"
        # watercast looks the image up at the direction turned by -rotation.
        mapping.inputs["Rotation"].default_value = (0, 0, -math.radians(env["hdri_rotation"]))
        tex = nt.nodes.new("ShaderNodeTexEnvironment")
        tex.image = bpy.data.images.load(env["hdri"])
        tex.interpolation = "Linear"
        nt.links.new(coord.outputs["Generated"], mapping.inputs["Vector"])
        nt.links.new(mapping.outputs["Vector"], tex.inputs["Vector"])
        scale = nt.nodes.new("ShaderNodeMixRGB")
        scale.blend_type = "MULTIPLY"
        scale.inputs["Fac"].default_value = 1.0
        scale.inputs["Color2"].default_value = rgba([env["hdri_strength"]] * 3)
        nt.links.new(tex.outputs["Color"], scale.inputs["Color1"])
        color = scale.outputs["Color"]
    else:
        sep = nt.nodes.new("ShaderNodeSeparateXYZ")
        ramp = nt.nodes.new("ShaderNodeValToRGB")
        ramp.color_ramp.elements[0].color = rgba(env["sky_horizon"])
        ramp.color_ramp.elements[1].color = rgba(env["sky_zenith"])
        nt.links.new(coord.outputs["Generated"], sep.inputs["Vector"])
        nt.links.new(sep.outputs["Z"], ramp.inputs["Fac"])
        color = ramp.outputs["Color"]
    if not env["ground"]:
        # No ground: the water is a half-space (docs/rendering.md): a ray that leaves it
        # downwards (an odd number of transmissions, going down) sees the environment times
        # exp(-a inf) n^2 (0 where a > 0; n^2 where a = 0: the radiance in the water, which
        # the refraction out divides by n^2 again) plus the deep water's in-scatter,
        # water_color x A where a > 0. Cycles gives a ray that leaves an open mesh's volume
        # for the background neither absorption nor emission, so the world does it.
        a = env["water_absorption"]
        n2 = env["water_ior"] ** 2
        keep = [n2 if x <= 0 else 0.0 for x in a]
        deep = [0.0 if x <= 0 else c * w for x, c, w in zip(a, env["water_color"], env["water_ambient"])]
        path = nt.nodes.new("ShaderNodeLightPath")
        odd = node(nt, "ShaderNodeMath")
        odd.operation = "MODULO"
        odd.inputs[1].default_value = 2.0
        nt.links.new(path.outputs["Transmission Depth"], odd.inputs[0])
        dsep = nt.nodes.new("ShaderNodeSeparateXYZ")
        nt.links.new(coord.outputs["Generated"], dsep.inputs["Vector"])
        down = node(nt, "ShaderNodeMath")
        down.operation = "LESS_THAN"
        down.inputs[1].default_value = 0.0
        nt.links.new(dsep.outputs["Z"], down.inputs[0])
        both = node(nt, "ShaderNodeMath")
        both.operation = "MULTIPLY"
        nt.links.new(odd.outputs["Value"], both.inputs[0])
        nt.links.new(down.outputs["Value"], both.inputs[1])
        kept = nt.nodes.new("ShaderNodeMixRGB")
        kept.blend_type = "MULTIPLY"
        kept.inputs["Fac"].default_value = 1.0
        kept.inputs["Color2"].default_value = rgba(keep)
        nt.links.new(color, kept.inputs["Color1"])
        plus = nt.nodes.new("ShaderNodeMixRGB")
        plus.blend_type = "ADD"
        plus.inputs["Fac"].default_value = 1.0
        plus.inputs["Color2"].default_value = rgba(deep)
        nt.links.new(kept.outputs["Color"], plus.inputs["Color1"])
        mix = nt.nodes.new("ShaderNodeMixRGB")
        nt.links.new(both.outputs["Value"], mix.inputs["Fac"])
        nt.links.new(color, mix.inputs["Color1"])
        nt.links.new(plus.outputs["Color"], mix.inputs["Color2"])
        color = mix.outputs["Color"]
    nt.links.new(color, bg.inputs["Color"])
    scene.world = world


def lambert(name, color, texture_node_from=None):
    """A Lambertian material (Diffuse BSDF) of `color`, or of the image texture node of
    another material's tree (`texture_node_from`: (node tree, image node))."""
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    nt = mat.node_tree
    clear_nodes(nt)
    d = node(nt, "ShaderNodeBsdfDiffuse", Color=rgba(color), Roughness=0.0)
    if texture_node_from is not None:
        tex = nt.nodes.new("ShaderNodeTexImage")
        tex.image = texture_node_from.image
        nt.links.new(tex.outputs["Color"], d.inputs["Color"])
    nt.links.new(d.outputs["BSDF"], nt.nodes["Material Output"].inputs["Surface"])
    return mat


def build_ground(scene):
    """watercast's bed: a Lambertian plane of ground_color, ground_depth below the lowest
    point of the water at rest, +-1e4 units."""
    env = M["environment"]
    if not env["ground"]:
        return
    mesh = bpy.data.meshes.new("Ground")
    s = 1e4
    z = env["ground_z"]
    mesh.from_pydata([(-s, -s, z), (s, -s, z), (s, s, z), (-s, s, z)], [], [(0, 1, 2, 3)])
    mesh.materials.append(lambert("Ground", env["ground_color"]))
    obj = bpy.data.objects.new("Ground", mesh)
    scene.collection.objects.link(obj)


def lambertian_materials(objects, override=None):
    """Each imported material as watercast shades it: a Lambertian of the MTL's Kd (the
    importer's Principled Base Color, or its map_Kd image), or of `override` (a set item's
    `material`: color, texture)."""
    done = {}
    for o in objects:
        if o.type != "MESH":
            continue
        for slot in o.material_slots:
            old = slot.material
            key = old.name if old else ""
            if key not in done:
                if override is not None:
                    tex = None
                    if override.get("texture"):
                        tex = bpy.data.images.load(override["texture"])
                    new = lambert(key + ".lambert", override["color"])
                    if tex is not None:
                        t = new.node_tree.nodes.new("ShaderNodeTexImage")
                        t.image = tex
                        d = [n for n in new.node_tree.nodes if n.type == "BSDF_DIFFUSE"][0]
                        new.node_tree.links.new(t.outputs["Color"], d.inputs["Color"])
                else:
                    color, image = (0.8, 0.8, 0.8), None
                    p = old and old.use_nodes and old.node_tree.nodes.get("Principled BSDF")
                    if p:
                        inp = p.inputs["Base Color"]
                        color = inp.default_value[:3]
                        if inp.is_linked and inp.links[0].from_node.type == "TEX_IMAGE":
                            image = inp.links[0].from_node
                    elif old is not None:
                        color = old.diffuse_color[:3]
                    new = lambert(key + ".lambert", color, image)
                done[key] = new
            slot.material = done[key]
        if not o.material_slots:
            o.data.materials.append(lambert("Default.lambert", override["color"] if override else (0.8, 0.8, 0.8)))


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
        root, parts = import_model(scene, it["model"], "Set%d" % k)
        lambertian_materials(parts, it.get("material"))
        root.location = it["position"]
        root.rotation_mode = "XYZ"
        root.rotation_euler = [math.radians(a) for a in it["rotation"]]
        root.scale = (it["scale"],) * 3


def build_objects(scene):
    for o in M["objects"]:
        root, parts = import_model(scene, o["model"], o["name"])
        lambertian_materials(parts)
        root.rotation_mode = "QUATERNION"
        root.scale = (o["scale"],) * 3
        for fr in o["frames"]:
            root.location = fr["position"]
            root.rotation_quaternion = fr["rotation"]
            root.keyframe_insert("location", frame=fr["frame"])
            root.keyframe_insert("rotation_quaternion", frame=fr["frame"])


# watercast's pixel filters as Cycles'. Cycles' filter_width is the support's whole width for
# its Gaussian (sigma = width / 6: 2 x radius gives watercast's radius / 3) and box (1: radius
# 0.5), while its Blackman-Harris window spans twice filter_width (Cycles doubles it), so
# there filter_width = radius.
FILTERS = {"blackman-harris": "BLACKMAN_HARRIS", "gaussian": "GAUSSIAN", "box": "BOX"}


def render_settings(scene, r):
    """The scene's render settings (docs/rendering.md "Scene keys") as Cycles'."""
    scene.render.resolution_x, scene.render.resolution_y = r["resolution"]
    scene.render.resolution_percentage = 100
    scene.render.engine = "CYCLES"
    c = scene.cycles
    c.device = "CPU"
    c.samples = r["spp"]
    c.use_adaptive_sampling = False  # every pixel gets spp samples, as in watercast
    c.use_denoising = False  # watercast does not denoise (Debian's Blender has no OIDN)
    c.seed = int(r["seed"]) % (1 << 31)
    # max_depth path vertices: the camera hit and max_depth - 1 bounces.
    bounces = max(0, r["max_depth"] - 1)
    c.max_bounces = c.diffuse_bounces = c.glossy_bounces = bounces
    c.transmission_bounces = c.volume_bounces = bounces
    # Crossings of the water by one shadow ray (watercast counts up to 31).
    c.transparent_max_bounces = 32
    c.sample_clamp_direct = c.sample_clamp_indirect = 0.0  # no clamp (Blender's default 10 removes light)
    c.blur_glossy = 0.0  # no Filter Glossy (it blurs what watercast keeps sharp)
    c.light_sampling_threshold = 0.0
    c.caustics_reflective = c.caustics_refractive = True
    c.pixel_filter_type = FILTERS[r["filter"]]
    c.filter_width = {"box": 1.0, "gaussian": 2 * r["filter_radius"]}.get(r["filter"], r["filter_radius"])
    scene.render.film_transparent = r["transparent_background"]
    scene.view_settings.view_transform = "Filmic" if r["view_transform"] == "filmic" else "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = r["exposure"]
    scene.view_settings.gamma = 1.0
    scene.display_settings.display_device = "sRGB"
    # shutter: a fraction of a frame centred on the frame's time.
    scene.render.use_motion_blur = r["shutter"] > 0
    scene.render.motion_blur_shutter = max(r["shutter"], 0.01)
    scene.cycles.motion_blur_position = "CENTER"


def build():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    fps = M["fps"]
    scene.render.fps = max(1, round(fps))
    scene.render.fps_base = scene.render.fps / fps
    scene.frame_start, scene.frame_end = M["frames"]
    scene.frame_current = M["frames"][0]
    render_settings(scene, M["render"])
    # The water first, so that its objects get their names before any other object takes one.
    for k in range(len(SURFACES)):
        build_water(scene, k)
    build_camera(scene)
    build_lights(scene)
    build_world(scene)
    if M["render"]["caustics"] == "off":
        caustics_off_lighting(scene)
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
    # Words that are not options are left to a script run after this one (blender -b --python
    # load.py --python other.py -- ... gives both the same arguments); an unknown option is an
    # error.
    a, rest = p.parse_known_args(argv)
    unknown = [w for w in rest if w.startswith("-") and len(w) > 1 and not w[1].isdigit()]
    if unknown:
        fail("unknown option %s (--help lists them)" % unknown[0])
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
