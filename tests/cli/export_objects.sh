# watercast export poses floating objects as `author` does (docs/export.md): on the written,
# subdivided mesh (subdivision 2 here, whose surface lies off the coarse grid's bilinear one
# by millimetres), advected from the scene's first frame even for a sub-range. The duck's
# per-frame position and rotation in Blender's blender.json (objects[].frames) and the
# transform matrices of POV-Ray's objects.####.inc (scale × rotation, translation, in POV's
# <x, z, y> axes) equal those in author's objects.json to 1e-6 (both are written with
# shortest round-trip digits from the same doubles, so any other posing differs far more).
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"
. "$(dirname "$0")/export_lib.bash"
make_real_scene "$T/s" 4
sed -i 's/"subdivision": 1/"subdivision": 2/' "$T/s/scene.json"

"$WATERCAST" --quiet author "$T/s/scene.json" -o "$T/au" >/dev/null 2>"$T/err" &&
  ok "author" || { bad "author: $(cat "$T/err")"; finish; }
"$WATERCAST" --quiet export "$T/s/scene.json" --to pov,blender -o "$T/ex" --frames 2-4 >/dev/null 2>"$T/err" &&
  ok "export --to pov,blender --frames 2-4" || { bad "export: $(cat "$T/err")"; finish; }

python3 - "$T/au/objects.json" "$T/ex" >"$T/cmp" 2>&1 <<'PY'
import json, math, re, sys
author = {o["name"]: o for o in json.load(open(sys.argv[1]))["objects"]}
ex = sys.argv[2]
blender = {o["name"]: o for o in json.load(open(ex + "/blender.json"))["objects"]}

def rot(q):  # unit quaternion [w, x, y, z] -> rows of the rotation matrix
    w, x, y, z = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]

def pov_transform(t, index):
    """Object `index`'s matrix in objects.####.inc, in our axes: (M, position)."""
    text = open("%s/objects.%04d.inc" % (ex, t)).read()
    m = re.search(r"#declare Object_%d_T = transform \{ matrix <([^>]*)>" % index, text)
    v = [float(a) for a in m.group(1).split(",")]
    s = [0, 2, 1]  # POV axis <-> our axis
    pov = [v[0:3], v[3:6], v[6:9]]  # POV row r: the image of POV axis r
    M = [[pov[s[j]][s[i]] for j in range(3)] for i in range(3)]
    return M, [v[9], v[11], v[10]]

worst = moved = 0.0
for index, (name, a) in enumerate(author.items()):
    frames = {f["frame"]: f for f in a["frames"]}
    b = {f["frame"]: f for f in blender[name]["frames"]}
    if sorted(b) != [2, 3, 4]:
        print("FAIL: blender.json frames of %s: %s" % (name, sorted(b)))
    for t in sorted(b):
        ref = frames[t]
        dp = max(abs(p - q) for p, q in zip(ref["position"], b[t]["position"]))
        dq = max(abs(p - q) for p, q in zip(ref["rotation"], b[t]["rotation"]))
        M, pos = pov_transform(t, index)
        R = rot(ref["rotation"])
        dm = max(abs(M[i][j] - a["scale"] * R[i][j]) for i in range(3) for j in range(3))
        dt = max(abs(p - q) for p, q in zip(ref["position"], pos))
        worst = max(worst, dp, dq, dm, dt)
        moved = max(moved, max(abs(p - q) for p, q in zip(ref["position"], b[min(b)]["position"])))
        print("%s frame %d: z %.6f, blender |dpos| %.2g |dquat| %.2g, pov |dM| %.2g |dpos| %.2g"
              % (name, t, ref["position"][2], dp, dq, dm, dt))
print("WORST", worst)
print("MOVED", moved)
PY
cat "$T/cmp"
grep -q '^FAIL' "$T/cmp" && bad "$(grep '^FAIL' "$T/cmp")"
worst=$(awk '/^WORST/ {print $2}' "$T/cmp")
[ -n "$worst" ] && awk -v w="$worst" 'BEGIN {exit !(w <= 1e-6)}' &&
  ok "objects posed as author poses them: largest difference $worst (Blender keyframes, POV-Ray matrices)" ||
  bad "objects posed differently from author: largest difference ${worst:-none}"
# The duck moves (the comparison is not of constants).
moved=$(awk '/^MOVED/ {print $2}' "$T/cmp")
awk -v m="${moved:-0}" 'BEGIN {exit !(m > 1e-3)}' && ok "the duck moves over the frames (by $moved)" || bad "the duck did not move (${moved:-?})"
no_leftovers "$T"
finish
