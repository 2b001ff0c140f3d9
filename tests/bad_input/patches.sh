# Bad-input matrix, patches: frames with NaN or Inf, frames of another size, patch.json that
# lies about width, height or frames, a missing frame, a folder where a frame or patch.json
# belongs, a frame missing a channel. info --check, view and author (through a scene) each
# give one error line naming the file (and frame, channel, pixel), exit 1, no output.
. "$(dirname "$0")/lib.bash"
need_tools
make_patches

wcast info "$T/p/good" --check >/dev/null && ok "the good patch checks" || bad "good patch fails info --check"
scene_over good p/good
wcast author "$T/good.json" -o "$T/out_good" >/dev/null && ok "the good patch authors" || bad "good patch fails author"
rm -rf "$T/out_good"

# case NAME FRAME PATTERN: info --check, view --frame FRAME and author all fail naming PATTERN.
case_patch() {
  local name=$1 frame=$2 pat=$3
  bad_case 1 "$pat" -- wcast info "$T/p/$name" --check
  bad_case 1 "$pat" -- wcast view "$T/p/$name" -o "$T/out.png" --frame "$frame"
  scene_over "s_$name" "p/$name"
  bad_case 1 "$pat" -- wcast author "$T/s_$name.json" -o "$T/out_$name"
  [ ! -e "$T/out.png" ] && [ ! -e "$T/out_$name" ] || bad "$name: output left behind"
}
case_patch nan 2 "$T/p/nan/frame.0002.exr: channel height has a non-finite value at pixel (7,3)"
case_patch inf 2 "$T/p/inf/frame.0002.exr: channel vel.u has a non-finite value"
case_patch size 3 "$T/p/size/frame.0003.exr: frame is 20x16, patch.json says 24x16"
case_patch lies_w 1 "$T/p/lies_w/frame.0001.exr: frame is 24x16, patch.json says 30x16"
case_patch lies_h 1 "$T/p/lies_h/frame.0001.exr: frame is 24x16, patch.json says 24x12"
case_patch lies_frames 1 "$T/p/lies_frames/frame.0006.exr: missing (patch.json says 6 frames)"
case_patch missing_frame 2 "$T/p/missing_frame/frame.0002.exr"
case_patch frame_dir 2 "$T/p/frame_dir/frame.0002.exr"
case_patch json_dir 1 "$T/p/json_dir/patch.json: is a folder"
case_patch no_json 1 "$T/p/no_json/patch.json: no such file"
case_patch bad_channel 2 "$T/p/bad_channel/frame.0002.exr: missing channel vel.v"
# A patch folder that is a file, and a path that does not exist.
: >"$T/p/file"
case_patch file 1 "$T/p/file"
case_patch nowhere 1 "$T/p/nowhere"
finish
