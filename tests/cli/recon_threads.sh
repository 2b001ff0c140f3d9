# Recon's patch does not depend on the thread count (issue 25, docs/recon_pipeline.md
# "Speed"): the lake clip's first 40 frames (three velocity windows, pairs solved in
# parallel, frames written in parallel) with 1 and with 2 threads, basic (single-level, frames
# written as each window is done) and multilayer (levels spooled, frames written at the end):
# every frame.####.exr and input.####.png the same bytes, patch.json the same but for its
# times.
. "$(dirname "$0")/lib.bash"
video="$SHARED_DATA/video/lake_ripples_100x100.mp4"
need_data "$video"
for m in basic multilayer; do
  for n in 1 2; do
    "$WATERCAST" --quiet --threads "$n" recon "$video" -o "$T/p_${m}_$n" --frames 1-40 \
      --method "$m" 2>"$T/err" || { bad "$m --threads $n: $(cat "$T/err")"; finish; }
  done
  a="$T/p_${m}_1" b="$T/p_${m}_2" diff=0
  [ "$(ls "$a" | grep -c '^frame\.')" = 40 ] || bad "$m: expected 40 frames in $a"
  for f in $(ls "$a" | grep -v '^patch.json$'); do
    cmp -s "$a/$f" "$b/$f" || { bad "$m: $f differs between 1 and 2 threads"; diff=1; }
  done
  [ "$(ls "$a" | wc -l)" = "$(ls "$b" | wc -l)" ] || { bad "$m: the file lists differ"; diff=1; }
  python3 - "$a/patch.json" "$b/patch.json" <<'PY' || { bad "$m: patch.json differs"; diff=1; }
import json, sys
def strip(p):
    d = json.load(open(p)); m = d['metrics']
    for k in ('seconds', 'stage_seconds'): m.pop(k)
    m['velocity'].pop('seconds')
    return d
a, b = (strip(p) for p in sys.argv[1:3])
assert a['metrics']['mean_speed'] > 0
sys.exit(a != b)
PY
  [ "$diff" = 0 ] && ok "$m: the patch is the same with 1 and 2 threads ($(ls "$a" | wc -l) files)"
done
finish
