# Helpers for the author CLI tests (source after lib.bash).
# make_patch DIR W H FRAMES FPS [SEED]: a synthetic water patch (docs/formats.md) whose five
# channels are uniform noise in [-0.5, 0.5] (foam in [0, 1]), written with oiiotool
# (openimageio-tools, installed by scripts/setup).
make_patch() {
  local d=$1 w=$2 h=$3 n=$4 fps=$5 seed=${6:-1}
  mkdir -p "$d"
  oiiotool --frames "1-$n" --framepadding 4 \
    --pattern "noise:type=uniform:min=-0.5:max=0.5:seed={FRAME_NUMBER+$((seed * 1000))}" \
    "${w}x${h}" 4 --chnames height,sfs,vel.u,vel.v \
    --pattern "noise:type=uniform:min=0:max=1:seed={FRAME_NUMBER+$((seed * 1000 + 500))}" \
    "${w}x${h}" 1 --chnames foam --chappend -d float -d foam=half -o "$d/frame.#.exr" || return 1
  cat >"$d/patch.json" <<JSON
{"format": "watercast-patch", "version": 1, "width": $w, "height": $h, "frames": $n, "fps": $fps,
 "method": "synthetic"}
JSON
}

# ply_vertices FILE / ply_faces FILE: the counts in a PLY header.
ply_vertices() { head -c 2000 "$1" | tr -d '\0' | awk '/^element vertex/ {print $3; exit}'; }
ply_faces() { head -c 2000 "$1" | tr -d '\0' | awk '/^element face/ {print $3; exit}'; }
