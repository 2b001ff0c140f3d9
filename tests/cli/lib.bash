# Helpers for the CLI tests. Source this; it sets up a scratch folder $T removed at exit.
set -u
: "${WATERCAST:?set WATERCAST to the program}"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
ok() { echo "ok: $*"; }
bad() { echo "FAIL: $*"; fails=$((fails + 1)); }

# listing: every entry under $T but the captured stdout/stderr, sorted (what a failed command
# must leave as it found it).
listing() { find "$T" -mindepth 1 ! -path "$T/.stdout" ! -path "$T/.stderr" | sort; }

# expect_error CODE PATTERN -- command...: exit status CODE, exactly one stderr line that
# starts "watercast: error:" and contains PATTERN, and no new files anywhere under $T (the
# listing before and after; new entries are reported and removed so later checks start clean).
expect_error() {
  local code=$1 pat=$2
  shift 3
  local before after new
  before=$(listing)
  "$@" >"$T/.stdout" 2>"$T/.stderr"
  local rc=$?
  after=$(listing)
  new=$(comm -13 <(echo "$before") <(echo "$after"))
  if [ -n "$new" ]; then
    bad "$* : left behind: $(echo "$new" | head -3 | tr '\n' ' ')"
    echo "$new" | sort -r | while IFS= read -r f; do rm -rf -- "$f"; done
  fi
  local lines
  lines=$(wc -l <"$T/.stderr")
  if [ "$rc" -ne "$code" ]; then bad "$* : exit $rc, expected $code ($(head -c 300 "$T/.stderr"))"; return; fi
  if [ "$lines" -ne 1 ]; then bad "$* : $lines stderr lines, expected 1"; cat "$T/.stderr"; return; fi
  if ! grep -q "^watercast: error:" "$T/.stderr"; then bad "$* : stderr is not a watercast error"; return; fi
  if ! grep -qF -- "$pat" "$T/.stderr"; then bad "$* : error does not name '$pat': $(cat "$T/.stderr")"; return; fi
  [ -z "$new" ] && ok "$* -> $(cat "$T/.stderr")"
}

# tolerance NAME: the value of the constant NAME in tests/support/tolerances.h (one figure for
# a claim in the C++ and the shell tests).
tolerance() {
  local v
  v=$(sed -n "s/^inline constexpr double $1 = \([-0-9.e+]*\);.*/\1/p" \
    "$(dirname "${BASH_SOURCE[0]}")/../support/tolerances.h")
  [ -n "$v" ] || { echo "FAIL: no constant $1 in tests/support/tolerances.h" >&2; exit 1; }
  echo "$v"
}

# peak_rss_kb OUT -- command...: runs the command and writes its peak resident set size in KiB
# (getrusage of the waited-for child, ru_maxrss) to the file OUT; returns its exit status.
peak_rss_kb() {
  local out=$1
  shift 2
  python3 - "$out" "$@" <<'PY'
import os, sys
pid = os.fork()
if pid == 0:
    os.execvp(sys.argv[2], sys.argv[2:])
_, status, ru = os.wait4(pid, 0)
open(sys.argv[1], "w").write(f"{ru.ru_maxrss}\n")
sys.exit(os.waitstatus_to_exitcode(status) & 0xFF)
PY
}

# sanitized_build: true when $WATERCAST is the ASan+UBSan build (BUILD_DIR's CMake cache).
sanitized_build() { grep -q '^WATERCAST_SANITIZE:BOOL=ON' "${BUILD_DIR:-/nonexistent}/CMakeCache.txt" 2>/dev/null; }

# need_tool NAME WHAT: fails the test (not a skip) when NAME is not on PATH; scripts/setup
# installs every tool the tests use.
need_tool() {
  command -v "$1" >/dev/null && return 0
  echo "FAIL: $1 is not installed ($2); scripts/setup installs it"
  exit 1
}

# need_data PATH: fails the test when the shared data set (../shared/data) is missing.
need_data() {
  [ -e "$1" ] && return 0
  echo "FAIL: $1 is missing (the shared data set, SHARED_DATA=${SHARED_DATA:-unset})"
  exit 1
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
