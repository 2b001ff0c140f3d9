# every_verb_on FILE CODE PATTERN: runs every verb with FILE where its main input goes
# (recon's VIDEO, sfs's IMAGE, flow's FRAME1 and FRAME2, info's and view's PATCH, author's
# SCENE) and expects each to fail with CODE, naming PATTERN. Needs make_patches (the good
# patch) for nothing: the other inputs are the bundled footage and images.
every_verb_on() {
  local f=$1 code=$2 pat=$3
  bad_case "$code" "$pat" -- wcast recon "$f" -o "$T/out_patch"
  bad_case "$code" "$pat" -- wcast sfs "$f" -o "$T/out.exr"
  bad_case "$code" "$pat" -- wcast flow "$f" "$IMG2" -o "$T/out.flo"
  bad_case "$code" "$pat" -- wcast flow "$IMG1" "$f" -o "$T/out.flo"
  bad_case "$code" "$pat" -- wcast info "$f" --check
  bad_case "$code" "$pat" -- wcast view "$f" -o "$T/out.png"
  bad_case "$code" "$pat" -- wcast author "$f" -o "$T/out_dir"
  for o in "$T/out_patch" "$T/out.exr" "$T/out.flo" "$T/out.png" "$T/out_dir"; do
    [ ! -e "$o" ] || { bad "$f: left $o behind"; rm -rf "$o"; }
  done
}
