#!/usr/bin/env bash
# Byte-identical outputs of two programs (a refactoring must change no output):
#   bench/byte_identical_check.sh BEFORE AFTER
# For each program: the seven regression images (tests/cli/render_refs.bash: the test scene of
# tests/cli/render_lib.bash, its patch reconstructed by the program, frame 2, 64x36, 16 spp,
# seed 1, one per style); every bundled scene (scenes/*.json at subdivision 0, as
# tests/cli/scene_lib.bash runs them) authored for frames 1-2, and its frame 1 rendered at 64x36,
# 2 spp; one export per target (exr, vdb, pov, blender; frames 1-2) of the test scene. Each
# program runs in the same folder (so the absolute paths written into files are the same), with
# its own shot cache (its entries are keyed by the program); the recon cache is shared.
# The test scene's patch each program reconstructs is compared (recon/lake.patch); the scene
# is rendered and exported from one copy of BEFORE's, its mtimes set to 0 (an image's settings
# hash names its inputs' size and mtime). Compared: every file with `cmp`, the export folders
# with `diff -r`. Left out, and why: .watercast-frames.json (the resume record: it names the
# program's and the inputs' identity); in patch.json and author.json the run times ("seconds",
# "stage_seconds"): compared without them; in author.json the names of the recon cache's
# entries (keyed by the program: each program reconstructs the scenes' footage itself, and its
# frames are compared through the authored meshes); in a PNG the settings hash (the text chunks
# "watercast:settings" and "Description": the hash covers the program, so that a resumed render
# never mixes two programs' frames): every other chunk, the pixels included, is compared; in a
# .vdb file bytes 22-57, the random UUID OpenVDB writes into each file's header. Exit 0 when
# everything matches.
# KEEP=DIR keeps the outputs there (and reuses DIR/before when it is complete).
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 BEFORE AFTER (two watercast programs)" >&2; exit 2; }
BEFORE=$(realpath "$1") AFTER=$(realpath "$2")
cd "$(dirname "$0")/.."
export SOURCE_DIR="$PWD"
W=${KEEP:-$(mktemp -d)}
T=$W  # same_file's scratch files
mkdir -p "$W"
[ -n "${KEEP:-}" ] || trap 'rm -rf "$W"' EXIT
bad() { echo "FAIL: $*" >&2; return 1; }
. tests/cli/render_refs.bash
. tests/cli/scene_level0.bash
. tests/cli/render_lib.bash
. tests/cli/resume_lib.bash  # same_file: cmp, patch.json and author.json without their run times
cp -r scenes "$W/scenes.tmp" 2>/dev/null || true
[ -d "$W/scenes" ] || { mv "$W/scenes.tmp" "$W/scenes"; for f in "$W"/scenes/*.json; do scene_level0 "$f"; done; }
rm -rf "$W/scenes.tmp"
export WATERCAST_RECON_CACHE="$W/cache"

outputs() {  # outputs PROGRAM DIR: all outputs of PROGRAM, made in $W/run, moved to DIR
  export WATERCAST=$1 WATERCAST_SHOT_CACHE="$W/run/shot"
  local d="$W/run" style f n to
  [ -f "$2/.done" ] && return
  rm -rf "$d" "$2" && mkdir -p "$d/refs" "$d/author" "$d/scenes" "$d/export"
  render_scene "$d/s"
  mkdir -p "$d/recon" && mv "$d/s/lake.patch" "$d/recon/"
  [ -d "$W/lake.patch" ] || { cp -r "$d/recon/lake.patch" "$W/" && touch -d @0 "$W/lake.patch"/*; }
  cp -a "$W/lake.patch" "$d/s/" && touch -d @0 "$d"/s/*.obj "$d"/s/*.mtl
  for line in "${REF_STYLES[@]}"; do
    read -r style _ <<<"$line"
    render_ref "$d/s/scene.json" "$style" "$d/refs/$style.png"
  done
  for f in "$W"/scenes/*.json; do
    n=$(basename "$f" .json)
    "$WATERCAST" --quiet author "$f" -o "$d/author/$n" --frames 1-2 >/dev/null 2>"$d/err"
    scene_ref_render "$f" "$d/scenes/$n.####.png" >/dev/null 2>"$d/err"
  done
  for to in exr vdb pov blender; do
    "$WATERCAST" --quiet export "$d/s/scene.json" --to "$to" -o "$d/export/$to" --frames 1-2 \
      >/dev/null 2>"$d/err"
  done
  rm "$d/err"
  touch "$d/.done"
  mv "$d" "$2"
}
t0=$(date +%s)
outputs "$BEFORE" "$W/before"
t1=$(date +%s)
outputs "$AFTER" "$W/after"
t2=$(date +%s)
echo "outputs: before $((t1 - t0)) s, after $((t2 - t1)) s (in $W)"

# same_output A B: same_file, but for a PNG's settings hash and author.json's recon cache names.
same_output() {
  case $1 in
    *.png | */author.json) python3 - "$1" "$2" <<'PY' ;;
import json, re, struct, sys
def png(f):  # the chunks but the settings hash's
    d, out = open(f, "rb").read(), []
    i = 8
    while i < len(d):
        n = struct.unpack(">I", d[i:i + 4])[0]
        t, c = d[i + 4:i + 8], d[i + 8:i + 8 + n]
        if not (t == b"tEXt" and c.split(b"\0")[0] in (b"watercast:settings", b"Description")):
            out.append((t, c))
        i += 12 + n
    return [d[:8]] + out
def author(f):  # without run times and the recon cache's keys
    t = re.sub(r"-[0-9a-f]{16}\.patch", "-KEY.patch", open(f).read())
    j = json.loads(t)
    j.pop("seconds", None)
    return j
get = png if sys.argv[1].endswith(".png") else author
sys.exit(0 if get(sys.argv[1]) == get(sys.argv[2]) else 1)
PY
    *) same_file "$1" "$2" ;;
  esac
}
fails=0 n=0
list() { (cd "$1" && find . -type f ! -name .watercast-frames.json ! -path './export/*' ! -path './shot/*' | sort); }
while IFS= read -r rel; do
  n=$((n + 1))
  same_output "$W/before/$rel" "$W/after/$rel" || { bad "$rel differs" || true; fails=$((fails + 1)); }
done < <(list "$W/before")
[ "$(list "$W/before")" = "$(list "$W/after")" ] ||
  { bad "the two programs wrote different files" || true; fails=$((fails + 1)); }
echo "cmp: $n files (images, meshes, foam, objects, set pieces, the patch), $fails differ"
for to in exr vdb pov blender; do
  ok=1
  diff -r -x .watercast-frames.json -x '*.vdb' "$W/before/export/$to" "$W/after/export/$to" \
    >"$W/diff_$to" 2>&1 || ok=0
  for f in "$W/before/export/$to"/*.vdb; do  # all but the UUID (bytes 22-57)
    [ -e "$f" ] || continue
    g="$W/after/export/$to/$(basename "$f")"
    { cmp -s -n 21 "$f" "$g" && cmp -s -i 57 "$f" "$g"; } || { echo "$f differs" >>"$W/diff_$to"; ok=0; }
  done
  if [ $ok = 1 ]; then
    echo "diff -r export/$to: identical ($(find "$W/before/export/$to" -type f | wc -l) files)"
  else
    bad "export/$to differs: $(head -3 "$W/diff_$to" | tr '\n' ' ')" || true
    fails=$((fails + 1))
  fi
done
[ "$fails" -eq 0 ] && echo "byte-identical: yes" || { echo "byte-identical: NO ($fails)"; exit 1; }
