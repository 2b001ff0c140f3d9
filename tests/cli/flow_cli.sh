# watercast flow (../shared/docs/interfaces.md): optical flow between two images as a Middlebury .flo;
# accuracy against the Middlebury ground truth; every bad input gives one error line, the
# right exit status and no file.
. "$(dirname "$0")/lib.bash"
D="$SHARED_DATA/flow"
need_data "$D/RubberWhale/frame10.png"
mkdir "$T/out"

# flo_header FILE: "TAG W H SIZE" of a .flo file.
flo_header() {
  local tag w h
  tag=$(head -c 4 "$1")
  w=$(od -An -t d4 -j 4 -N 4 "$1" | tr -d ' ')
  h=$(od -An -t d4 -j 8 -N 4 "$1" | tr -d ' ')
  echo "$tag $w $h $(stat -c %s "$1")"
}

# aepe_of OUTPUT: the AEPE printed by --truth.
aepe_of() { sed -n 's/^AEPE \([0-9.]*\) px.*/\1/p' "$1"; }

# The default (coarse-to-fine) run on RubberWhale: a 584x388 .flo within 1.1x the IPOL figure.
if "$WATERCAST" --quiet flow "$D/RubberWhale/frame10.png" "$D/RubberWhale/frame11.png" \
  -o "$T/out/rw.flo" --truth "$D/RubberWhale/flow10.flo" >"$T/stdout" 2>"$T/err"; then
  ok "flow RubberWhale: $(tail -1 "$T/stdout")"
else
  bad "flow RubberWhale failed: $(cat "$T/err")"
fi
hdr=$(flo_header "$T/out/rw.flo")
[ "$hdr" = "PIEH 584 388 $((12 + 584 * 388 * 8))" ] && ok ".flo header $hdr" || bad "header $hdr"
a=$(aepe_of "$T/stdout")
awk -v a="$a" 'BEGIN { exit !(a != "" && a <= 0.279) }' && ok "AEPE $a <= 0.279" ||
  bad "AEPE '$a' above 1.1 x IPOL (0.254)"

# Same arguments, same bytes; --threads does not change the result.
"$WATERCAST" --quiet --threads 1 flow "$D/RubberWhale/frame10.png" \
  "$D/RubberWhale/frame11.png" -o "$T/out/rw1.flo" >/dev/null 2>&1 || bad "flow --threads 1"
cmp -s "$T/out/rw.flo" "$T/out/rw1.flo" && ok "deterministic across thread counts" ||
  bad "--threads 1 gives another flow"

# Venus (the largest motions): single-scale is worse than coarse-to-fine; options are used.
V1="$D/Venus/frame10.png"
V2="$D/Venus/frame11.png"
VT="$D/Venus/flow10.flo"
"$WATERCAST" --quiet flow "$V1" "$V2" -o "$T/out/v.flo" --truth "$VT" >"$T/multi" 2>&1 ||
  bad "flow Venus: $(cat "$T/multi")"
"$WATERCAST" --quiet flow "$V1" "$V2" -o "$T/out/v1.flo" --scales 1 --truth "$VT" >"$T/single" \
  2>&1 || bad "flow Venus --scales 1: $(cat "$T/single")"
"$WATERCAST" --quiet flow "$V1" "$V2" -o "$T/out/vn.flo" --method nakajima --gamma 4 \
  --alpha=8 --warps 5 --iterations 15 --truth "$VT" >"$T/nak" 2>&1 ||
  bad "flow Venus --method nakajima: $(cat "$T/nak")"
m=$(aepe_of "$T/multi")
s=$(aepe_of "$T/single")
n=$(aepe_of "$T/nak")
awk -v m="$m" -v s="$s" 'BEGIN { exit !(m != "" && s != "" && m <= 0.484 && s > m) }' &&
  ok "Venus AEPE multi-scale $m <= 0.484 < single-scale $s" || bad "Venus AEPE multi '$m' single '$s'"
awk -v n="$n" 'BEGIN { exit !(n != "" && n < 0.6) }' && ok "Venus Nakajima AEPE $n" ||
  bad "Venus Nakajima AEPE '$n'"
cmp -s "$T/out/v.flo" "$T/out/vn.flo" && bad "--method nakajima has no effect" ||
  ok "--method nakajima used"
"$WATERCAST" flow --help | grep -q -- "--warps" && ok "flow --help" || bad "flow --help"
rm -f "$T/out/"*

# Bad input: one line, exit 1 or 2, nothing left in $T/out.
F1="$D/Dimetrodon/frame10.png"
F2="$D/Dimetrodon/frame11.png"
O="$T/out/f.flo"
expect_error 2 "--scales" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --scales 0
expect_error 2 "--scales" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --scales -2
expect_error 2 "--scales" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --scales 1.5
expect_error 2 "--warps" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --warps -1
expect_error 2 "--warps" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --warps=0
expect_error 2 "--alpha" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --alpha -7
expect_error 2 "--alpha" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --alpha 0
expect_error 2 "--alpha" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --alpha nan
expect_error 2 "--alpha" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --alpha seven
expect_error 2 "--iterations" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --iterations 0
expect_error 2 "--cold-iterations" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --cold-iterations x
expect_error 2 "--epsilon" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --epsilon -1
expect_error 2 "--presmoothing" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --presmoothing -0.5
expect_error 2 "--interpolation" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --interpolation cubic
expect_error 2 "--method" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --method farneback
expect_error 2 "--gamma" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --method nakajima --gamma -1
expect_error 2 "--gamma" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --gamma 3
expect_error 2 "FRAME2" -- "$WATERCAST" flow "$F1" -o "$O"
expect_error 2 "--output" -- "$WATERCAST" flow "$F1" "$F2"
expect_error 2 "f.png" -- "$WATERCAST" flow "$F1" "$F2" -o "$T/out/f.png"
expect_error 1 "no-such.png" -- "$WATERCAST" flow "$T/no-such.png" "$F2" -o "$O"
expect_error 1 "no-such.png" -- "$WATERCAST" flow "$F1" "$T/no-such.png" -o "$O"
expect_error 1 "flow10.flo" -- "$WATERCAST" flow "$F1" "$D/Dimetrodon/flow10.flo" -o "$O"
printf '\x89PNG\r\n\x1a\n' >"$T/truncated.png"
expect_error 1 "truncated.png" -- "$WATERCAST" flow "$F1" "$T/truncated.png" -o "$O"
expect_error 1 "is a folder" -- "$WATERCAST" flow "$T/out" "$F2" -o "$O"
# Frames of different sizes (Venus is 420x380, Dimetrodon 584x388).
expect_error 1 "420x380" -- "$WATERCAST" flow "$F1" "$V2" -o "$O"
expect_error 1 "flow10.flo" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --truth "$VT"
expect_error 1 "no-truth.flo" -- "$WATERCAST" flow "$F1" "$F2" -o "$O" --truth "$T/no-truth.flo"
expect_error 1 "no-such-dir" -- "$WATERCAST" flow "$F1" "$F2" -o "$T/no-such-dir/f.flo"
mkdir "$T/dir.flo"
expect_error 1 "dir.flo" -- "$WATERCAST" flow "$F1" "$F2" -o "$T/dir.flo"
# A read-only folder. Root writes through permission bits, so as root the run drops to the
# unprivileged user nobody (setpriv), for whom the folder is read-only; $T is opened to
# others for that (search only, not listing).
mkdir "$T/ro" && chmod 555 "$T/ro"
as_user=()
if [ "$(id -u)" -eq 0 ]; then
  need_tool setpriv "util-linux: the read-only folder check runs as nobody"
  chmod 711 "$T"
  as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups --)
  "${as_user[@]}" test -w "$T/ro" && bad "nobody can write the read-only folder: the check would prove nothing"
fi
expect_error 1 "$T/ro/f.flo" -- "${as_user[@]}" "$WATERCAST" flow "$F1" "$F2" -o "$T/ro/f.flo"
[ -z "$(ls -A "$T/ro")" ] && ok "read-only folder left empty" || bad "wrote into $T/ro: $(ls -A "$T/ro")"
chmod 700 "$T"
no_leftovers "$T/out"
[ -z "$(ls -A "$T/out")" ] && ok "no output left by failed runs" || bad "left: $(ls -A "$T/out")"
finish
