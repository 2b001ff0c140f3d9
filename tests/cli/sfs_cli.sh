# watercast sfs (../shared/docs/interfaces.md): raw Tsai-Shah depth of one image as a float EXR with
# channel Y; every bad input gives one error line, the right exit status and no file.
. "$(dirname "$0")/lib.bash"
M="$SHARED_DATA/sfs/mozart"
need_data "$M/frontal.png"
need_tool oiiotool "the EXR is read back with it"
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
# Known answers: on a uniform image every pixel has p = q = 0 at every iteration (its
# neighbours are equal; the first row and column use p = q = 0 anyway), so each pixel follows
# the same scalar Kalman recursion of Tsai & Shah (thesis Appendix A, eqs. A.1-A.5: Z^0 = 0,
# S^0 = 0.01, W = 1e-8; with p = q = 0: R = max(0, 1/sqrt(1+ps²+qs²)), f = E - R,
# df/dZ = -(ps + qs)/sqrt(1+ps²+qs²), K = S df/dZ / (W + S (df/dZ)²), S' = S W / (W + S
# (df/dZ)²), Z' = Z - K f), computed here in double precision and compared with every pixel of
# the raw output (float) to 1e-4 relative. Frontal light uses Sx = Sy = 0.01 (the original
# program's rule). Raw depths, not normalised: -44.9 after 2 frontal iterations at E = 0.4.
tsai_shah_uniform() {  # E SX SY SZ ITERATIONS -> Z after that many iterations
  python3 - "$@" <<'PY'
import math, sys
e, sx, sy, sz, n = map(float, sys.argv[1:6])
if sx == 0 and sy == 0:
    sx = sy = 0.01
ps, qs = sx / sz, sy / sz
inv_norm = 1 / math.sqrt(1 + ps * ps + qs * qs)
z, s, wn = 0.0, 0.01, 1e-8
for _ in range(int(n)):
    f = e - max(0.0, inv_norm)  # p = q = 0
    dfdz = -(ps + qs) * inv_norm
    d = wn + s * dfdz * dfdz
    k = s * dfdz / d
    s = s * wn / d
    z = z - k * f
print(repr(z))
PY
}
oiiotool --pattern constant:color=0.4 24x16 1 -d uint8 -o "$T/grey.png" || bad "oiiotool grey.png"
e=$(python3 -c 'print(round(0.4 * 255) / 255)')  # the 8-bit value read back
for c in "0,0,1 2" "0,0,1 5" "0.3,-0.2,0.9 1" "0.3,-0.2,0.9 3"; do
  read -r light n <<<"$c"
  IFS=, read -r lx ly lz <<<"$light"
  "$WATERCAST" --quiet sfs "$T/grey.png" -o "$T/out/grey.exr" --light "$light" --iterations "$n" ||
    bad "sfs grey.png --light $light --iterations $n"
  want=$(tsai_shah_uniform "$e" "$lx" "$ly" "$lz" "$n")
  stats=$(oiiotool --stats "$T/out/grey.exr" 2>&1)
  min=$(echo "$stats" | sed -n 's/.*Stats Min: *\([-0-9.e+]*\).*/\1/p' | head -1)
  max=$(echo "$stats" | sed -n 's/.*Stats Max: *\([-0-9.e+]*\).*/\1/p' | head -1)
  if awk -v a="$min" -v b="$max" -v w="$want" 'BEGIN { t = 1e-4 * (w < 0 ? -w : w) + 1e-6
      exit !(a != "" && a - w <= t && w - a <= t && b - w <= t && w - b <= t) }'; then
    ok "uniform E=$e, light $light, $n iterations: every pixel $min..$max = $want (Appendix A)"
  else
    bad "uniform E=$e, light $light, $n iterations: $min..$max, expected $want"
  fi
done
rm -f "$T/out/grey.exr" "$T/grey.png"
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
