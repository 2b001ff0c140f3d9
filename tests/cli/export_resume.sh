# watercast export --resume (docs/export.md, docs/reliability.md "Resume"): an export of 8
# frames to two targets (pov and blender, each in its own subfolder) killed with kill -9
# mid-way leaves no output folder, only .OUT.partial holding complete files (each identical
# to the uninterrupted run's) and hidden temporaries; rerun with --resume it gives output
# identical to the uninterrupted export (every file compared with cmp, including blender.json
# whose object keyframes gather the frames kept from the killed run), keeps the killed run's
# complete frames (same inode) and leaves no hidden or partial file. The scene has a floating
# duck, so the resumed run advects it through the kept frames again.
# (Not vdb: OpenVDB writes a random UUID into every file's header, so two runs never cmp equal.)
. "$(dirname "$0")/lib.bash"
. "$(dirname "$0")/author_lib.bash"
. "$(dirname "$0")/export_lib.bash"
. "$(dirname "$0")/resume_lib.bash"
make_real_scene "$T/s" 8
# Larger frames (subdivision 2: 189 x 125 vertices) so that a frame takes long enough to be
# caught between two.
sed -i 's/"subdivision": 1/"subdivision": 2/' "$T/s/scene.json"
run_export() { "$WATERCAST" --quiet export "$T/s/scene.json" --to pov,blender -o "$@"; }

run_export "$T/ref" >/dev/null 2>"$T/err" && ok "uninterrupted export" || { bad "reference: $(cat "$T/err")"; finish; }
count_files "$T/ref" 'water.*.bin'
[ "$COUNT" = 8 ] && ok "8 frames" || bad "$COUNT frames in the reference"

# every_file DIR: the files under DIR (relative, sorted), hidden ones included.
every_file() { (cd "$1" && find . -type f | sort); }

if kill_midway "$T/out" 8 'water.*.bin' -- "$WATERCAST" --quiet export "$T/s/scene.json" --to pov,blender -o "$T/out"; then
  ok "killed with $KILLED_AT of 8 frames written"
  p=$(partial "$T/out")
  [ ! -e "$T/out" ] && ok "no $T/out after the kill" || bad "$T/out exists after the kill"
  incomplete=0 temps=0
  while read -r f; do
    case "$(basename "$f")" in
      .resume.*) ;;
      .*.tmp-*) temps=$((temps + 1)) ;;
      .*) bad "unexpected hidden file $f"; incomplete=$((incomplete + 1)) ;;
      *) cmp -s "$T/ref/$f" "$p/$f" || { bad "$f in the partial folder is not complete"; incomplete=$((incomplete + 1)); } ;;
    esac
  done < <(every_file "$p")
  [ "$incomplete" = 0 ] && ok "partial folder: only complete files ($(every_file "$p" | wc -l) in all, $temps temporaries)"
  run_export "$T/out" --resume >/dev/null 2>"$T/err" && ok "--resume ran" || bad "--resume: $(cat "$T/err")"
  if [ "$(every_file "$T/ref")" = "$(every_file "$T/out")" ]; then
    diffs=0
    while read -r f; do cmp -s "$T/ref/$f" "$T/out/$f" || { bad "$f differs after --resume"; diffs=$((diffs + 1)); }; done < <(every_file "$T/ref")
    [ "$diffs" = 0 ] && ok "resumed export identical to the uninterrupted one ($(every_file "$T/ref" | wc -l) files, cmp)"
  else
    bad "file lists differ: $(diff <(every_file "$T/ref") <(every_file "$T/out") | head -5 | tr '\n' ' ')"
  fi
  kept_check "$T/out"
  # Only the folder's record of its frames (core/resume_dir.h) is hidden.
  hidden=$(find "$T/out" -name '.*' ! -path "$T/out/.watercast-frames.json" | wc -l)
  [ "$hidden" = 0 ] && ok "no hidden (temporary or state) file in the output" || bad "$hidden hidden files in the output: $(find "$T/out" -name '.*' | head -3)"
  [ ! -e "$p" ] && ok "no partial folder after the resumed run" || bad "partial folder left"
else
  bad "could not kill the export mid-way"
fi
no_leftovers "$T"
finish
