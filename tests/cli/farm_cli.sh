# watercast farm (docs/farm.md, issue 14) on a real one-node Slurm cluster brought up by this
# test (tests/farm/slurm_cluster.sh: munge, slurmctld, slurmd on 127.0.0.1, torn down on exit):
#   - the script it writes (array tasks, chunks, --resume) and its usage errors;
#   - 6 frames in 3 array tasks are byte-identical to one `watercast render` of the 6 frames;
#   - a task cancelled mid-frame (scancel) makes --wait fail naming it; resubmitting completes
#     with --resume, frames still identical; at no point is a frame file partial;
#   - a task whose output cannot be written makes --wait exit 1 naming the task and its log;
#   - the per-shot cache (author/shot_cache.h): the blend's weights are computed once by
#     `watercast farm` before submission and every task's log says it loaded them (none
#     computed), frames still byte-identical to the render without a cache;
#   - `farm --export pov,blender` in 3 tasks assembles a folder identical (diff -r) to one
#     `watercast export` of the frames.
. "$SOURCE_DIR/tests/farm/slurm_cluster.sh"
slurm_cluster_isolate "$0" "$@"  # loopback only: a private network namespace
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"
trap 'slurm_cluster_stop; rm -rf "$T"' EXIT

need_tool oiiotool "openimageio-tools: the synthetic patches are written with it"
need_tool sbatch "slurm-wlm: the farm test runs a one-node Slurm cluster"
"$WATERCAST" farm --help >/dev/null 2>&1 && ok "farm --help" || bad "farm --help"

# A small scene: two synthetic patches blended (the blend's damping correction is a pass over
# every frame, the work each task repeats: docs/farm.md), a camera and a sun.
make_patch "$T/p/a" 16 12 6 10 1 && make_patch "$T/p/b" 16 12 6 10 2 || { bad "make_patch"; finish; }
cat >"$T/scene.json" <<'JSON'
{
  "sources": {"a": "p/a", "b": "p/b",
              "ab": {"op": "blend", "inputs": ["a", "b"], "axis": "x", "overlap": 4}},
  "surface": {"source": "ab", "base": {"type": "rectangle", "size": [3, 1.3]},
              "height_scale": 0.1, "subdivision": 1},
  "camera": {"position": [0, -3, 2], "look_at": [0, 0, 0], "fov": 45},
  "lights": [{"type": "sun", "direction": [-0.4, 0.6, -1], "intensity": 3}]
}
JSON
R=(--resolution 96x54 --spp 8 --seed 7)  # ~0.1 s a frame (Release, one thread)

# The reference: the 6 frames rendered in one process.
mkdir -p "$T/ref"
"$WATERCAST" render "$T/scene.json" -o "$T/ref/f.####.png" --frames 1-6 "${R[@]}" --quiet \
  >"$T/ref.out" 2>&1
[ -f "$T/ref/f.0006.png" ] && ok "reference render of frames 1-6" ||
  bad "reference render failed: $(head -c 400 "$T/ref.out")"

# same_as_ref DIR: every frame 1-6 in DIR is byte-identical to the reference.
same_as_ref() {
  local f n=0
  for f in 1 2 3 4 5 6; do
    f=$(printf 'f.%04d.png' "$f")
    if cmp -s "$T/ref/$f" "$1/$f"; then n=$((n + 1)); else bad "$1/$f differs from the reference"; fi
  done
  [ "$n" -eq 6 ] && ok "$1: all 6 frames byte-identical to the one-process render"
}
# partial_frames DIR: prints the frame files in DIR (visible names) that are not the reference.
partial_frames() {
  local f
  for f in "$1"/f.*.png; do
    [ -e "$f" ] || continue
    cmp -s "$f" "$T/ref/$(basename "$f")" || echo "$f"
  done
}

echo "-- ${SECONDS} s: reference rendered"
# --- The script (no Slurm needed) and usage errors.
mkdir -p "$T/out0"
"$WATERCAST" farm "$T/scene.json" -o "$T/out0/f.####.png" --tasks 3 "${R[@]}" --cpus-per-task 1 \
  --partition debug --time 0:10:00 >"$T/gen.out" 2>&1 && ok "farm writes its script" ||
  bad "farm (no submit): $(cat "$T/gen.out")"
S=$T/out0/f.farm.sh
if [ -x "$S" ] && bash -n "$S"; then ok "script $S is executable bash"; else bad "no valid script at $S"; fi
grep -qx '#SBATCH --array=1-3' "$S" && grep -qx '#SBATCH --partition=debug' "$S" &&
  grep -qx '#SBATCH --time=0:10:00' "$S" && grep -qF -- "--frames \"\$frames\" --resume" "$S" &&
  grep -qx '  2) frames=3-4 ;;' "$S" && ok "script: 3 array tasks of 2 frames, --resume" ||
  bad "script content: $(cat "$S")"
grep -qF -- "--spp 8 --resolution 96x54 --seed 7" "$S" && ok "render's flags passed through" ||
  bad "render flags missing in $S"
# render's --adaptive too (checked here: a bad threshold fails before any script).
mkdir -p "$T/out_ad"
"$WATERCAST" farm "$T/scene.json" -o "$T/out_ad/f.####.png" --tasks 2 "${R[@]}" --adaptive 0.02 \
  >"$T/gen_ad.out" 2>&1 && grep -qF -- "--seed 7 --adaptive 0.02" "$T/out_ad/f.farm.sh" &&
  ok "--adaptive passed through" || bad "--adaptive not passed: $(cat "$T/gen_ad.out")"
expect_error 2 "--adaptive" -- "$WATERCAST" farm "$T/scene.json" -o "$T/out_ad2/f.####.png" --adaptive 3
# The recon cache of this process is the tasks' (author/source_recon.h): the variable, else the default.
grep -qx "export WATERCAST_RECON_CACHE=${WATERCAST_RECON_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/watercast/recon}" "$S" &&
  ok "the recon cache folder exported to every task" || bad "no WATERCAST_RECON_CACHE export in $S"
grep -qx "export WATERCAST_SHOT_CACHE=$T/out0/f.farm/cache" "$S" &&
  grep -q "shot cache $T/out0/f.farm/cache: 1 entry computed, 0 already there" "$T/gen.out" &&
  [ "$(ls "$T"/out0/f.farm/cache/blend-*.exr | wc -l)" = 1 ] &&
  ok "the blend's weights computed once, before submission, for the tasks to read" ||
  bad "shot cache: $(cat "$T/gen.out"; ls -l "$T/out0/f.farm/cache")"
expect_error 2 "--spp" -- "$WATERCAST" farm "$T/scene.json" -o "$T/out0/e" --export pov --spp 4
expect_error 2 "--assemble" -- "$WATERCAST" farm "$T/scene.json" -o "$T/out0/e" --assemble
expect_error 2 "--export: unknown target" -- "$WATERCAST" farm "$T/scene.json" -o "$T/out0/e" --export png
expect_error 2 "--tasks" -- "$WATERCAST" farm "$T/scene.json" -o "$T/out0/g.####.png" --tasks 0
expect_error 2 "--frames-per-task" -- "$WATERCAST" farm "$T/scene.json" -o "$T/out0/g.####.png" --tasks 2 --frames-per-task 2
expect_error 2 "--wait" -- "$WATERCAST" farm "$T/scene.json" -o "$T/out0/g.####.png" --wait
expect_error 2 "--frames" -- "$WATERCAST" farm "$T/scene.json" -o "$T/out0/g.####.png" --frames 2-9
expect_error 2 "####" -- "$WATERCAST" farm "$T/scene.json" -o "$T/out0/g.png"
expect_error 2 "--time" -- "$WATERCAST" farm "$T/scene.json" -o "$T/out0/g.####.png" --time soon
[ ! -e "$T/out0/g.farm.sh" ] && ok "no script left by a refused command" || bad "g.farm.sh written"

echo "-- ${SECONDS} s: script checks done"
# --- The cluster.
slurm_cluster_start "$T/cluster" && ok "one-node Slurm cluster up" || {
  bad "slurm cluster did not start"
  finish
}

echo "-- ${SECONDS} s: cluster up"
# 6 frames in 3 array tasks.
mkdir -p "$T/out1"
"$WATERCAST" farm "$T/scene.json" -o "$T/out1/f.####.png" --tasks 3 "${R[@]}" --submit --wait \
  >"$T/farm1.out" 2>"$T/farm1.err"
rc=$?
[ "$rc" -eq 0 ] && ok "farm --submit --wait: exit 0" || bad "farm exit $rc: $(cat "$T/farm1.err") $(cat "$T/farm1.out") $(cat "$T"/out1/f.farm/task.1.log)"
grep -q '^submitted job [0-9]' "$T/farm1.out" && ok "prints the job id" || bad "no job id printed"
[ "$(grep -cE '^ +[123]  [1-6]-[1-6] +2/2 .* ok$' "$T/farm1.out")" = 3 ] &&
  ok "summary: 3 tasks, 2/2 frames each, ok" || bad "summary: $(cat "$T/farm1.out")"
same_as_ref "$T/out1"
no_leftovers "$T/out1"
loaded=0
for n in 1 2 3; do
  L=$T/out1/f.farm/task.$n.log
  grep -q "shot cache: loaded $T/out1/f.farm/cache/blend-" "$L" &&
    ! grep -q "shot cache: computed" "$L" && loaded=$((loaded + 1))
done
[ "$loaded" = 3 ] && ok "every task loaded the blend's weights from the shot cache, none computed" ||
  bad "shot cache in the tasks: $(grep -h "shot cache" "$T"/out1/f.farm/task.*.log)"

echo "-- ${SECONDS} s: 3-task farm done"
# A task cancelled mid-frame, then the array resubmitted.
mkdir -p "$T/out2"
"$WATERCAST" farm "$T/scene.json" -o "$T/out2/f.####.png" --tasks 3 "${R[@]}" --submit --wait \
  >"$T/farm2.out" 2>"$T/farm2.err" &
fpid=$!
job=
partial=
t0=$SECONDS
# Task 1's render process, once it runs, is let run in short slices (SIGCONT, 5 ms, SIGSTOP)
# and looked at while stopped: as soon as frame 1 exists and frame 2 does not, it is inside
# frame 2, and it is cancelled there (scancel: Slurm sends SIGCONT, SIGTERM, then SIGKILL).
# Frame 1's image is written on render's film-writer thread while frame 2 renders, so the
# moment lasts a frame's render (~0.1 s) less that write: a slice is far shorter.
rpid=
cancelled=
while kill -0 "$fpid" 2>/dev/null && ((SECONDS - t0 < 300)); do
  [ -n "$job" ] || job=$(sed -n 's/^submitted job \([0-9]*\).*/\1/p' "$T/farm2.out")
  [ -n "$rpid" ] || rpid=$(pgrep -f -- "render .*$T/out2/f.####.png.* --frames 1-2 ")
  if [ -n "$job" ] && [ -n "$rpid" ]; then
    kill -STOP $rpid 2>/dev/null
    partial+=$(partial_frames "$T/out2")
    # Not while frame 2's hidden temporary exists: stopped while writing it, the process
    # could finish the rename between Slurm's SIGCONT and SIGTERM.
    if [ -e "$T/out2/f.0001.png" ] && [ ! -e "$T/out2/f.0002.png" ] &&
      ! ls -A "$T/out2" | grep -q '^\.f\.0002'; then
      scancel "${job}_1" && cancelled=1
      break
    fi
    kill -CONT $rpid 2>/dev/null
    if [ -e "$T/out2/f.0002.png" ]; then break; fi
  fi
  sleep 0.005
done
[ -n "$cancelled" ] && ok "task 1 cancelled inside frame 2 (frame 1 written, frame 2 not)" ||
  bad "task 1 was not caught inside frame 2"
t0=$SECONDS
while kill -0 "$fpid" 2>/dev/null && ((SECONDS - t0 < 300)); do
  partial+=$(partial_frames "$T/out2")
  sleep 0.1
done
wait "$fpid"
rc=$?
[ "$rc" -eq 1 ] && grep -q "task 1 (frames 1-2) interrupted" "$T/farm2.err" &&
  grep -qF "$T/out2/f.farm/task.1.log" "$T/farm2.err" &&
  ok "cancelled task: --wait exit 1 -> $(cat "$T/farm2.err")" ||
  bad "after scancel: exit $rc, $(cat "$T/farm2.err")"
[ ! -e "$T/out2/f.0002.png" ] && ok "frame 2 not written by the cancelled task" ||
  bad "frame 2 exists after the cancel"
"$WATERCAST" farm "$T/scene.json" -o "$T/out2/f.####.png" --tasks 3 "${R[@]}" --submit --wait \
  >"$T/farm3.out" 2>"$T/farm3.err" &
fpid=$!
while kill -0 "$fpid" 2>/dev/null; do
  partial+=$(partial_frames "$T/out2")
  sleep 0.1
done
wait "$fpid"
rc=$?
[ "$rc" -eq 0 ] && ok "resubmitted: exit 0" || bad "resubmit exit $rc: $(cat "$T/farm3.err")"
[ -z "$partial" ] && ok "no partial or different frame file seen at any point" ||
  bad "partial frame files seen: $partial"
same_as_ref "$T/out2"
no_leftovers "$T/out2"

echo "-- ${SECONDS} s: cancel and resubmit done"
# A task that cannot write its output: frame 3's name is taken by a folder.
mkdir -p "$T/out3/f.0003.png"
"$WATERCAST" farm "$T/scene.json" -o "$T/out3/f.####.png" --tasks 3 "${R[@]}" --submit --wait \
  >"$T/farm4.out" 2>"$T/farm4.err"
rc=$?
[ "$rc" -eq 1 ] && [ "$(wc -l <"$T/farm4.err")" -eq 1 ] &&
  grep -q "^watercast: error: job [0-9]*: task 2 (frames 3-4) failed (exit 1)" "$T/farm4.err" &&
  grep -qF "log: $T/out3/f.farm/task.2.log" "$T/farm4.err" &&
  ok "failed task -> $(cat "$T/farm4.err")" || bad "failed task: exit $rc, $(cat "$T/farm4.err")"
grep -q "watercast: error:" "$T/out3/f.farm/task.2.log" && ok "its log holds render's error" ||
  bad "task 2 log: $(cat "$T/out3/f.farm/task.2.log")"
grep -qE '^ +1  1-2 +2/2 .* ok$' "$T/farm4.out" && grep -qE '^ +3  5-6 +2/2 .* ok$' "$T/farm4.out" &&
  ok "the other tasks completed" || bad "summary: $(cat "$T/farm4.out")"
echo "-- ${SECONDS} s: failure case done"
# --- Exports: 6 frames in 3 tasks, each into its own part, assembled into one folder.
"$WATERCAST" export "$T/scene.json" --to pov,blender -o "$T/exp_ref" --frames 1-6 >"$T/exp_ref.out" 2>&1 ||
  bad "reference export: $(cat "$T/exp_ref.out")"
"$WATERCAST" farm "$T/scene.json" --export pov,blender -o "$T/exp" --frames 1-6 --tasks 3 --submit \
  --wait >"$T/farm5.out" 2>"$T/farm5.err"
rc=$?
[ "$rc" -eq 0 ] && grep -q "^assembled $T/exp$" "$T/farm5.out" && ok "farm --export: exit 0, assembled" ||
  bad "farm --export exit $rc: $(cat "$T/farm5.err" "$T/farm5.out" "$T"/exp.farm/task.1.log)"
grep -qF -- " -o $T/exp.farm/part.\"\$task\" --frames \"\$frames\" --resume" "$T/exp.farm.sh" &&
  ok "each export task writes its own part folder" || bad "export script: $(cat "$T/exp.farm.sh")"
[ "$(find "$T/exp" -name 'water.*.inc' | wc -l)" = 6 ] && diff -r "$T/exp_ref" "$T/exp" >"$T/exp.diff" &&
  ok "farm export identical (diff -r) to one process's export (pov, blender, 6 frames)" ||
  bad "farm export differs: $(head -c 600 "$T/exp.diff")"
[ -z "$(ls -d "$T"/exp.farm/part.* "$T"/.exp.partial 2>/dev/null)" ] && no_leftovers "$T/exp" &&
  ok "no parts or partial folder left" || bad "left: $(ls -a "$T" "$T/exp.farm")"
expect_error 1 "task 1 (frames 1-2): its export $T/exp.farm/part.1 is not complete" -- \
  "$WATERCAST" farm "$T/scene.json" --export pov,blender -o "$T/exp" --frames 1-6 --tasks 3 --assemble
finish
