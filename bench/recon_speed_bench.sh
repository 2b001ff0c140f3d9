#!/usr/bin/env bash
# Recon end to end speed (issue 25, docs/recon_pipeline.md "Speed"): the bundled boiling-pot
# footage (352x288, 250 frames; cut or looped to FRAMES with ffmpeg, FFV1, when FRAMES is not
# 250) reconstructed by each method, the process timed by /usr/bin/time: per method the median
# over RUNS runs of the wall time, frames/s, user+sys CPU seconds and the patch's stage_seconds
# (decode and sfs are per-frame sums over the decode threads; write runs on the writer thread
# beside velocity). With a second program (BASELINE), the two are run alternately, run by
# run, and the ratio of the medians is printed: on a loaded machine only such interleaved
# figures compare.
# Usage: bench/recon_speed_bench.sh [WATERCAST] [BASELINE]
#   RUNS (default 5), METHODS (default "basic multilayer"), FRAMES (default 250), WORK (default
#   a temporary folder: the clip and the patches).
set -euo pipefail
cd "$(dirname "$0")/.."
new=${1:-build/bin/watercast}
old=${2:-}
runs=${RUNS:-5}
methods=${METHODS:-basic multilayer}
frames=${FRAMES:-250}
src=${WATERCAST_SHARED_DATA:-../shared/data}/video/boiling_pot_352x288.avi
for p in "$new" $old; do
  [ -x "$p" ] || { echo "recon_speed_bench: no program $p (build it first)" >&2; exit 1; }
done
[ -f "$src" ] || { echo "recon_speed_bench: no $src" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "recon_speed_bench: /usr/bin/time is not installed" >&2; exit 1; }
work=${WORK:-$(mktemp -d)}
[ -n "${WORK:-}" ] || trap 'rm -rf "$work"' EXIT
mkdir -p "$work"
clip=$src
if [ "$frames" != 250 ]; then
  command -v ffmpeg >/dev/null || { echo "recon_speed_bench: ffmpeg is not installed" >&2; exit 1; }
  clip="$work/pot_352x288_${frames}.mkv"
  [ -f "$clip" ] || ffmpeg -loglevel error -y -stream_loop -1 -i "$src" -frames:v "$frames" \
    -c:v ffv1 -pix_fmt yuv420p "$clip"
fi
echo "clip: $clip ($frames frames, 352x288)"
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg) at the start"
# One run: appends "wall cpu stage=s ..." to $work/$tag.$m.txt.
run_one() {
  local prog=$1 tag=$2 m=$3 out="$work/patch_$2_$3"
  rm -rf "$out"
  /usr/bin/time -f '%e %U %S' -o "$work/time.txt" "$prog" --quiet recon "$clip" -o "$out" \
    --method "$m" --frames "1-$frames"
  python3 - "$work/time.txt" "$out/patch.json" >>"$work/$tag.$m.txt" <<'PY'
import json, sys
wall, user, sys_ = (float(x) for x in open(sys.argv[1]).read().split()[-3:])
s = json.load(open(sys.argv[2]))['metrics']['stage_seconds']
print(wall, user + sys_, ' '.join(f'{k}={v:.3f}' for k, v in s.items()))
PY
  rm -rf "$out"
}
for m in $methods; do
  rm -f "$work/new.$m.txt" "$work/old.$m.txt"
  for ((i = 0; i < runs; ++i)); do
    if [ -n "$old" ]; then run_one "$old" old "$m"; fi
    run_one "$new" new "$m"
  done
done
echo "load average $(cut -d' ' -f1-3 /proc/loadavg) at the end"
python3 - "$work" "$frames" "$runs" "$old" $methods <<'PY'
import statistics, sys
work, frames, runs, old, methods = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5:]
def load(tag, m):
    rows = []
    for line in open(f'{work}/{tag}.{m}.txt'):
        f = line.split()
        rows.append((float(f[0]), float(f[1]), dict((k, float(v)) for k, v in (x.split('=') for x in f[2:]))))
    return rows
def summary(rows):
    wall = statistics.median(r[0] for r in rows)
    cpu = statistics.median(r[1] for r in rows)
    stages = {k: statistics.median(r[2][k] for r in rows) for k in rows[0][2]}
    return wall, cpu, stages
print(f'medians of {runs} runs' + (', the two programs alternating' if old else ''))
print(f"{'method':<12} {'program':<9} {'wall_s':>7} {'fps':>7} {'cpu_s':>7}  stage_seconds")
for m in methods:
    res = {}
    for tag in (['old'] if old else []) + ['new']:
        wall, cpu, st = res[tag] = summary(load(tag, m))
        name = {'old': 'baseline', 'new': 'program'}[tag]
        stages = ' '.join(f'{k}={v:.2f}' for k, v in st.items())
        print(f'{m:<12} {name:<9} {wall:7.2f} {frames / wall:7.1f} {cpu:7.2f}  {stages}')
    if old:
        print(f"{m:<12} {'ratio':<9} {res['old'][0] / res['new'][0]:7.2f}x faster (wall), "
              f"{res['old'][1] / res['new'][1]:.2f}x less CPU")
PY
