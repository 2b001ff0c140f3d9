# watercast export -o onto an existing export with a smaller --frames (docs/export.md "Adding
# frames", core/resume_dir.h): frames written in pieces, as a render farm writes them. For pov,
# vdb and exr in one folder (a subfolder each): 1-3, then 2 again (frame 2 rewritten, 1 and 3
# kept: the same files, same inodes), then 4-5 (added): every file then equals a one-shot
# export of 1-5 (cmp; vdb files, which carry a random UUID, are counted and the kept ones
# compared with their earlier selves). For blender: 1-3 then 4-5 equals the one-shot folder
# (water.pc2 rebuilt from all 5 frames, blender.json over 1-5), and `blender -b` evaluates the
# water at frames 1-5 to the PLYs of `watercast author`; a gap (1-2 then 4-5) holds frame 2 in
# the point cache at frame 3. A merge with other inputs (the scene edited) or other targets
# is refused (one line, exit 1, the folder unchanged: listing and checksums). A merge killed
# with kill -9 leaves the folder as it was; --resume then says which frames it kept and gives
# the one-shot folder.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"
. "$(dirname "$0")/export_lib.bash"
. "$(dirname "$0")/resume_lib.bash"
need_tool blender "Blender 3.4 (Debian)"
make_real_scene "$T/s" 8
# Frames 1-5 of the 8 (the kill test uses all 8); coarser voxels than export_vdb.sh (the merge,
# not the level set, is under test here).
sed -i 's/"surface": {/"frames": "1-5", "surface": {/; s/"vdb_voxel_size": 0.02/"vdb_voxel_size": 0.05/' "$T/s/scene.json"
S=$T/s/scene.json
run() { "$WATERCAST" --quiet export "$S" "$@" >"$T/out" 2>"$T/err"; }
# state DIR: every file (hidden ones too) with its checksum and inode.
state() { (cd "$1" && find . -type f | sort | while read -r f; do echo "$f $(md5sum <"$f" | cut -c1-32) $(stat -c %i "$f")"; done); }
# same_dirs A B [SKIP_REGEX]: the same file list and every file equal (cmp) but those matching SKIP.
same_dirs() {
  local diffs=0 f
  [ "$(cd "$1" && find . -type f | sort)" = "$(cd "$2" && find . -type f | sort)" ] ||
    { echo "file lists differ: $(diff <(cd "$1" && find . -type f | sort) <(cd "$2" && find . -type f | sort) | head -4 | tr '\n' ' ')"; return 1; }
  while read -r f; do
    [[ -n "${3:-}" && "$f" =~ ${3:-} ]] && continue
    cmp -s "$1/$f" "$2/$f" || { echo "$f differs"; diffs=$((diffs + 1)); }
  done < <(cd "$1" && find . -type f | sort)
  [ "$diffs" = 0 ]
}

# pov, vdb, exr: 1-3, 2 again, 4-5.
run --to pov,vdb,exr -o "$T/ref" || { bad "one-shot export: $(cat "$T/err")"; finish; }
run --to pov,vdb,exr -o "$T/m" --frames 1-3 || bad "1-3: $(cat "$T/err")"
grep -q kept "$T/out" && bad "a new folder kept something: $(cat "$T/out")" || ok "a new folder keeps nothing"
state "$T/m" >"$T/state.1"
run --to pov,vdb,exr -o "$T/m" --frames 2 || bad "2 again: $(cat "$T/err")"
grep -qx "$T/m: kept frames 1, 3 of the existing output, writing 2" "$T/out" &&
  ok "frame 2 again: $(cat "$T/out")" || bad "frame 2 again said: $(cat "$T/out")"
state "$T/m" >"$T/state.2"
kept=0 rewritten=0 other=0
while read -r f sum ino; do
  old=$(grep -F "$f " "$T/state.1" | head -1)
  case "$f" in
    *.0001.* | *.0003.*) [ "$old" = "$f $sum $ino" ] && kept=$((kept + 1)) || bad "$f changed" ;;
    *.0002.*) [ "${old##* }" != "$ino" ] && rewritten=$((rewritten + 1)) || bad "$f not rewritten" ;;
    *) other=$((other + 1)) ;;
  esac
done <"$T/state.2"
# 8 files a frame: pov water, pigment, objects; vdb water; exr maps, displacement, velocity, maps_foam.
[ "$kept" = 16 ] && [ "$rewritten" = 8 ] &&
  ok "frame 2 rewritten ($rewritten files), frames 1 and 3 kept as they were ($kept files: same bytes, same inodes)" ||
  bad "kept $kept (expected 16), rewritten $rewritten (expected 8)"
run --to pov,vdb,exr -o "$T/m" --frames 4-5 || bad "4-5: $(cat "$T/err")"
grep -qx "$T/m: kept frames 1-3 of the existing output, writing 4-5" "$T/out" && ok "4-5: $(cat "$T/out")" ||
  bad "4-5 said: $(cat "$T/out")"
why=$(same_dirs "$T/ref" "$T/m" '\.vdb$') && ok "pieces 1-3, 2, 4-5 = the one-shot export of 1-5 ($(find "$T/ref" -type f | wc -l) files, cmp; vdb counted)" ||
  bad "pieces vs one-shot: $why"
for t in 0001 0003; do
  grep -q "^./water.$t.vdb $(md5sum <"$T/m/water.$t.vdb" | cut -c1-32) " "$T/state.1" &&
    ok "water.$t.vdb kept from the first piece" || bad "water.$t.vdb not the first piece's"
done
python3 - "$T/m/export.json" <<'PY' && ok "export.json: frames 1-5, all present" || bad "export.json: $(cat "$T/m/export.json")"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["frames"] == [1, 5] and j["frames_present"] == [[1, 5]], j
PY
grep -q "Initial_Frame=1" "$T/m/scene.ini" && grep -q "Final_Frame=5" "$T/m/scene.ini" &&
  ok "scene.ini renders frames 1-5" || bad "scene.ini: $(grep Frame "$T/m/scene.ini")"

# Refused: other targets, other inputs (the scene edited); the folder unchanged.
state "$T/m" >"$T/before"
expect_error 1 "holds frames 1-5 of other inputs (targets); this run writes 2 only: write every frame it holds or remove the folder" -- \
  "$WATERCAST" --quiet export "$S" --to pov -o "$T/m" --frames 2
cp "$S" "$T/scene.orig"
sed -i 's/"height_scale": 0.2/"height_scale": 0.25/' "$S"
expect_error 1 "holds frames 1-5 of other inputs (scene_content); this run writes 2-3 only" -- \
  "$WATERCAST" --quiet export "$S" --to pov,vdb,exr -o "$T/m" --frames 2-3
state "$T/m" >"$T/after"
cmp -s "$T/before" "$T/after" && ok "the refused runs changed nothing (listing, checksums, inodes)" || bad "the folder changed"
cp "$T/scene.orig" "$S"

# Blender: 1-3 then 4-5 (the point cache rebuilt from every frame), and a gap.
run --to blender -o "$T/bref" || bad "blender one-shot: $(cat "$T/err")"
run --to blender -o "$T/bl" --frames 1-3 && run --to blender -o "$T/bl" --frames 4-5 || bad "blender pieces: $(cat "$T/err")"
why=$(same_dirs "$T/bref" "$T/bl") && ok "blender: pieces 1-3, 4-5 = the one-shot folder (water.pc2, blender.json, cmp)" ||
  bad "blender pieces vs one-shot: $why"
run --to blender -o "$T/gap" --frames 1-2 && run --to blender -o "$T/gap" --frames 4-5 || bad "blender gap: $(cat "$T/err")"
python3 - "$T/gap" "$T/bref" <<'PY' && ok "blender gap: water.pc2 of 5 samples from frame 1, frame 3 holds frame 2; blender.json 1-5" || bad "blender gap"
import json, struct, sys
def pc2(d):
    b = open(d + "/water.pc2", "rb").read()
    magic, ver, n, start, rate, samples = struct.unpack("<12siiffi", b[:32])
    size = 12 * n
    return (n, start, samples), [b[32 + k * size : 32 + (k + 1) * size] for k in range(samples)]
(n, start, samples), gap = pc2(sys.argv[1])
_, ref = pc2(sys.argv[2])
assert (start, samples) == (1.0, 5), (start, samples)
assert gap[2] == gap[1] == ref[1] and gap[3] == ref[3] and gap[4] == ref[4] and gap[0] == ref[0]
assert json.load(open(sys.argv[1] + "/blender.json"))["frames"] == [1, 5]
assert json.load(open(sys.argv[1] + "/export.json"))["frames_present"] == [[1, 2], [4, 5]]
PY
"$WATERCAST" --quiet author "$S" -o "$T/au" >/dev/null 2>"$T/err" || bad "author: $(cat "$T/err")"
timeout 300 blender -b --factory-startup --python "$T/bl/load.py" --python "$SOURCE_DIR/tests/cli/export_blender_check.py" \
  -- "$T/au" 1,2,3,4,5 - >"$T/blender.log" 2>&1
got=$(awk '/^WATERCAST_VERTICES/ {print $4, $5}' "$T/blender.log")
[ "$got" = "1 5" ] && ok "Blender: frames 1-5" || bad "Blender reports frames '$got': $(grep -v '^$' "$T/blender.log" | tail -5)"
n=0
while read -r _ f _ pe _; do
  awk -v p="$pe" 'BEGIN {exit !(p <= 1e-6)}' && n=$((n + 1)) || bad "Blender frame $f: position error $pe"
done < <(grep '^WATERCAST_FRAME' "$T/blender.log")
[ "$n" = 5 ] && ok "Blender: the merged water at frames 1-5 is author's PLY (max error <= 1e-6)" || bad "$n of 5 frames checked"

# kill -9 during a merge (frames 3-8 onto 1-2 of a larger scene), then --resume.
sed 's/"frames": "1-5"/"frames": "1-8"/; s/"subdivision": 1/"subdivision": 2/' "$T/scene.orig" >"$T/s/big.json"
B=$T/s/big.json
"$WATERCAST" --quiet export "$B" --to pov -o "$T/kref" >/dev/null 2>"$T/err" || bad "big one-shot: $(cat "$T/err")"
"$WATERCAST" --quiet export "$B" --to pov -o "$T/kbase" --frames 1-2 >/dev/null 2>"$T/err" || bad "big 1-2: $(cat "$T/err")"
killed=
p=$(partial "$T/k")
for try in 1 2 3 4 5; do
  rm -rf "$T/k" "$p" && cp -a "$T/kbase" "$T/k"
  state "$T/k" >"$T/kbefore"
  "$WATERCAST" --quiet export "$B" --to pov -o "$T/k" --frames 3-8 >/dev/null 2>&1 &
  pid=$!
  while kill -0 "$pid" 2>/dev/null; do
    count_files "$p" 'water.*.inc'
    if [ "$COUNT" -ge 2 ] && [ "$COUNT" -lt 6 ]; then kill -9 "$pid"; wait "$pid" 2>/dev/null; killed=$COUNT; break; fi
    sleep 0.02
  done
  wait "$pid" 2>/dev/null
  [ -n "$killed" ] && break
done
if [ -n "$killed" ]; then
  state "$T/k" >"$T/kafter"
  cmp -s "$T/kbefore" "$T/kafter" && ok "killed with $killed of 6 new frames written: the folder is as it was (listing, checksums, inodes)" ||
    bad "the killed merge changed the folder"
  "$WATERCAST" --quiet export "$B" --to pov -o "$T/k" --frames 3-8 --resume >"$T/out" 2>"$T/err" || bad "--resume: $(cat "$T/err")"
  grep -q "^resume: kept frames .* (.* written anew)$" "$T/out" && grep -qx "$T/k: kept frames 1-2 of the existing output, writing 3-8" "$T/out" &&
    ok "--resume said: $(tr '\n' ';' <"$T/out")" || bad "--resume said: $(cat "$T/out")"
  why=$(same_dirs "$T/kref" "$T/k") && ok "resumed merge = the one-shot export of 1-8 (cmp)" || bad "resumed merge: $why"
  [ ! -e "$p" ] && ok "no partial folder left" || bad "partial folder left"
else
  bad "could not kill the merge in the middle"
fi
no_leftovers "$T"
finish
