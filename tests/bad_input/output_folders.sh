# Output folders hold only what watercast wrote (docs/reliability.md "Output folders", issue
# 20 item 1): export, farm --export --assemble, author and recon onto a folder holding the
# user's files (thesis.txt, sub/notes.md, my_notes.txt) are refused, one line naming one of
# them, exit 1, and every one of those files is still there, byte for byte; onto a folder
# watercast wrote (its record lists every entry) or an empty one they write as before. A
# 250-character export folder name (legal: NAME_MAX 255) is written, its partial folder's name
# shortened to fit (item 8).
. "$(dirname "$0")/lib.bash"
need_tool oiiotool "openimageio-tools"
make_patch "$T/p/a" 24 16 4 10 1 || { bad "make_patch"; finish; }
cat >"$T/base.json" <<'JSON'
{"sources": {"a": "p/a"},
 "surface": {"source": "a", "base": {"type": "rectangle", "size": [2, 1.5]}, "subdivision": 0}}
JSON

# user_files DIR: the user's own files in DIR; same_user_files DIR: still there, unchanged.
user_files() {
  mkdir -p "$1/sub"
  printf 'my thesis\n' >"$1/thesis.txt"
  printf 'notes\n' >"$1/sub/notes.md"
}
same_user_files() {
  if [ "$(cat "$1/thesis.txt" 2>/dev/null)" = "my thesis" ] &&
    [ "$(cat "$1/sub/notes.md" 2>/dev/null)" = "notes" ] &&
    [ "$(find "$1" -mindepth 1 | wc -l)" = 3 ]; then
    ok "$1: the user's files are untouched and nothing was added"
  else
    bad "$1: the user's files changed: $(find "$1" | head -5 | tr '\n' ' ')"
  fi
}

# export, every target and two at once.
user_files "$T/U"
for to in pov exr blender pov,exr; do
  bad_case 1 "which watercast did not write there" -- wcast export "$T/base.json" --to $to -o "$T/U" --frames 1
done
same_user_files "$T/U"
# Only a hidden file or only an empty folder of the user's: refused too.
mkdir -p "$T/H" && : >"$T/H/.keep"
bad_case 1 "$T/H/.keep" -- wcast export "$T/base.json" --to pov -o "$T/H" --frames 1
mkdir -p "$T/E/empty_sub"
bad_case 1 "$T/E/empty_sub" -- wcast export "$T/base.json" --to pov -o "$T/E" --frames 1
rm -rf "$T/H" "$T/E"

# author and recon.
bad_case 1 "which watercast did not write there" -- wcast author "$T/base.json" -o "$T/U" --frames 1
need_data "$LAKE"
bad_case 1 "which watercast did not write there" -- wcast recon "$LAKE" -o "$T/U" --frames 1-2 --method basic
same_user_files "$T/U"

# Its own output, and an empty folder, are written as before; a file put into its own
# output afterwards makes it foreign.
mkdir -p "$T/out"
wcast export "$T/base.json" --to pov -o "$T/out" --frames 1 && [ -f "$T/out/water.0001.inc" ] &&
  ok "export into an empty folder" || bad "export into an empty folder failed"
wcast export "$T/base.json" --to pov -o "$T/out" --frames 1-2 && [ -f "$T/out/water.0002.inc" ] &&
  ok "export again onto its own output" || bad "export onto its own output failed"
printf 'mine\n' >"$T/out/mine.txt"
bad_case 1 "$T/out/mine.txt" -- wcast export "$T/base.json" --to pov -o "$T/out" --frames 1-2
[ "$(cat "$T/out/mine.txt")" = mine ] && ok "mine.txt kept" || bad "mine.txt lost"
rm -rf "$T/out"
wcast author "$T/base.json" -o "$T/a1" --frames 1 && wcast author "$T/base.json" -o "$T/a1" --frames 1-2 &&
  ok "author again onto its own output" || bad "author onto its own output failed"
rm -rf "$T/a1"

# farm --export --assemble onto a folder holding my_notes.txt: the task's part is made by
# running the script's task 1 as Slurm would.
mkdir -p "$T/F"
printf 'notes\n' >"$T/F/my_notes.txt"
bad_case 1 "$T/F/my_notes.txt" -- wcast farm "$T/base.json" --export pov -o "$T/F" --frames 1-2 --tasks 1
rm "$T/F/my_notes.txt"
if wcast farm "$T/base.json" --export pov -o "$T/F" --frames 1-2 --tasks 1 >/dev/null &&
  SLURM_ARRAY_TASK_ID=1 bash "$T/F.farm.sh" && [ -f "$T/F.farm/part.1/export.json" ]; then
  printf 'notes\n' >"$T/F/my_notes.txt"
  bad_case 1 "$T/F/my_notes.txt" -- wcast farm "$T/base.json" --export pov -o "$T/F" --frames 1-2 --tasks 1 --assemble
  [ "$(cat "$T/F/my_notes.txt")" = notes ] && ok "farm --assemble kept my_notes.txt" || bad "my_notes.txt lost"
  [ -f "$T/F.farm/part.1/export.json" ] && ok "the task's part is kept for a later --assemble" ||
    bad "the refused --assemble removed the task's part"
  rm "$T/F/my_notes.txt"
  wcast farm "$T/base.json" --export pov -o "$T/F" --frames 1-2 --tasks 1 --assemble >/dev/null &&
    [ -f "$T/F/water.0002.inc" ] && ok "farm --assemble into the emptied folder" || bad "farm --assemble failed"
else
  bad "farm --export's task 1 did not write its part"
fi
rm -rf "$T/F" "$T/F.farm" "$T/F.farm.sh"

# A 250-character folder name: legal, and written (its partial folder's name fits too).
long=$(printf 'd%.0s' $(seq 1 250))
wcast export "$T/base.json" --to pov -o "$T/$long" --frames 1 2>"$T/long.err" &&
  [ -f "$T/$long/water.0001.inc" ] && ok "a 250-character export folder" ||
  bad "a 250-character export folder: $(cat "$T/long.err")"
no_leftovers "$T"
rm -rf "${T:?}/$long"
too_long=$(printf 'd%.0s' $(seq 1 256))
bad_case 1 "the file name is too long" -- wcast export "$T/base.json" --to pov -o "$T/$too_long" --frames 1
finish
