#!/usr/bin/env bash
# Start-up benchmark (issue 13, docs/startup.md): wall and CPU time (user + system) of
# `watercast --help` and of one 640x480 Horn-Schunck flow pair (Middlebury Grove2, default
# coarse-to-fine settings) end to end, over N runs each; prints the median and the range, and
# the number of shared libraries the program loads at start.
# Usage: bench/startup_bench.sh [WATERCAST] [N]   (defaults: build/bin/watercast, 10)
set -euo pipefail
cd "$(dirname "$0")/.."
wc_bin=${1:-build/bin/watercast}
runs=${2:-10}
data=${WATERCAST_SHARED_DATA:-../shared/data}/flow/Grove2
[ -x "$wc_bin" ] || { echo "startup_bench: no program $wc_bin (build it first)" >&2; exit 1; }
[ -f "$data/frame10.png" ] || { echo "startup_bench: no $data/frame10.png" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "program: $wc_bin ($(ldd "$wc_bin" | wc -l) shared libraries at start)"
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
python3 - "$runs" "$wc_bin" "$data" "$out" <<'PY'
import os, resource, statistics, subprocess, sys, time
runs, prog, data, out = int(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4]

def measure(args):
    walls, cpus = [], []
    for _ in range(runs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run(args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        walls.append(time.perf_counter() - t0)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return walls, cpus

cases = [
    ("--help", [prog, "--help"]),
    ("flow 640x480 pair", [prog, "--quiet", "flow", f"{data}/frame10.png", f"{data}/frame11.png",
                           "-o", f"{out}/grove2.flo"]),
]
for name, args in cases:
    w, c = measure(args)
    print(f"{name:18s} wall median {1e3 * statistics.median(w):7.1f} ms "
          f"(min {1e3 * min(w):.1f}, max {1e3 * max(w):.1f});  "
          f"cpu median {1e3 * statistics.median(c):7.1f} ms  ({runs} runs)")
PY
