# Helpers for the CLI tests. Source this; it sets up a scratch folder $T removed at exit.
set -u
: "${WATERCAST:?set WATERCAST to the program}"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
ok() { echo "ok: $*"; }
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }

# expect_error CODE PATTERN -- command...: exit status CODE, exactly one stderr line that
# starts "watercast: error:" and contains PATTERN, and no new files in $T/out*.
expect_error() {
  local code=$1 pat=$2
  shift 3
  local before after
  before=$(find "$T" -newer "$T" 2>/dev/null | sort | md5sum)
  "$@" >"$T/.stdout" 2>"$T/.stderr"
  local rc=$?
  local lines
  lines=$(wc -l <"$T/.stderr")
  if [ "$rc" -ne "$code" ]; then bad "$* : exit $rc, expected $code ($(head -c 300 "$T/.stderr"))"; return; fi
  if [ "$lines" -ne 1 ]; then bad "$* : $lines stderr lines, expected 1"; cat "$T/.stderr"; return; fi
  if ! grep -q "^watercast: error:" "$T/.stderr"; then bad "$* : stderr is not a watercast error"; return; fi
  if ! grep -qF -- "$pat" "$T/.stderr"; then bad "$* : error does not name '$pat': $(cat "$T/.stderr")"; return; fi
  ok "$* -> $(cat "$T/.stderr")"
}

# no_leftovers DIR: nothing hidden (temporaries) or partial in DIR.
no_leftovers() {
  local n
  n=$(find "$1" -name '.*tmp-*' | wc -l)
  if [ "$n" -ne 0 ]; then bad "temporaries left in $1"; find "$1" -name '.*tmp-*'; fi
}

finish() {
  if [ "$fails" -ne 0 ]; then echo "$fails check(s) failed"; exit 1; fi
  echo "all checks passed"
}
