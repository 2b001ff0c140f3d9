# watercast recon on bad input: each case is one "watercast: error:" line naming the culprit,
# exit 1 (bad file) or 2 (bad flag value), and no patch or temporary left behind.
. "$(dirname "$0")/lib.bash"

bad_dir="$T/bad"
"$SOURCE_DIR/scripts/make-bad-videos" "$bad_dir" || { bad "make-bad-videos failed"; finish; }
lake="$SHARED_DATA/video/lake_ripples_100x100.mp4"
mkdir -p "$T/out"
out="$T/out/patch"

# check_clean: after a failure, no patch and nothing hidden in the output folder.
check_clean() {
  if [ -e "$out" ]; then bad "a patch was left at $out"; rm -rf "$out"; fi
  no_leftovers "$T/out"
  no_leftovers "$bad_dir"
}

recon() { "$WATERCAST" --quiet recon "$@"; }

# Files that are not (whole) videos: exit 1, the file named.
expect_error 1 "$T/missing.mp4" -- recon "$T/missing.mp4" -o "$out"
check_clean
expect_error 1 "$bad_dir/noise.avi" -- recon "$bad_dir/noise.avi" -o "$out"
check_clean
expect_error 1 "not a video" -- recon "$bad_dir/text.mp4" -o "$out"
check_clean
expect_error 1 "empty" -- recon "$bad_dir/empty.mp4" -o "$out"
check_clean
expect_error 1 "truncated" -- recon "$bad_dir/truncated.mp4" -o "$out"
check_clean
expect_error 1 "truncated" -- recon "$bad_dir/truncated.avi" -o "$out" --method basic
check_clean
grep -q "decoding stopped after [0-9]* frames" "$T/.stderr" && ok "says how many frames were read" ||
  bad "truncated: no frame count in $(cat "$T/.stderr")"
expect_error 1 "only 1 frame" -- recon "$bad_dir/one_frame.mp4" -o "$out"
check_clean
expect_error 1 "2x2" -- recon "$bad_dir/tiny_2x2.avi" -o "$out"
check_clean
expect_error 1 "is a folder" -- recon "$bad_dir" -o "$out"
check_clean

# Bad flag values: exit 2, the flag named.
expect_error 2 "--roi" -- recon "$lake" -o "$out" --roi 50,50,60,20
check_clean
grep -q "100x100" "$T/.stderr" && ok "--roi error gives the frame size" || bad "no frame size"
expect_error 2 "--roi" -- recon "$lake" -o "$out" --roi 10,10,4,40
expect_error 2 "--roi" -- recon "$lake" -o "$out" --roi 10,10,40
expect_error 2 "--frames" -- recon "$bad_dir/short.mp4" -o "$out" --frames 5-12
check_clean
grep -q "10 frames" "$T/.stderr" && ok "--frames error gives the frame count" || bad "no count"
expect_error 2 "--frames" -- recon "$lake" -o "$out" --frames 10-5
expect_error 2 "--frames" -- recon "$lake" -o "$out" --frames 7
expect_error 2 "--frames" -- recon "$lake" -o "$out" --frames 0-4
expect_error 2 "--rectify" -- recon "$lake" -o "$out" --rectify 10,10,90,10,40,40,10,90 \
  --rectify-size 32,32
check_clean
grep -q "not convex" "$T/.stderr" && ok "non-convex quad named" || bad "not 'not convex'"
expect_error 2 "anticlockwise" -- recon "$lake" -o "$out" --rectify 10,10,10,90,90,90,90,10 \
  --rectify-size 32,32
expect_error 2 "outside" -- recon "$lake" -o "$out" --rectify 10,10,120,10,90,90,10,90 \
  --rectify-size 32,32
expect_error 2 "--rectify-size" -- recon "$lake" -o "$out" --rectify 10,10,90,10,90,90,10,90
expect_error 2 "--rectify" -- recon "$lake" -o "$out" --rectify 10,10,90,10,90,90,10,90 \
  --rectify-size 32,32 --roi 0,0,50,50
expect_error 2 "--method" -- recon "$lake" -o "$out" --method sideways
expect_error 2 "--sigma" -- recon "$lake" -o "$out" --sigma -1
expect_error 2 "--sigma" -- recon "$lake" -o "$out" --sigma abc
expect_error 2 "--temporal-mean" -- recon "$lake" -o "$out" --temporal-mean maybe
expect_error 2 "--foam-threshold" -- recon "$lake" -o "$out" --foam-threshold 1.5
expect_error 2 "--light" -- recon "$lake" -o "$out" --light 0,0
check_clean

# Output that cannot be written: exit 1, the output named, nothing created.
expect_error 1 "$T/nowhere/patch" -- recon "$lake" -o "$T/nowhere/patch" --frames 1-3
[ -e "$T/nowhere" ] && bad "created $T/nowhere" || ok "no folder created"
touch "$T/out/file"
expect_error 1 "$T/out/file" -- recon "$lake" -o "$T/out/file" --frames 1-3
rm -f "$T/out/file"
if [ "$(id -u)" -ne 0 ]; then
  mkdir -p "$T/ro" && chmod 555 "$T/ro"
  expect_error 1 "$T/ro/patch" -- recon "$lake" -o "$T/ro/patch" --frames 1-3
  [ -z "$(ls -A "$T/ro")" ] && ok "read-only folder left empty" || bad "wrote into $T/ro"
  chmod 755 "$T/ro"
else
  # root writes through permission bits: use a folder no one can create entries in.
  expect_error 1 "/proc/watercast-test-$$" -- recon "$lake" -o "/proc/watercast-test-$$" \
    --frames 1-3
fi
check_clean
finish
