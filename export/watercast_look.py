# watercast's look in Cycles (docs/export.md "Blender", docs/rendering.md): the water, ground
# and model materials, the world, the lighting of render.caustics "off" and the render
# settings, from blender.json (`m`). Imported by load.py beside it.
import math
import os

import bpy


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


def footprint_mask(nt, s, here):
    """1 inside surface s's footprint seen from above, 0 outside (a float socket): its mask
    image (footprint.png) looked up at the shading point's object position (the water objects
    have the identity transform: world x, y) mapped from the image's world bounds, nearest
    pixel, nothing beyond the image. None where blender.json gives no footprint."""
    f = s.get("footprint")
    if f is None:
        return None
    coord = nt.nodes.new("ShaderNodeTexCoord")
    lo, hi = f["min"] + [0.0], f["max"] + [1.0]
    shift = nt.nodes.new("ShaderNodeVectorMath")
    shift.operation = "SUBTRACT"
    shift.inputs[1].default_value = lo
    nt.links.new(coord.outputs["Object"], shift.inputs[0])
    scale = nt.nodes.new("ShaderNodeVectorMath")
    scale.operation = "DIVIDE"
    scale.inputs[1].default_value = [h - l for h, l in zip(hi, lo)]
    nt.links.new(shift.outputs["Vector"], scale.inputs[0])
    tex = nt.nodes.new("ShaderNodeTexImage")
    tex.image = bpy.data.images.load(os.path.join(here, f["image"]), check_existing=True)
    tex.image.colorspace_settings.name = "Non-Color"
    tex.interpolation = "Closest"
    tex.extension = "CLIP"
    nt.links.new(scale.outputs["Vector"], tex.inputs["Vector"])
    grey = nt.nodes.new("ShaderNodeRGBToBW")
    nt.links.new(tex.outputs["Color"], grey.inputs["Color"])
    return grey.outputs["Val"]


def water_material(m, s, here):
    """The water as watercast's renderer has it (docs/rendering.md "Water, ground and
    absorption"): a perfect dielectric (sharp glass of the scene's IOR), foam a Lambertian of
    foam_color chosen with the foam opacity, and inside it Beer-Lambert absorption per channel
    plus water_color's single-scattering in-scatter. With render.caustics "off" the water
    passes shadow rays straight through, weighted by 1 - F at the air-side angle, as
    watercast does (the lights are then sampled only so, and the sky only by the paths, see
    caustics_off_lighting)."""
    env = m["environment"]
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
    img = bpy.data.images.load(os.path.join(here, s["foam"].replace("####", "%04d" % m["frames"][0])))
    img.source = "SEQUENCE"
    img.colorspace_settings.name = "Non-Color"
    tex = nt.nodes.new("ShaderNodeTexImage")
    tex.image = img
    tex.image_user.frame_duration = m["frames"][1] - m["frames"][0] + 1
    tex.image_user.frame_start = m["frames"][0]
    tex.image_user.frame_offset = m["frames"][0] - 1
    tex.image_user.use_auto_refresh = True
    tex.interpolation = "Linear"
    foam = node(nt, "ShaderNodeBsdfDiffuse", Color=rgba(env["foam_color"]))
    mix = nt.nodes.new("ShaderNodeMixShader")
    nt.links.new(tex.outputs["Color"], mix.inputs["Fac"])
    nt.links.new(glass.outputs["Shader"], mix.inputs[1])
    nt.links.new(foam.outputs["BSDF"], mix.inputs[2])
    surface = mix.outputs["Shader"]
    if m["render"]["caustics"] == "off":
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
    # Both only inside the footprint's column (s["footprint"], export/footprint_mask.h): the
    # sheet is open, so a path that leaves the column sideways keeps the volume until it
    # crosses the sheet again, which it may never do (its shadow ray to the sun then sees the
    # volume for ever: dark bands along the far edges). Outside the footprint's mask the density
    # is 0 (watercast continues the body there at rest level, docs/rendering.md "The water's
    # edge", absorbing up to that level: the difference is docs/export.md's).
    a = env["water_absorption"]
    m = max(a)
    if m > 0:
        vol = node(nt, "ShaderNodeVolumeAbsorption", Density=m)
        vol.inputs["Color"].default_value = rgba([1 - x / m for x in a])
        volume = vol.outputs["Volume"]
        inside = footprint_mask(nt, s, here)
        if inside is not None:
            # A textured volume: Cycles marches it (measured: three_surfaces at 1024 spp 38 s
            # against 12 s unmasked; marked homogeneous, each segment taking the mask at its
            # start, 16 s but the water's green -5.4% against -4.6%, a band back on one edge).
            density = nt.nodes.new("ShaderNodeMath")
            density.operation = "MULTIPLY"
            density.inputs[1].default_value = m
            nt.links.new(inside, density.inputs[0])
            nt.links.new(density.outputs["Value"], vol.inputs["Density"])
        e = [ai * ci * ai_ for ai, ci, ai_ in zip(a, env["water_color"], env["water_ambient"])]
        if max(e) > 0:
            emit = node(nt, "ShaderNodeEmission", Color=rgba(e), Strength=1.0)
            if inside is not None:
                nt.links.new(inside, emit.inputs["Strength"])
            add = nt.nodes.new("ShaderNodeAddShader")
            nt.links.new(volume, add.inputs[0])
            nt.links.new(emit.outputs["Emission"], add.inputs[1])
            volume = add.outputs["Shader"]
        nt.links.new(volume, out.inputs["Volume"])
    return mat


def caustics_off_lighting(scene):
    """render.caustics "off" (the default before "manifold"; the comparison scenes set it):
    the suns and points light what lies under the water only through shadow rays that pass
    the surface (water_material), never through paths refracted by it; so a sun is invisible
    to transmission rays (Cycles then counts it under the water by its shadow rays alone, not
    also by a path that hits its disc after a refraction; reflected paths, the glint, and
    diffuse ones still see it, with MIS) and the sky is not sampled as a light (its shadow
    rays would pass the water too, and count the sky once more besides the paths that refract
    out to it, which Cycles weights 1 after a sharp refraction). The sky then lights
    everything through the paths: under the water through the refraction, which with the n^2
    scaling gives a flat surface's bed the same (1 - F) times the sky's irradiance that
    watercast's shadow rays give."""
    scene.world.cycles.sampling_method = "NONE"
    for obj in scene.objects:
        if obj.type == "LIGHT" and obj.data.type == "SUN":
            # The disc stays visible to camera, diffuse and glossy rays (the glint: watercast's
            # mirror-reflected paths see the sun's disc), not to transmission rays, which have
            # crossed the water, where the shadow rays through it already count the sun.
            obj.visible_transmission = False


def build_world(m, scene):
    """The environment as watercast's: the HDRI (environment texture, Blender's lat-long
    mapping, which watercast uses, rotated hdri_rotation degrees about +z, times
    hdri_strength) or the sky gradient horizon + (zenith - horizon) * max(0, z), the horizon
    colour below the horizon."""
    env = m["environment"]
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


def build_ground(m, scene):
    """watercast's bed: a Lambertian plane of ground_color, ground_depth below the lowest
    point of the water at rest, +-1e4 units."""
    env = m["environment"]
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
