# Helpers for the bad-input matrix (tests/bad_input/*.sh, each a CTest test bad_input.<name>).
# Source this: it sources tests/cli/lib.bash (expect_error: exit status, exactly one
# "watercast: error:" line naming the culprit, no new files in $T) and need_tool and builds the inputs the
# scripts need, at test time, from the bundled footage and images.
. "$(dirname "${BASH_SOURCE[0]}")/../cli/lib.bash"
. "$(dirname "${BASH_SOURCE[0]}")/../cli/author_lib.bash"

LAKE="$SHARED_DATA/video/lake_ripples_100x100.mp4"
need_data "$LAKE"
IMG1="$SHARED_DATA/flow/Venus/frame10.png"
IMG2="$SHARED_DATA/flow/Venus/frame11.png"
wcast() { "$WATERCAST" --quiet "$@"; }

need_tools() {
  need_tool oiiotool "openimageio-tools: the bad images and patches are made with it"
  need_tool ffmpeg "the damaged videos are made with it"
}

# Runs a case: expect_error (exit status, one error line naming the culprit, and nothing new
# in the scratch folder: no output, no temporary, no partial folder).
# bad_case CODE PATTERN -- command...
bad_case() { expect_error "$@"; }

# The damaged videos of scripts/make-bad-videos in $T/v, and a folder $T/v/dir.mp4.
make_videos() {
  "$SOURCE_DIR/scripts/make-bad-videos" "$T/v" >/dev/null || { bad "make-bad-videos failed"; finish; }
  mkdir -p "$T/v/dir.mp4"
}

# Bad images in $T/i: empty.png, text.png, truncated.png, tiny.png (2x2), dir.png,
# nan.exr and inf.exr (float, one pixel non-finite), big.png (64x64 to pair with a 584x388).
make_images() {
  mkdir -p "$T/i"
  : >"$T/i/empty.png"
  printf 'not an image\n' >"$T/i/text.png"
  head -c 2000 "$IMG1" >"$T/i/truncated.png"
  oiiotool --pattern constant:color=0.5 2x2 1 -d uint8 -o "$T/i/tiny.png"
  oiiotool --pattern constant:color=0.5 64x64 1 -d uint8 -o "$T/i/small.png"
  mkdir -p "$T/i/dir.png"
  oiiotool --pattern constant:color=nan 1x1 1 --pattern noise:type=uniform:min=0:max=1 16x16 1 \
    --paste +5+3 -d float -o "$T/i/nan.exr"
  oiiotool --pattern constant:color=inf 1x1 1 --pattern noise:type=uniform:min=0:max=1 16x16 1 \
    --paste +5+3 -d float -o "$T/i/inf.exr"
}

# Patches in $T/p (24x16, 4 frames): good, and ones broken in one way each.
make_patches() {
  make_patch "$T/p/good" 24 16 4 10 1 || { bad "make_patch"; finish; }
  local d
  for d in nan inf size lies_w lies_h lies_frames missing_frame frame_dir json_dir no_json \
    bad_channel; do
    cp -r "$T/p/good" "$T/p/$d"
  done
  # Frame 2: NaN in channel height at pixel (7,3); +Inf in vel.u at (0,0) (the file's
  # channels are in the order foam, height, sfs, vel.u, vel.v).
  oiiotool --pattern constant:color=0,nan,0,0,0 1x1 5 --chnames foam,height,sfs,vel.u,vel.v \
    "$T/p/good/frame.0002.exr" --paste +7+3 -d float -d foam=half -o "$T/p/nan/frame.0002.exr"
  oiiotool "$T/p/good/frame.0002.exr" --addc 0,0,0,inf,0 -d float -d foam=half \
    -o "$T/p/inf/frame.0002.exr"
  # Frame 3 of another size than the others (and than patch.json says).
  oiiotool "$T/p/good/frame.0003.exr" --resize 20x16 -d float -d foam=half \
    -o "$T/p/size/frame.0003.exr"
  sed -i 's/"width": 24/"width": 30/' "$T/p/lies_w/patch.json"
  sed -i 's/"height": 16/"height": 12/' "$T/p/lies_h/patch.json"
  sed -i 's/"frames": 4/"frames": 6/' "$T/p/lies_frames/patch.json"
  rm "$T/p/missing_frame/frame.0002.exr"
  rm "$T/p/frame_dir/frame.0002.exr" && mkdir "$T/p/frame_dir/frame.0002.exr"
  rm "$T/p/json_dir/patch.json" && mkdir "$T/p/json_dir/patch.json"
  rm "$T/p/no_json/patch.json"
  oiiotool "$T/p/good/frame.0002.exr" --ch height,sfs,vel.u,foam -d float -d foam=half \
    -o "$T/p/bad_channel/frame.0002.exr"
}

# A scene over patch DIR (relative to $T): scene_over NAME DIR → $T/NAME.json.
scene_over() {
  printf '{"sources": {"a": "%s"}, "surface": {"source": "a"}}\n' "$2" >"$T/$1.json"
}

# Hostile JSON texts in $T/j/NAME.json: deep (10^5 levels), huge (1e999), empty, binary,
# array, trailing comma, truncated, nul bytes, a 1e9 integer, a string where numbers go.
make_hostile_json() {
  mkdir -p "$T/j"
  local n=100000
  { head -c $n /dev/zero | tr '\0' '['; head -c $n /dev/zero | tr '\0' ']'; } >"$T/j/deep_array.json"
  { printf '{"a":'; for _ in $(seq 1 2000); do printf '{"a":'; done; printf '1'
    head -c 2001 /dev/zero | tr '\0' '}'; } >"$T/j/deep_object.json"
  : >"$T/j/empty.json"
  head -c 4096 /dev/urandom >"$T/j/binary.json"
  printf '[1, 2, 3]\n' >"$T/j/array.json"
  printf '"just a string"\n' >"$T/j/string.json"
  printf '{"a": 1,}\n' >"$T/j/trailing_comma.json"
  printf '{"format": "watercast-patch", "version": 1, "wid' >"$T/j/truncated.json"
  printf '{"a": 1}\0\0\0' >"$T/j/nul.json"
  printf 'null\n' >"$T/j/null.json"
}
