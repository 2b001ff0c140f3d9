# Run in Blender after an export's load.py (tests/cli/export_set.sh):
#   blender -b --python DIR/load.py --python export_set_check.py -- DIR/set.obj
# The set pieces Blender built from set.obj (its objects under the root "SetK") against the
# file itself: every piece's vertex count, the set's bounding box in world coordinates, and
# each piece's material: a Lambertian (one Diffuse BSDF, no other BSDF) whose colour is the
# image set.mtl's map_Kd names for the piece's usemtl (Kd 1 1 1). Prints WATERCAST_SET lines.
import os
import sys

import bpy

obj_path = sys.argv[sys.argv.index("--") + 1]
folder = os.path.dirname(obj_path)
pieces, current, nv = {}, None, 0
usemtl, vmin, vmax = {}, [1e30] * 3, [-1e30] * 3
for line in open(obj_path):
    w = line.split()
    if not w:
        continue
    if w[0] == "o":
        current = w[1]
        pieces[current] = 0
    elif w[0] == "usemtl":
        usemtl[current] = w[1]
    elif w[0] == "v":
        pieces[current] += 1
        p = [float(x) for x in w[1:4]]
        vmin = [min(a, b) for a, b in zip(vmin, p)]
        vmax = [max(a, b) for a, b in zip(vmax, p)]
maps, mat = {}, None
for line in open(os.path.join(folder, "set.mtl")):
    w = line.split()
    if w and w[0] == "newmtl":
        mat = w[1]
    elif w and w[0] == "map_Kd":
        maps[mat] = w[1]
    elif w and w[0] == "Kd":
        assert [float(x) for x in w[1:4]] == [1, 1, 1], line

roots = [o for o in bpy.data.objects if o.name.startswith("Set") and o.type == "EMPTY"]
built = [c for r in roots for c in r.children if c.type == "MESH"]
counts = {c.data.name.split(".")[0] if c.data.name.split(".")[0] in pieces else c.name.split(".")[0]: len(c.data.vertices)
          for c in built}
print("WATERCAST_SET pieces", len(pieces), "built", len(built), flush=True)
for name, n in pieces.items():
    print("WATERCAST_SET piece", name, "file", n, "blender", counts.get(name, -1), flush=True)
bmin, bmax = [1e30] * 3, [-1e30] * 3
for c in built:
    for v in c.data.vertices:
        p = c.matrix_world @ v.co
        bmin = [min(a, b) for a, b in zip(bmin, p)]
        bmax = [max(a, b) for a, b in zip(bmax, p)]
err = max(max(abs(a - b) for a, b in zip(vmin, bmin)), max(abs(a - b) for a, b in zip(vmax, bmax)))
size = max(b - a for a, b in zip(vmin, vmax))
print("WATERCAST_SET bbox", " ".join("%.5f" % x for x in vmin + vmax), "error", "%.3g" % err,
      "relative", "%.3g" % (err / size), flush=True)
for c in built:
    name = c.name.split(".")[0]
    for slot in c.material_slots:
        nt = slot.material.node_tree
        bsdfs = sorted(n.type for n in nt.nodes if n.type.startswith("BSDF"))
        d = [n for n in nt.nodes if n.type == "BSDF_DIFFUSE"]
        link = d[0].inputs["Color"].links if d else []
        img = link[0].from_node.image if link and link[0].from_node.type == "TEX_IMAGE" else None
        got = os.path.basename(bpy.path.abspath(img.filepath)) if img else "-"
        print("WATERCAST_SET material", name, ",".join(bsdfs), "image", got, "mtl",
              maps.get(usemtl.get(name), "?"), "pixels", (img.size[0] * img.size[1]) if img else 0,
              flush=True)
print("WATERCAST_SET_DONE", flush=True)
