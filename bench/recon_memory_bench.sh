#!/usr/bin/env bash
# Recon at any length (issue 25, docs/recon_pipeline.md "Memory"): makes a 1280x720 clip from
# the bundled boiling-pot footage (scaled with ffmpeg, looped to the length asked, FFV1 so the
# frames are exactly what was made) and reconstructs it end to end, printing per run the
# method, frames, peak RSS (`/usr/bin/time -v`), process wall time, frames/s and the patch's
# stage_seconds. Peak memory is set by the frame size, not the clip length: compare a method's
# runs at 60 and 600 frames.
# Usage: bench/recon_memory_bench.sh [WATERCAST] [RUNS]
#   RUNS: space-separated METHOD:FRAMES (default: every --method of recon at 60 and at 600
#   frames, the 60-frame runs first); WORK (default a temporary folder) holds the clip and the
#   patches (~19 bytes a pixel a frame: 10 GB for 600 frames at 720p; each removed after its
#   run). NICE (default 0) runs recon under `nice -n NICE`.
set -euo pipefail
cd "$(dirname "$0")/.."
wc_bin=${1:-build/bin/watercast}
methods="basic advection multilayer multilayer-sum horn-schunck nakajima"
default_runs=""
for n in 60 600; do for m in $methods; do default_runs+="$m:$n "; done; done
runs=${2:-$default_runs}
src=${WATERCAST_SHARED_DATA:-../shared/data}/video/boiling_pot_352x288.avi
[ -x "$wc_bin" ] || { echo "recon_memory_bench: no program $wc_bin (build it first)" >&2; exit 1; }
[ -f "$src" ] || { echo "recon_memory_bench: no $src" >&2; exit 1; }
command -v ffmpeg >/dev/null || { echo "recon_memory_bench: ffmpeg is not installed" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "recon_memory_bench: /usr/bin/time is not installed" >&2; exit 1; }
work=${WORK:-$(mktemp -d)}
[ -n "${WORK:-}" ] || trap 'rm -rf "$work"' EXIT
mkdir -p "$work"
max=0
for r in $runs; do n=${r#*:}; [ "$n" -gt "$max" ] && max=$n; done
clip="$work/pot_1280x720_${max}.mkv"
if [ ! -f "$clip" ]; then
  # The 250-frame pot looped (-stream_loop) and cut to $max frames, scaled to 1280x720.
  ffmpeg -loglevel error -y -stream_loop -1 -i "$src" -frames:v "$max" \
    -vf scale=1280:720:flags=bicubic -c:v ffv1 -pix_fmt yuv420p "$clip"
fi
echo "clip: $clip ($max frames, 1280x720)"
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-14s %6s %12s %9s %8s  %s\n' method frames peak_rss_MB wall_s fps stage_seconds
for r in $runs; do
  m=${r%%:*} n=${r#*:}
  out="$work/patch_${m}_${n}"
  rm -rf "$out"
  /usr/bin/time -v nice -n "${NICE:-0}" "$wc_bin" --quiet recon "$clip" -o "$out" --frames "1-$n" --method "$m" \
    --no-inputs 2>"$work/time.txt"
  rss=$(awk -F': ' '/Maximum resident set size/ {print $2}' "$work/time.txt")
  wall=$(awk -F': ' '/Elapsed \(wall clock\)/ {print $2}' "$work/time.txt" |
    awk -F: '{ s = 0; for (i = 1; i <= NF; ++i) s = s * 60 + $i; print s }')
  stages=$(python3 -c "import json,sys; s=json.load(open(sys.argv[1]))['metrics']['stage_seconds']; print(' '.join(f'{k}={v:.2f}' for k, v in s.items()))" "$out/patch.json")
  printf '%-14s %6d %12.1f %9.2f %8.1f  %s\n' "$m" "$n" "$(echo "$rss / 1024" | bc -l)" "$wall" \
    "$(echo "$n / $wall" | bc -l)" "$stages"
  rm -rf "$out"
done
