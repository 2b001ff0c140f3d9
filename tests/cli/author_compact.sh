# watercast author --format compact (author/compact_frames.h, docs/formats.md "Compact
# surface"): a real patch (recon of the bundled lake footage) authored in both forms; the
# topology is written once and each frame file is 40 bytes a vertex plus its header (under
# 60% of the PLY); author.json records the form; render --from reads the compact folder and
# gives the pixels of the PLY folder (idiff, exact); a damaged frame file is one error line;
# a bad --format is a usage error.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/render_lib.bash"

need_tool idiff "openimageio-tools: images are compared with it"
render_scene "$T/s" || finish
S="$T/s/scene.json"

"$WATERCAST" --quiet author "$S" -o "$T/ply" >/dev/null 2>"$T/err" || { bad "author (PLY): $(cat "$T/err")"; finish; }
"$WATERCAST" --quiet author "$S" -o "$T/cmp" --format compact >/dev/null 2>"$T/err" ||
  { bad "author --format compact: $(cat "$T/err")"; finish; }
ls "$T/cmp" | grep -q '\.ply$' && bad "the compact folder holds PLY files" || ok "no PLY in the compact folder"
[ "$(ls "$T/cmp" | grep -c '^surface\.[0-9]*\.bin$')" = 4 ] && [ -f "$T/cmp/surface.topology.bin" ] &&
  ok "surface.topology.bin and 4 surface.####.bin" || bad "files: $(ls "$T/cmp" | tr '\n' ' ')"
for t in 0001 0004; do cmp -s "$T/ply/foam.$t.exr" "$T/cmp/foam.$t.exr" || bad "foam.$t.exr differs"; done
python3 - "$T/cmp" "$T/ply" <<'PY' && ok "sizes and header as documented; author.json says compact" || bad "sizes / header / author.json"
import json, os, struct, sys
d, p = sys.argv[1], sys.argv[2]
a = json.load(open(d + "/author.json"))["surface"]
assert a["format"] == "compact" and a["files"] == "surface.####.bin" and a["topology"] == "surface.topology.bin", a
assert json.load(open(p + "/author.json"))["surface"]["format"] == "ply"
n, f = a["vertices"], a["triangles"]
hdr = open(d + "/surface.0002.bin", "rb").read(40 + 16 * 4)
magic, version, kind, channels, nv, nf = struct.unpack_from("<4sIIIQQ", hdr)
assert (magic, version, kind, channels, nv, nf) == (b"WCCM", 1, 2, 4, n, 0), (magic, version, kind, channels, nv, nf)
names = [hdr[40 + 16 * c:52 + 16 * c].rstrip(b"\0").decode() for c in range(4)]
assert names == ["position", "normal", "velocity", "foam"], names
assert os.path.getsize(d + "/surface.0002.bin") == 40 + 64 + 40 * n
assert os.path.getsize(d + "/surface.topology.bin") == 40 + 16 + 8 * n + 12 * f
assert os.path.getsize(d + "/surface.0002.bin") < 0.6 * os.path.getsize(p + "/surface.0002.ply")
PY

# render --from: the compact folder gives the PLY folder's pixels.
for d in ply cmp; do
  "$WATERCAST" --quiet render "$S" -o "$T/$d.####.exr" --frames 3 --from "$T/$d" 2>"$T/err" ||
    bad "render --from $d: $(cat "$T/err")"
done
idiff -fail 0 -failpercent 0 "$T/ply.0003.exr" "$T/cmp.0003.exr" >"$T/idiff" 2>&1 &&
  ok "render --from the compact folder = --from the PLY folder" || bad "renders differ: $(tail -3 "$T/idiff")"

# A damaged frame file, a bad --format.
head -c 100 "$T/cmp/surface.0002.bin" >"$T/short.bin" && cp "$T/short.bin" "$T/cmp/surface.0002.bin"
expect_error 1 "surface.0002.bin: truncated" -- "$WATERCAST" --quiet render "$S" -o "$T/bad.####.exr" --frames 2 --from "$T/cmp"
expect_error 2 "--format: 'obj' is not a surface format (ply, compact)" -- "$WATERCAST" author "$S" -o "$T/x" --format obj
finish
