# watercast recon --resume (docs/reliability.md "Resume"): a run killed with kill -9 while it
# writes the frames leaves only complete files (and hidden temporaries) in .PATCH.partial;
# rerun with --resume it reads the checkpoint of the clip-wide stages (SFS normalised over the
# clip, velocities, --compare) and writes only the missing frames, and the patch is identical
# to an uninterrupted run's (every file compared with cmp; patch.json after removing its
# wall-clock timings). Also: --resume with a changed flag or video is refused; --resume with
# nothing to resume just runs; a run killed before its checkpoint resumes from the start.
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/resume_lib.bash"

video="$SHARED_DATA/video/lake_ripples_100x100.mp4"
need_data "$video"
args=(--frames 1-36 --compare)
frame_files() { ls "$1" 2>/dev/null | grep -c '^frame\.[0-9]*\.exr$'; }
recon=("$WATERCAST" --quiet recon)  # an array, not a function: kill -9 must reach the program

"${recon[@]}" "$video" -o "$T/ref" "${args[@]}" 2>"$T/err" && ok "uninterrupted run" ||
  { bad "reference run: $(cat "$T/err")"; finish; }
n=$(frame_files "$T/ref")
[ "$n" = 36 ] && ok "36 frames" || bad "$n frames in the reference"

if kill_midway "$T/out" 36 'frame.*.exr' -- "${recon[@]}" "$video" -o "$T/out" "${args[@]}"; then
  ok "killed with $KILLED_AT of 36 frames written"
  [ -f "$(partial "$T/out")/.resume.clip" ] && ok "checkpoint of the clip-wide stages" ||
    bad "no checkpoint in the partial folder"
  check_partial "$T/out" "$T/ref"
  "${recon[@]}" "$video" -o "$T/out" "${args[@]}" --resume 2>"$T/err" && ok "--resume ran" ||
    bad "--resume: $(cat "$T/err")"
  same_output "$T/ref" "$T/out"
  kept_check "$T/out"
  [ ! -e "$(partial "$T/out")" ] && ok "no partial folder after the resumed run" || bad "partial folder left"
else
  bad "could not kill the run mid-way"
fi

# Killed before the checkpoint (during decoding/SFS/velocity): the resume starts from the
# beginning and still gives the same patch. The run is killed as soon as its manifest
# exists (seconds before the clip-wide stages end); retried if it was too quick to catch.
p=$(partial "$T/early")
early=0
for try in 1 2 3 4 5; do
  rm -rf "$T/early" "$p"
  "${recon[@]}" "$video" -o "$T/early" "${args[@]}" >/dev/null 2>&1 &
  pid=$!
  while kill -0 "$pid" 2>/dev/null && [ ! -f "$p/.resume.json" ]; do sleep 0.01; done
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  if [ ! -e "$T/early" ] && [ -f "$p/.resume.json" ] && [ ! -f "$p/.resume.clip" ]; then
    early=1
    break
  fi
done
if [ "$early" = 1 ]; then
  ok "killed before the checkpoint (try $try)"
  "${recon[@]}" "$video" -o "$T/early" "${args[@]}" --resume 2>"$T/err" && ok "--resume of a run killed before its checkpoint" ||
    bad "early --resume: $(cat "$T/err")"
  same_output "$T/ref" "$T/early"
else
  bad "5 runs reached their checkpoint before they could be killed"
fi

# Changed inputs: refused (exit 1, one line), the partial folder kept.
if kill_midway "$T/chg" 36 'frame.*.exr' -- "${recon[@]}" "$video" -o "$T/chg" "${args[@]}"; then
  expect_error 1 "(sigma)" -- "${recon[@]}" "$video" -o "$T/chg" "${args[@]}" --sigma 1.5 --resume
  expect_error 1 "(method)" -- "${recon[@]}" "$video" -o "$T/chg" "${args[@]}" --method basic --resume
  cp "$video" "$T/other.mp4"
  expect_error 1 "(video)" -- "${recon[@]}" "$T/other.mp4" -o "$T/chg" "${args[@]}" --resume
  [ -d "$(partial "$T/chg")" ] && ok "the refused resume keeps the partial folder" || bad "partial folder gone"
  # Without --resume the stale partial folder is discarded and the run starts over.
  "${recon[@]}" "$video" -o "$T/chg" --frames 1-4 --method basic 2>"$T/err" &&
    [ "$(frame_files "$T/chg")" = 4 ] && [ ! -e "$(partial "$T/chg")" ] &&
    ok "a run without --resume starts over" || bad "start over: $(cat "$T/err")"
else
  bad "could not kill the second run mid-way"
fi

# --resume with nothing to resume just runs.
"${recon[@]}" "$video" -o "$T/fresh" --frames 1-4 --method basic --resume 2>"$T/err" &&
  [ "$(frame_files "$T/fresh")" = 4 ] && ok "--resume with nothing to resume runs" ||
  bad "fresh --resume: $(cat "$T/err")"
# A failed run leaves nothing, not even a partial folder.
expect_error 2 "--frames" -- "${recon[@]}" "$video" -o "$T/failed" --frames 60-80 --resume
[ ! -e "$T/failed" ] && [ ! -e "$(partial "$T/failed")" ] && ok "nothing left by a failed run" ||
  bad "a failed run left $(ls -A "$T" | grep failed)"
no_leftovers "$T"
finish
