# watercast recon --resume (docs/reliability.md "Resume"): a run killed with kill -9 while it
# writes the frames leaves only complete files (and hidden temporaries) in .PATCH.partial;
# rerun with --resume it reads the checkpoints (the decode pass's spools and normalisation, the
# velocity pass's per window) and writes only the missing frames, and the patch is identical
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

# Killed inside the velocity pass (docs/reliability.md "Resume"): basic writes its frames
# window by window (16 frame pairs), so a third of them are written while later windows are
# still solved; the resumed run continues from the last window's checkpoint (.resume.flow, when
# the kill came after the first window's) and does not write the frames it finds again.
bargs=(--frames 1-36 --method basic)
"${recon[@]}" "$video" -o "$T/bref" "${bargs[@]}" 2>"$T/err" || bad "basic reference: $(cat "$T/err")"
if kill_midway "$T/bout" 36 'frame.*.exr' -- "${recon[@]}" "$video" -o "$T/bout" "${bargs[@]}"; then
  ok "basic killed with $KILLED_AT of 36 frames written"
  check_partial "$T/bout" "$T/bref"
  "${recon[@]}" "$video" -o "$T/bout" "${bargs[@]}" --resume 2>"$T/err" && ok "basic --resume ran" ||
    bad "basic --resume: $(cat "$T/err")"
  same_output "$T/bref" "$T/bout"
  kept_check "$T/bout"
else
  bad "could not kill the basic run mid-way"
fi
# Multilayer killed between two velocity windows (its levels spooled, no frame written yet).
p=$(partial "$T/mid")
mid=0
for try in 1 2 3 4 5; do
  rm -rf "$T/mid" "$p"
  "${recon[@]}" "$video" -o "$T/mid" "${args[@]}" >/dev/null 2>&1 &
  pid=$!
  while kill -0 "$pid" 2>/dev/null && [ ! -f "$p/.resume.flow" ]; do sleep 0.01; done
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  count_files "$p" 'frame.*.exr'
  if [ ! -e "$T/mid" ] && [ -f "$p/.resume.flow" ] && [ "$COUNT" = 0 ]; then
    mid=1
    break
  fi
done
if [ "$mid" = 1 ]; then
  ok "multilayer killed inside its velocity pass (try $try)"
  "${recon[@]}" "$video" -o "$T/mid" "${args[@]}" --resume 2>"$T/err" && ok "--resume inside the velocity pass" ||
    bad "mid --resume: $(cat "$T/err")"
  same_output "$T/ref" "$T/mid"
else
  bad "5 runs could not be killed inside their velocity pass"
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
