# Bad-input matrix, files: every verb given a damaged, tiny, fake or missing video, a damaged
# image and a folder where a file belongs. Each is one error line naming the file, exit 1,
# no output.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/lib_verbs.bash"
need_tools
make_videos
make_images

# Videos (and things named like videos) in every verb's input slot.
for f in text.mp4 empty.mp4 noise.avi truncated.mp4 truncated.avi one_frame.mp4 tiny_2x2.avi \
  dir.mp4; do
  every_verb_on "$T/v/$f" 1 "$T/v/$f"
done
every_verb_on "$T/missing.mp4" 1 "$T/missing.mp4"
# Images in every verb's input slot (recon reads videos, so a PNG is "not a video").
for f in empty.png text.png truncated.png dir.png nan.exr inf.exr; do
  every_verb_on "$T/i/$f" 1 "$T/i/$f"
done
# What recon says about them in particular.
bad_case 1 "empty" -- wcast recon "$T/v/empty.mp4" -o "$T/out_patch"
bad_case 1 "truncated" -- wcast recon "$T/v/truncated.mp4" -o "$T/out_patch"
bad_case 1 "only 1 frame" -- wcast recon "$T/v/one_frame.mp4" -o "$T/out_patch"
bad_case 1 "2x2" -- wcast recon "$T/v/tiny_2x2.avi" -o "$T/out_patch"
bad_case 1 "is a folder" -- wcast recon "$T/v/dir.mp4" -o "$T/out_patch"
bad_case 1 "non-finite" -- wcast sfs "$T/i/nan.exr" -o "$T/out.exr"
bad_case 1 "(5,3)" -- wcast sfs "$T/i/inf.exr" -o "$T/out.exr"
# Tiny images are valid input for sfs and flow (both are defined from 1x1 up): they work.
wcast sfs "$T/i/tiny.png" -o "$T/tiny.exr" && [ -s "$T/tiny.exr" ] && ok "sfs of a 2x2 image" ||
  bad "sfs of a 2x2 image failed"
wcast flow "$T/i/tiny.png" "$T/i/tiny.png" -o "$T/tiny.flo" >/dev/null && [ -s "$T/tiny.flo" ] &&
  ok "flow of 2x2 images" || bad "flow of 2x2 images failed"
rm -f "$T/tiny.exr" "$T/tiny.flo"
# Frames that disagree in size.
bad_case 1 "$T/i/small.png" -- wcast flow "$IMG1" "$T/i/small.png" -o "$T/out.flo"
bad_case 1 "$T/i/tiny.png" -- wcast flow "$T/i/tiny.png" "$T/i/small.png" -o "$T/out.flo"
finish
