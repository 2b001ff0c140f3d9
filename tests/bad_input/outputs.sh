# Bad-input matrix, outputs: every verb that writes, given an output it cannot write: inside
# a folder that does not exist, under a regular file (file/out), in /proc (no one can create
# entries there, root included), an existing folder where a file goes, a file where a folder
# goes, and a wrong extension (exit 2). One error line naming the output, nothing created.
. "$(dirname "$0")/lib.bash"
need_tools
make_patch "$T/p/good" 24 16 4 10 1 || { bad "make_patch"; finish; }
scene_over good p/good
: >"$T/file"
mkdir -p "$T/folder.exr" "$T/folder.flo" "$T/folder.png"
proc="/proc/watercast-test-$$"

# writer EXT -o... : runs one verb with each unwritable output ending in EXT.
outputs() {
  local ext=$1
  shift
  local o
  for o in "$T/nowhere/out$ext" "$T/file/out$ext" "$proc/out$ext" "$proc$ext"; do
    bad_case 1 "$o" -- "$@" "$o"
  done
  [ ! -e "$T/nowhere" ] || bad "created $T/nowhere"
}
outputs .exr wcast sfs "$IMG1" -o
outputs .flo wcast flow "$IMG1" "$IMG2" -o
outputs "" wcast recon "$LAKE" --frames 1-3 -o
outputs .png wcast view "$T/p/good" -o
outputs "" wcast author "$T/good.json" -o

# A folder where a file goes, a file where a folder goes.
bad_case 1 "$T/folder.exr" -- wcast sfs "$IMG1" -o "$T/folder.exr"
bad_case 1 "$T/folder.flo" -- wcast flow "$IMG1" "$IMG2" -o "$T/folder.flo"
bad_case 1 "$T/folder.png" -- wcast view "$T/p/good" -o "$T/folder.png"
bad_case 1 "$T/file" -- wcast recon "$LAKE" --frames 1-3 -o "$T/file"
bad_case 1 "$T/file" -- wcast author "$T/good.json" -o "$T/file"
[ -f "$T/file" ] && [ ! -s "$T/file" ] || bad "$T/file was replaced"
# The input as the output.
bad_case 1 "$T/p/good" -- wcast author "$T/good.json" -o "$T/p/good"
[ -f "$T/p/good/patch.json" ] || bad "author replaced its own input patch"

# Wrong or missing extensions and empty names: usage errors.
bad_case 2 "-o" -- wcast sfs "$IMG1" -o "$T/out.png"
bad_case 2 "-o" -- wcast sfs "$IMG1" -o ""
bad_case 2 "-o" -- wcast flow "$IMG1" "$IMG2" -o "$T/out.exr"
bad_case 2 "-o" -- wcast view "$T/p/good" -o "$T/out.exr"
bad_case 2 "-o" -- wcast recon "$LAKE" -o ""
bad_case 2 "-o" -- wcast author "$T/good.json" -o ""
finish
