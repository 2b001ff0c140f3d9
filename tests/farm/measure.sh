# The measurements of docs/farm.md: one-process render (1 and 2 threads) vs farm with 1 task x 2
# CPUs and 2 tasks x 1 CPU on the one-node cluster, 6 frames at 320x180, 16 spp, every image
# compared with cmp. Usage (root): bash tests/farm/measure.sh [BUILD_DIR]   (default: build)
SLURM_FARM_SRC=$(cd "$(dirname "$0")" && pwd)
. "$(cd "$(dirname "$0")" && pwd)/slurm_cluster.sh"
slurm_cluster_isolate "$0" "$@"
W=$(realpath "${1:-build}/bin/watercast")
set -u
T=$(mktemp -d); trap 'slurm_cluster_stop; rm -rf "$T"' EXIT
. "$SLURM_FARM_SRC/../cli/author_lib.bash"
cd "$T"
make_patch p/a 64 48 12 10 1 && make_patch p/b 64 48 12 10 2
cat >scene.json <<'JSON'
{
  "sources": {"a": "p/a", "b": "p/b",
              "ab": {"op": "blend", "inputs": ["a", "b"], "axis": "x", "overlap": 16}},
  "surface": {"source": "ab", "base": {"type": "rectangle", "size": [3, 1.3]},
              "height_scale": 0.1, "subdivision": 1},
  "camera": {"position": [0, -3, 2], "look_at": [0, 0, 0], "fov": 45},
  "lights": [{"type": "sun", "direction": [-0.4, 0.6, -1], "intensity": 3}]
}
JSON
R=(--resolution 320x180 --spp 16 --seed 1)
mkdir -p one1 one2 f1 f2
s=$SECONDS; /usr/bin/time -f "%e s wall %M KB" $W render scene.json -o one1/f.####.png --frames 1-6 "${R[@]}" --threads 1 2>&1 | tail -4; echo "render --threads 1: $((SECONDS - s)) s"
s=$SECONDS; /usr/bin/time -f "%e s wall %M KB" $W render scene.json -o one2/f.####.png --frames 1-6 "${R[@]}" --threads 2 2>&1 | tail -3; echo "render --threads 2: $((SECONDS - s)) s"
slurm_cluster_start "$T/c" || exit 1
/usr/bin/time -f "farm 1 task x 2 cpus: %e s" $W farm scene.json --frames 1-6 -o f1/f.####.png --tasks 1 --cpus-per-task 2 "${R[@]}" --submit --wait
/usr/bin/time -f "farm 2 tasks x 1 cpu: %e s" $W farm scene.json --frames 1-6 -o f2/f.####.png --tasks 2 --cpus-per-task 1 "${R[@]}" --submit --wait
for f in 1 2 3 4 5 6; do n=$(printf %04d $f); cmp -s one1/f.$n.png f1/f.$n.png && cmp -s one1/f.$n.png f2/f.$n.png && cmp -s one1/f.$n.png one2/f.$n.png || echo "frame $f differs"; done
grep -h "frame\|exit" f1/f.farm/task.1.log f2/f.farm/task.*.log | head -20
uptime
