# Run inside Blender after DIR/load.py (tests/cli/export_blender.sh):
#   blender -b --python DIR/load.py --python export_blender_look_check.py -- DIR FRAME
# Checks the scene load.py built against blender.json and watercast's conventions
# (docs/export.md "Blender"), printing one WATERCAST_LOOK line per check (ok / FAIL):
# - the duck's head (its OBJ's forward-most vertex, +x in the model's axes) on the mesh
#   Blender built at FRAME lies where blender.json's pose puts it (within 1e-4);
# - Cycles' Volume Absorption transmits exp(-a) per channel through 1 unit (its absorption is
#   density x (1 - colour));
# - the water is a perfect dielectric (sharp refraction and mirror, the scene's IOR), the
#   ground and the duck Lambertian (Diffuse BSDF), caustics "off" passes shadow rays (a Light
#   Path "Is Shadow Ray" mix);
# - the render settings: samples, seed, bounces = max_depth - 1, clamp off, denoising and
#   adaptive sampling off, the pixel filter and its width, shutter centred.
import json
import math
import os
import sys

import bpy
import numpy as np

args = sys.argv[sys.argv.index("--") + 1 :]
here, frame = args[0], int(args[1])
scene = bpy.context.scene
M = json.load(open(os.path.join(here, "blender.json")))
results = []


def check(name, good, detail):
    results.append(good)
    print("WATERCAST_LOOK", "ok" if good else "FAIL", name, detail, flush=True)


# The duck's head.
o = M["objects"][0]
verts = np.array([[float(x) for x in l.split()[1:4]] for l in open(o["model"]) if l.startswith("v ")])
head = verts[np.argmax(verts[:, 0])]
pose = [f for f in o["frames"] if f["frame"] == frame][0]
import mathutils

q = mathutils.Quaternion(pose["rotation"])
want = mathutils.Vector(pose["position"]) + q @ (mathutils.Vector(head) * o["scale"])
scene.frame_set(frame)
root = bpy.data.objects[o["name"]]
forward = q @ mathutils.Vector((1, 0, 0))
best, got = -1e30, None
for child in root.children:
    if child.type != "MESH":
        continue
    for v in child.data.vertices:
        w = child.matrix_world @ v.co
        d = (w - root.matrix_world.translation).dot(forward)
        if d > best:
            best, got = d, w
err = (got - want).length
check("duck_head", err < 1e-4, "head at %s, blender.json's pose puts it at %s (distance %.2g)" %
      (tuple(round(c, 4) for c in got), tuple(round(c, 4) for c in want), err))

# Absorption through 1 unit.
water = bpy.data.materials["Water"].node_tree
vol = [n for n in water.nodes if n.type == "VOLUME_ABSORPTION"][0]
dens, col = vol.inputs["Density"].default_value, vol.inputs["Color"].default_value[:3]
t = [math.exp(-dens * (1 - c)) for c in col]
want_t = [math.exp(-a) for a in M["environment"]["water_absorption"]]
check("absorption", max(abs(x - y) for x, y in zip(t, want_t)) < 1e-5,
      "Cycles transmits %s through 1 unit, exp(-a) = %s" % (["%.4f" % x for x in t], ["%.4f" % x for x in want_t]))

# Materials.
kinds = {n.type for n in water.nodes}
refr = [n for n in water.nodes if n.type == "BSDF_REFRACTION"]
glossy = [n for n in water.nodes if n.type == "BSDF_GLOSSY"]
check("dielectric", bool(refr) and refr[0].distribution == "SHARP" and refr[0].inputs["Roughness"].default_value == 0
      and abs(refr[0].inputs["IOR"].default_value - M["environment"]["water_ior"]) < 1e-6
      and all(g.distribution == "SHARP" for g in glossy) and "BSDF_PRINCIPLED" not in kinds and "BSDF_GLASS" not in kinds,
      "water nodes %s" % sorted(kinds))
shadow = [l for l in water.links if l.from_node.type == "LIGHT_PATH" and l.from_socket.name == "Is Shadow Ray"]
check("caustics_off", (M["render"]["caustics"] == "off") == bool(shadow) and "BSDF_TRANSPARENT" in kinds,
      "caustics %s, Is Shadow Ray mix %s" % (M["render"]["caustics"], bool(shadow)))
def shader_types(mat):
    return sorted(n.type for n in mat.node_tree.nodes if n.type.startswith("BSDF"))
if M["environment"]["ground"]:
    g = shader_types(bpy.data.objects["Ground"].data.materials[0])
    check("ground_lambert", g == ["BSDF_DIFFUSE"], "ground shaders %s" % g)
duck = sorted({t for c in root.children if c.type == "MESH" for s in c.material_slots for t in shader_types(s.material)})
check("objects_lambert", duck == ["BSDF_DIFFUSE"], "duck shaders %s" % duck)

# The world: the HDRI (environment texture, strength, rotation) or the sky gradient.
wn = scene.world.node_tree.nodes
env = M["environment"]
if env.get("hdri"):
    tex = [n for n in wn if n.type == "TEX_ENVIRONMENT"]
    mapping = [n for n in wn if n.type == "MAPPING"]
    strength = [n.inputs["Color2"].default_value[0] for n in wn if n.type == "MIX_RGB" and n.blend_type == "MULTIPLY"
                and any(l.from_node.type == "TEX_ENVIRONMENT" for l in n.inputs["Color1"].links)]
    rot = mapping[0].inputs["Rotation"].default_value[2] if mapping else None
    check("world_hdri", bool(tex) and os.path.samefile(bpy.path.abspath(tex[0].image.filepath), env["hdri"])
          and strength and abs(strength[0] - env["hdri_strength"]) < 1e-6
          and abs(rot + math.radians(env["hdri_rotation"])) < 1e-6,
          "environment texture %s, strength %s, rotation %s" % (tex and tex[0].image.filepath, strength, rot))
else:
    ramp = [n for n in wn if n.type == "VALTORGB"]
    check("world_sky", bool(ramp) and all(abs(a - b) < 1e-6 for a, b in zip(ramp[0].color_ramp.elements[1].color[:3], env["sky_zenith"])),
          "sky gradient %s" % bool(ramp))

# Render settings.
c, r = scene.cycles, M["render"]
want = {"samples": r["spp"], "seed": r["seed"], "max_bounces": r["max_depth"] - 1,
        "diffuse_bounces": r["max_depth"] - 1, "transmission_bounces": r["max_depth"] - 1,
        "sample_clamp_direct": 0.0, "sample_clamp_indirect": 0.0, "use_denoising": False,
        "use_adaptive_sampling": False, "blur_glossy": 0.0, "motion_blur_position": "CENTER",
        "pixel_filter_type": {"blackman-harris": "BLACKMAN_HARRIS", "gaussian": "GAUSSIAN", "box": "BOX"}[r["filter"]],
        "filter_width": {"box": 1.0, "gaussian": 2 * r["filter_radius"]}.get(r["filter"], r["filter_radius"])}
bad = {k: getattr(c, k) for k, v in want.items() if (abs(getattr(c, k) - v) > 1e-6 if isinstance(v, float) else getattr(c, k) != v)}
check("settings", not bad, "differ: %s" % bad if bad else "%d settings as blender.json's" % len(want))
print("WATERCAST_LOOK_DONE", "PASS" if all(results) else "FAIL", flush=True)
