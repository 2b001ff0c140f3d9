# watercast sfs (docs/interfaces.md): raw Tsai-Shah depth of one image as a float EXR with
# channel Y; every bad input gives one error line, the right exit status and no file.
. "$(dirname "$0")/lib.bash"
M="$SHARED_DATA/sfs/mozart"
mkdir "$T/out"

# The default run on the frontal Mozart image: 256x256, one float channel Y.
if "$WATERCAST" --quiet sfs "$M/frontal.png" -o "$T/out/z.exr" 2>"$T/err"; then
  ok "sfs frontal.png"
else
  bad "sfs frontal.png failed: $(cat "$T/err")"
fi
info=$(oiiotool --info -v "$T/out/z.exr" 2>&1)
echo "$info" | grep -q "256 x  *256, 1 channel, float" && ok "256x256, 1 float channel" ||
  bad "unexpected EXR: $info"
echo "$info" | grep -q "channel list: Y$" && ok "channel Y" || bad "channel list: $info"
# Raw depths, not normalised: the frontal light gives a range far outside [0,1].
stats=$(oiiotool --stats "$T/out/z.exr" 2>&1)
min=$(echo "$stats" | sed -n 's/.*Stats Min: *\([-0-9.e+]*\).*/\1/p' | head -1)
max=$(echo "$stats" | sed -n 's/.*Stats Max: *\([-0-9.e+]*\).*/\1/p' | head -1)
if awk -v a="$min" -v b="$max" 'BEGIN { exit !(a < -10 && b > 1) }'; then
  ok "raw range $min..$max"
else
  bad "raw range $min..$max"
fi
# --iterations and --light change the result; the same arguments give the same bytes.
"$WATERCAST" --quiet sfs "$M/light03.png" -o "$T/out/a.exr" --iterations 5 \
  --light 0.00903265,-0.25866138,0.96592583 || bad "sfs with --light"
"$WATERCAST" --quiet sfs "$M/light03.png" -o "$T/out/b.exr" --iterations=5 \
  --light=0.00903265,-0.25866138,0.96592583 || bad "sfs with --light="
cmp -s "$T/out/a.exr" "$T/out/b.exr" && ok "deterministic" || bad "two runs differ"
"$WATERCAST" --quiet sfs "$M/light03.png" -o "$T/out/c.exr" --iterations 1 \
  --light 0.00903265,-0.25866138,0.96592583 || bad "sfs --iterations 1"
cmp -s "$T/out/a.exr" "$T/out/c.exr" && bad "--iterations has no effect" || ok "--iterations used"
"$WATERCAST" sfs --help | grep -q -- "--light" && ok "sfs --help" || bad "sfs --help"
rm -f "$T/out/"*

# Bad input: one line, exit 1 or 2, nothing left in $T/out.
F="$M/frontal.png"
O="$T/out/z.exr"
expect_error 2 "--iterations" -- "$WATERCAST" sfs "$F" -o "$O" --iterations 0
expect_error 2 "--iterations" -- "$WATERCAST" sfs "$F" -o "$O" --iterations -3
expect_error 2 "--iterations" -- "$WATERCAST" sfs "$F" -o "$O" --iterations=-3
expect_error 2 "--iterations" -- "$WATERCAST" sfs "$F" -o "$O" --iterations 2.5
expect_error 2 "--iterations" -- "$WATERCAST" sfs "$F" -o "$O" --iterations many
expect_error 2 "--light" -- "$WATERCAST" sfs "$F" -o "$O" --light 0,0,0
expect_error 2 "Sz must not be 0" -- "$WATERCAST" sfs "$F" -o "$O" --light 0.3,0.2,0
expect_error 2 "--light" -- "$WATERCAST" sfs "$F" -o "$O" --light 1,2
expect_error 2 "--light" -- "$WATERCAST" sfs "$F" -o "$O" --light 1,2,3,4
expect_error 2 "--light" -- "$WATERCAST" sfs "$F" -o "$O" --light x,0,1
expect_error 2 "--light" -- "$WATERCAST" sfs "$F" -o "$O" --light 1,,1
expect_error 2 "--light" -- "$WATERCAST" sfs "$F" -o "$O" --light inf,0,1
expect_error 2 "IMAGE" -- "$WATERCAST" sfs -o "$O"
expect_error 2 "--output" -- "$WATERCAST" sfs "$F"
expect_error 2 "z.png" -- "$WATERCAST" sfs "$F" -o "$T/out/z.png"
expect_error 1 "no-such.png" -- "$WATERCAST" sfs "$T/no-such.png" -o "$O"
expect_error 1 "lights.txt" -- "$WATERCAST" sfs "$M/lights.txt" -o "$O"
printf '\x89PNG\r\n\x1a\n' >"$T/truncated.png"
expect_error 1 "truncated.png" -- "$WATERCAST" sfs "$T/truncated.png" -o "$O"
expect_error 1 "is a folder" -- "$WATERCAST" sfs "$T/out" -o "$O"
expect_error 1 "no-dir" -- "$WATERCAST" sfs "$F" -o "$T/out/no-dir/z.exr"
mkdir "$T/out/dir.exr"
expect_error 1 "dir.exr" -- "$WATERCAST" sfs "$F" -o "$T/out/dir.exr"
rmdir "$T/out/dir.exr"
n=$(find "$T/out" -mindepth 1 | wc -l)
[ "$n" -eq 0 ] && ok "no output left behind" || { bad "left behind:"; find "$T/out"; }
finish
