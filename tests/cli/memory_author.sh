# Author's memory does not grow with the number of frames (docs/authoring.md, docs/reliability.md
# "Memory tests"): the same scene (two 256x256 patches blended with the damping correction,
# whose statistics pass streams every frame, and a floating object) authored for N = 30 and
# 2N = 60 frames peaks at the same RSS: the growth must stay under 10 % of what holding the N
# more input frames in memory would take (N x 2 patches x 256x256 x 5 channels x 4 bytes =
# 75 MiB, so 7.5 MiB). In the sanitized build the quarantine of freed blocks is turned off for
# these runs (it keeps up to 256 MiB of freed memory resident, growing with the work done, not
# with what is held); the shadow memory scales both runs alike.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"
need_tool oiiotool "openimageio-tools: the synthetic patches are written with it"
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}quarantine_size_mb=0"

n=30 w=256
make_patch "$T/p/a" $w $w $((2 * n)) 25 1 && make_patch "$T/p/b" $w $w $((2 * n)) 25 2 ||
  { bad "make_patch"; finish; }
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$T/duck.obj"
cat >"$T/scene.json" <<'JSON'
{"sources": {"a": "p/a", "b": "p/b",
             "ab": {"op": "blend", "inputs": ["a", "b"], "axis": "x", "overlap": 32}},
 "surface": {"source": "ab", "height_scale": 0.1, "subdivision": 0},
 "objects": [{"name": "duck", "type": "floating", "model": "duck.obj", "start": [100, 100]}]}
JSON
for frames in $n $((2 * n)); do
  if peak_rss_kb "$T/rss$frames" -- "$WATERCAST" --quiet author "$T/scene.json" -o "$T/out$frames" \
    --frames "1-$frames" 2>"$T/err"; then
    ok "author --frames 1-$frames: peak RSS $(cat "$T/rss$frames") KiB"
  else
    bad "author --frames 1-$frames: $(cat "$T/err")"
    finish
  fi
  rm -rf "$T/out$frames"
done
a=$(cat "$T/rss$n") b=$(cat "$T/rss$((2 * n))")
held=$((n * 2 * w * w * 5 * 4 / 1024))  # KiB the N more input frames would take
if [ $((b - a)) -le $((held / 10)) ]; then
  ok "flat in frames: $n frames $a KiB, $((2 * n)) frames $b KiB (+$((b - a)) KiB, bound $((held / 10)) KiB)"
else
  bad "RSS grows with the frames: $n frames $a KiB, $((2 * n)) frames $b KiB (+$((b - a)) KiB > $((held / 10)) KiB)"
fi
finish
