# Helpers for the --resume tests (source after lib.bash).

# partial OUT: the folder a run of OUT builds (core/resume_dir.h).
partial() { echo "$(dirname "$1")/.$(basename "$1").partial"; }

# count_files DIR GLOB: sets COUNT to the number of files DIR/GLOB (no process started, so
# polling does not steal the CPU from the run it watches).
count_files() {
  local had f
  had=$(shopt -p nullglob)
  shopt -s nullglob
  f=("$1"/$2)
  COUNT=${#f[@]}
  eval "$had"
}

# kill_midway OUT N GLOB -- program args...: runs the program (not a shell function: the
# kill must reach the process itself) in the background and kills it with kill -9 as soon as
# at least a third but not all of the N frame files GLOB are in OUT's partial folder. Retried
# (up to 5 runs) when the run finishes before it is caught. Sets KILLED_AT to the frames
# found after the kill and KEPT to one complete frame file's inode (a resumed run must not
# rewrite it).
kill_midway() {
  local out=$1 n=$2 glob=$3
  shift 4
  local p try pid min=$((n / 3))
  [ "$min" -ge 1 ] || min=1
  p=$(partial "$out")
  for try in 1 2 3 4 5; do
    rm -rf "$out"
    "$@" >/dev/null 2>&1 &
    pid=$!
    while kill -0 "$pid" 2>/dev/null; do
      count_files "$p" "$glob"
      if [ "$COUNT" -ge "$min" ] && [ "$COUNT" -lt "$n" ]; then
        kill -9 "$pid"
        wait "$pid" 2>/dev/null
        count_files "$p" "$glob"
        KILLED_AT=$COUNT
        KEPT_FILE=$(cd "$p" && ls $glob | head -1)
        KEPT=$(stat -c %i "$p/$KEPT_FILE")
        [ ! -e "$out" ] && return 0
        break  # finished between the count and the kill
      fi
      # Every 5 ms: recon writes the lake's 36 small frames in ~20 ms, a window a 20 ms poll
      # missed in every try now and then.
      sleep 0.005
    done
    wait "$pid" 2>/dev/null
  done
  return 1
}

# strip_timings FILE: the JSON without its wall-clock fields ("seconds", "stage_seconds" at
# any depth), keys sorted, so two runs' files can be compared with cmp.
strip_timings() {
  python3 - "$1" <<'EOF'
import json, sys
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if k not in ("seconds", "stage_seconds")}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
print(json.dumps(strip(json.load(open(sys.argv[1]))), sort_keys=True, indent=1))
EOF
}

# same_file A B: cmp, except patch.json and author.json, compared with cmp after
# strip_timings (they record how long the run took).
same_file() {
  case "$(basename "$1")" in
    patch.json | author.json)
      strip_timings "$1" >"$T/.a.json" && strip_timings "$2" >"$T/.b.json" &&
        cmp -s "$T/.a.json" "$T/.b.json" ;;
    *) cmp -s "$1" "$2" ;;
  esac
}

# check_partial OUT REF: after the kill, OUT does not exist, and its partial folder holds
# only complete files (each identical to REF's file of the same name), the resume state
# (.resume.*) and hidden temporaries (.NAME.tmp-*).
check_partial() {
  local out=$1 ref=$2 p f name bad_files=0 temps=0
  p=$(partial "$out")
  [ ! -e "$out" ] && ok "no $out after the kill" || bad "$out exists after the kill"
  for f in "$p"/* "$p"/.[!.]*; do
    [ -e "$f" ] || continue
    name=$(basename "$f")
    case "$name" in
      .resume.*) ;;
      .*.tmp-*) temps=$((temps + 1)) ;;
      .*) bad "unexpected hidden file $name in the partial folder"; bad_files=$((bad_files + 1)) ;;
      *) same_file "$ref/$name" "$f" || { bad "$name in the partial folder is not complete"; bad_files=$((bad_files + 1)); } ;;
    esac
  done
  [ "$bad_files" = 0 ] && ok "partial folder: only complete files ($(ls "$p" | wc -l)) and $temps hidden temporaries"
}

# kept_check OUT: the file KEPT_FILE of the killed run was not written again by --resume.
kept_check() {
  [ "$(stat -c %i "$1/$KEPT_FILE" 2>/dev/null)" = "$KEPT" ] &&
    ok "$KEPT_FILE of the killed run was kept, not written again" ||
    bad "$KEPT_FILE was written again (or is missing) after --resume"
}

# same_output REF OUT: the same file names, every file identical (same_file).
same_output() {
  local ref=$1 out=$2 f diffs=0
  if [ "$(ls -A "$ref")" != "$(ls -A "$out")" ]; then
    bad "file lists differ: $(diff <(ls -A "$ref") <(ls -A "$out") | head -5 | tr '\n' ' ')"
    return
  fi
  for f in "$ref"/*; do
    same_file "$f" "$out/$(basename "$f")" || { bad "$(basename "$f") differs after --resume"; diffs=$((diffs + 1)); }
  done
  [ "$diffs" = 0 ] && ok "resumed output identical to the uninterrupted run ($(ls "$ref" | wc -l) files compared)"
}
